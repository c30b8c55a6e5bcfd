#pragma once
#include <string>
#include <vector>

namespace seatfe::cli {
int solve_command(const std::vector<std::string>& args);
int replay_command(const std::vector<std::string>& args);
int compare_command(const std::vector<std::string>& args);
int seat_command(const std::vector<std::string>& args);
int run_command(const std::vector<std::string>& args);
int hub_command(const std::vector<std::string>& args);
int sweep_command(const std::vector<std::string>& args);
}  // namespace seatfe::cli
