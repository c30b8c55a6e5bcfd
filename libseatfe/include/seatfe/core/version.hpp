#pragma once
namespace seatfe {
/// Library version as "MAJOR.MINOR.PATCH".
const char* version();
int version_major();
int version_minor();
int version_patch();
}  // namespace seatfe
