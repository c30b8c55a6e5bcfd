#pragma once
// What the timing programs print about the machine they ran on.
#include <fstream>
#include <string>

namespace seatfe::bench {
inline std::string cpu_name() {
  std::ifstream f("/proc/cpuinfo");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown cpu";
}
}  // namespace seatfe::bench
