#pragma once
// Walks a subcommand's arguments: each option, then its value when it takes one. A missing
// value throws std::invalid_argument naming the option and what it needs.
#include <stdexcept>
#include <string>
#include <vector>

namespace seatfe::cli {

class Args {
 public:
  explicit Args(const std::vector<std::string>& args) : args_(args) {}
  bool more() const { return i_ < args_.size(); }
  /// The next option (or positional argument).
  const std::string& take() {
    opt_ = &args_[i_++];
    return *opt_;
  }
  /// The value of the option just taken.
  std::string value(const char* what) {
    if (i_ >= args_.size()) throw std::invalid_argument(*opt_ + " needs " + what);
    return args_[i_++];
  }

 private:
  const std::vector<std::string>& args_;
  std::size_t i_ = 0;
  const std::string* opt_ = nullptr;
};

}  // namespace seatfe::cli
