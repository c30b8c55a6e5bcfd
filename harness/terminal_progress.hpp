#pragma once
// Progress on a terminal: one updating line on a TTY, periodic lines otherwise.
#include "seatfe/solve/observer.hpp"

namespace seatfe::cli {

class TerminalProgress {
 public:
  explicit TerminalProgress(bool quiet);
  void report(const solve::Progress& p);
  void finish();

 private:
  bool quiet_, tty_;
  bool open_line_ = false;
  double last_line_wall_ = -1e9;
};

}  // namespace seatfe::cli
