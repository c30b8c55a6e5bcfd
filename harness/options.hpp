#pragma once
// The commands' command lines through CLI11: each command declares its options (the variable
// each sets, what it takes, one line of help) on a CLI::App; parse() prints the generated help
// for --help and turns any error into one line naming the option and what it got, with the
// usage exit code. Numbers must be finite and whole (CLI11 reads "inf" and "nan" as numbers).
#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace seatfe::cli {

/// A number that is finite (the whole text of it).
CLI::Validator finite();
/// A whole number in [lo, hi].
CLI::Validator whole_in(long lo, long hi);
/// A finite number in [lo, hi].
CLI::Validator finite_in(double lo, double hi);
/// `a` or `b` ("expected A or B, got 'X'").
CLI::Validator one_of(const std::string& a, const std::string& b);
/// An LCM URL on loopback (check_lcm_url).
CLI::Validator lcm_url();

/// A command's App: its name ("seatfe run"), a description, the help flag, the layout.
std::unique_ptr<CLI::App> make_app(const std::string& command, const std::string& description);

/// Parses `args` (the command's own, without its name). Returns -1 to go on, else the exit
/// code: 0 after --help (the help printed on stdout), kUsage after an error (the message on
/// stderr, naming the command and pointing at --help).
/// `hint`: what to add to the message of an unknown option (may be empty).
int parse(CLI::App& app, const std::vector<std::string>& args,
          const std::function<std::string(const std::string&)>& hint = {});

/// A check that runs `parse` on the text (a function that throws on a bad value) and reports
/// what it threw.
template <class Parse>
CLI::Validator parses_as(Parse parse) {
  return CLI::Validator(
      [parse](std::string& s) -> std::string {
        try {
          parse(s);
          return "";
        } catch (const std::exception& e) {
          return e.what();
        }
      },
      "");
}

/// The options that publish over LCM (run, solve, sweep): --lcm URL, --lcm-rate HZ, --lcm-log FILE.
struct LcmOptions {
  std::string url, log;
  double rate_hz = 10.0;
};
void add_lcm_options(CLI::App& app, LcmOptions& o);

}  // namespace seatfe::cli
