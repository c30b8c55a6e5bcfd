#include "seatfe/core/version.hpp"

#include "seatfe_version_config.hpp"

namespace seatfe {
const char* version() { return SEATFE_VERSION_STRING; }
}  // namespace seatfe
