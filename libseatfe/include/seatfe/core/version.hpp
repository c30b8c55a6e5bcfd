#pragma once
namespace seatfe {
/// Library version as "MAJOR.MINOR.PATCH".
const char* version();
}  // namespace seatfe
