#pragma once
// Exit codes of the seatfe command (documented in --help and the README).
namespace seatfe::cli {
inline constexpr int kOk = 0;
inline constexpr int kUsage = 1;          // bad command line
inline constexpr int kInputError = 2;     // the deck or scenario cannot be used
inline constexpr int kSolverFailure = 3;  // inverted element, divergence (last good state written)
inline constexpr int kOutputError = 4;    // an output file could not be written
}  // namespace seatfe::cli
