#pragma once
// What `seatfe run` attaches to the study's phases (docs/theory/study.md ST-2): the state sinks
// (VTU and PVD, a line of support sums per output state), the live LCM publisher and the
// terminal's progress and diagnostics.
#include <memory>
#include <string>

#include "seatfe/io/vtu_writer.hpp"
#include "seatfe/solve/observer.hpp"
#include "seatfe/study/seating.hpp"
#include "seatfe/study/seating_run.hpp"
#include "terminal_progress.hpp"

namespace seatfe::cli {

class LcmPublisher;

/// Where and how a run writes and publishes its states.
struct RunOutputOptions {
  std::string out;   ///< the output folder
  std::string name;  ///< the configuration's name (file names and the LCM stream)
  bool vtu = true;   ///< write ParaView states
  io::VtuEncoding vtu_encoding = io::VtuEncoding::Binary;
  std::string lcm_url, lcm_log, trial;  ///< live publishing (both empty: none)
  double lcm_rate = 0.0;
  bool quasi_static = false;  ///< the load path instead of the settle
  bool equilibrium = false;   ///< a Newton phase follows the settle
};

/// The sinks and the publisher of one run, and the hooks that attach them to its phases.
class RunOutputs {
 public:
  /// Throws std::exception when the LCM URL or log cannot be opened.
  RunOutputs(const study::SeatingModel& s, RunOutputOptions o, TerminalProgress& tp);
  ~RunOutputs();
  /// The hooks for `study::run_seating_study`; this object must outlive the run.
  study::StudyHooks hooks();
  /// Publishes the load path's last status (the settle's is published when it ends).
  void finish_load_path(const solve::RunResult& r);
  /// Null when not publishing.
  LcmPublisher* publisher() const { return pub_.get(); }

 private:
  struct Phases;
  void finish(const solve::RunResult& r);
  const study::SeatingModel& s_;
  RunOutputOptions o_;
  TerminalProgress& tp_;
  std::unique_ptr<LcmPublisher> pub_;
  std::unique_ptr<Phases> phases_;
};

}  // namespace seatfe::cli
