#pragma once
// Error types shared by every module. Input errors name where the problem is; solver errors
// name the entity and the time.
#include <stdexcept>
#include <string>

namespace seatfe {

/// Bad input: a deck, a scenario or a programmatically built model that cannot be used.
/// `where()` is "file:line" when known (empty otherwise).
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& where, const std::string& what)
      : std::runtime_error(where.empty() ? what : where + ": " + what), where_(where) {}
  const std::string& where() const noexcept { return where_; }

 private:
  std::string where_;
};

/// A solver failure (inverted element, divergence). Carries the simulation time.
class SolverError : public std::runtime_error {
 public:
  SolverError(const std::string& what, double time) : std::runtime_error(what), time_(time) {}
  double time() const noexcept { return time_; }

 private:
  double time_;
};

}  // namespace seatfe
