// seatfe sweep: every case of a plan (docs/user-guide.md "Sweeps"; study.md ST-12, ST-13).
#include <signal.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "data_dir.hpp"
#include "exit_codes.hpp"
#include "lcm_publisher.hpp"
#include "options.hpp"
#include "seatfe/core/error.hpp"
#include "seatfe/io/sweep_plan.hpp"
#include "seatfe/study/sweep.hpp"
#include "sweep_mpi.hpp"

namespace seatfe::cli {
namespace {

volatile sig_atomic_t g_sweep_stop = 0;
extern "C" void on_sweep_signal(int s) { g_sweep_stop = s; }

struct SweepArgs {
  std::string plan, out, data = default_data_dir(), calibration;
  int threads = 0;
  int warm = -1;  // -1: the plan's choice
  std::string lcm_url, lcm_log;
  double lcm_rate = 10.0;
};

// The sweep's command line into `a`; -1 to go on, else the exit code (parse()).
int parse_sweep_args(const std::vector<std::string>& args, SweepArgs& a) {
  const auto app = make_app(
      "seatfe sweep",
      "Runs every case of a plan (its people times its seats, or the cases it lists) by the study "
      "pipeline of `seatfe run`, one after the other, or over the ranks under mpirun. Each case "
      "writes DIR/CASE/CASE.json (its frame, whole or not at all) and its maps; a case whose "
      "frame exists is not run again, a failed case is reported and the others go on, SIGINT or "
      "SIGTERM stops after keeping every finished case. DIR/results.csv has one row per case: "
      "the plan's inputs, the status, how it ran and every measure of the frame. Plan format: "
      "docs/user-guide.md, \"Sweeps\".");
  app->add_option("plan", a.plan, "the plan")->required()->type_name("PLAN.toml");
  app->add_option("--out", a.out,
                  "output folder (default: the plan's outputs.dir, else out/sweep_NAME, NAME the "
                  "plan's)")
      ->type_name("DIR");
  app->add_option("--data", a.data, "the data folder (foam curve, calibration)")->type_name("DIR");
  app->add_option("--calibration", a.calibration,
                  "tuned parameters (default DIR/calibration/seatfe_calibration.toml)")
      ->type_name("FILE");
  app->add_option("--threads", a.threads, "OpenMP threads per case")
      ->check(whole_in(1, 1024))
      ->type_name("N")
      ->default_str("");
  std::string warm;
  app->add_option("--warm-start", warm,
                  "start a case from a finished neighbour's settled state (default: the plan's "
                  "solver.warm_start)")
      ->check(one_of("on", "off"))
      ->type_name("on|off");
  LcmOptions lcm;
  add_lcm_options(*app, lcm);
  app->footer(
      "Under mpirun --lcm-log FILE writes FILE.rankR, one a rank.\n\nexit codes: 0 "
      "every case done, 1 usage, 2 a bad plan, 3 a case failed or the sweep was "
      "stopped, 4 the results could not be written");
  if (const int code = parse(*app, args); code >= 0) return code;
  if (!warm.empty()) a.warm = warm == "on";
  a.lcm_url = lcm.url, a.lcm_log = lcm.log, a.lcm_rate = lcm.rate_hz;
  return -1;
}

/// What the ranks print and publish as cases start and end: each case's line, the estimated
/// time left, and over LCM each case's solver status and frame and the sweep's own status.
class SweepProgress {
 public:
  SweepProgress(const io::SweepPlan& plan, std::size_t cases, const SweepRanks& ranks,
                LcmPublisher* pub)
      : plan_(plan), cases_(cases), ranks_(ranks), pub_(pub) {
    if (ranks.distributed()) who_ = "[rank " + std::to_string(ranks.rank()) + "] ";
    sweep_trial_ = ranks.distributed() ? "sweep rank " + std::to_string(ranks.rank()) : "sweep";
  }
  solve::Observer* case_observer(const io::SweepCase& c) {
    if (!pub_) return nullptr;
    pub_->start_stream(c.name, plan_.name, plan_.method == "explicit" ? plan_.settle_s : 0.0);
    return pub_;
  }
  void report(const io::SweepCase& c, bool done, const study::SweepCaseResult* r);
  /// The sweep stream's last status: this rank has ended its cases.
  void finish() { publish_sweep_status("sweep: ended", true); }
  long ran() const { return ran_; }

 private:
  const io::SweepPlan& plan_;
  std::size_t cases_;
  const SweepRanks& ranks_;
  LcmPublisher* pub_;
  std::string who_, sweep_trial_;
  std::size_t ended_ = 0, failed_ = 0;
  long ran_ = 0;
  double ran_s_ = 0.0;
  double left_s() const;
  void publish_sweep_status(const std::string& phase, bool last);
};

double SweepProgress::left_s() const {
  // this rank's mean case time over the cases not yet ended, shared among the ranks
  const std::size_t n = std::size_t(ranks_.size());
  const double rest = cases_ > ended_ * n ? double(cases_ - ended_ * n) : 0.0;
  return ran_ > 0 ? ran_s_ / double(ran_) * rest / double(n) : 0.0;
}

void SweepProgress::publish_sweep_status(const std::string& phase, bool last) {
  if (!pub_) return;
  pub_->start_stream(plan_.name, sweep_trial_, double(cases_));
  solve::Progress p;
  p.phase = phase;
  p.time = double(ended_);
  p.end_time = double(cases_);
  p.cycle = long(ended_);
  if (last)
    pub_->finish(p, failed_ == 0);
  else
    pub_->progress(p);
}

void SweepProgress::report(const io::SweepCase& c, bool done, const study::SweepCaseResult* r) {
  using Status = study::SweepCaseResult::Status;
  if (!done) {
    std::printf("  %s%s ...\n", who_.c_str(), c.name.c_str());
    publish_sweep_status("sweep: " + std::to_string(ended_) + " ended, " + c.name + " running",
                         false);
    return;  // the case's own stream starts with its observer (case_observer)
  }
  ++ended_;
  failed_ += r->status == Status::Failed;
  if (r->status == Status::Done) ++ran_, ran_s_ += r->seconds;
  if (pub_ && r->status == Status::Done && r->frame) {
    pub_->start_stream(c.name, plan_.name, 0.0);
    pub_->publish(*r->frame);
    solve::Progress p;
    p.phase = "done";
    pub_->finish(p, true);
  }
  std::printf("  %s%s: %s%s%s", who_.c_str(), c.name.c_str(), study::to_string(r->status),
              r->error.empty() ? "" : ": ", r->error.c_str());
  const std::size_t skip =
      r->warm_from.rfind(study::kColdAfter, 0) == 0 ? study::kColdAfter.size() : 0;
  const bool retried = skip > 0;
  if (r->status == Status::Done)
    std::printf(" in %.1f s%s%s", r->seconds,
                r->warm_from.empty() ? ""
                : retried            ? ", cold after a failed warm start from "
                                     : ", from ",
                r->warm_from.c_str() + skip);
  std::printf(" [%zu of %zu ended%s, %zu failed; about %.0f s left]\n", ended_, cases_,
              ranks_.distributed() ? " by this rank" : "", failed_, left_s());
  char phase[160];
  std::snprintf(phase, sizeof phase, "sweep: %zu of %zu ended here, %zu failed, %.0f s left",
                ended_, cases_, failed_, left_s());
  publish_sweep_status(phase, false);
}

void print_sweep_header(const io::SweepPlan& plan, std::size_t cases, const SweepRanks& ranks,
                        const std::string& out) {
  const std::string how = ranks.distributed() ? std::to_string(ranks.size()) +
                                                    " MPI ranks, each taking the next free case"
                          : SweepRanks::built_with_mpi() ? "one process (started without mpirun)"
                                                         : "one process (this build has no MPI)";
  std::printf("seatfe sweep: %s, %zu cases (%zu people%s), %s body, %s%s; outputs in %s\n",
              plan.name.c_str(), cases, plan.people.size(),
              plan.listed.empty() ? ", the cross product of the seats" : ", listed",
              plan.coarse ? "coarse" : "default", how.c_str(),
              plan.warm_start ? ", warm starts" : "", out.c_str());
}

/// Rank 0's end: the results table from the cases' folders and the summary line.
int finish_sweep(const io::SweepPlan& plan, const study::SweepOptions& o, long ran_all,
                 double seconds, int code) {
  const auto cases = io::sweep_cases(plan);
  const auto results = study::collect_sweep_results(plan, o);
  try {
    study::write_sweep_results(o.out_dir + "/results.csv", cases, results);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "seatfe sweep: %s\n", e.what());
    return kOutputError;
  }
  std::size_t done = 0, failed = 0, not_run = 0;
  for (const auto& r : results) {
    done += r.status == study::SweepCaseResult::Status::Done;
    failed += r.status == study::SweepCaseResult::Status::Failed;
    not_run += r.status == study::SweepCaseResult::Status::NotRun;
  }
  std::printf(
      "seatfe sweep: %zu of %zu cases done (%ld in this run), %zu failed, %zu not run%s; "
      "%.1f s; %s/results.csv\n",
      done, cases.size(), ran_all, failed, not_run,
      g_sweep_stop ? (g_sweep_stop == SIGINT ? " (stopped by SIGINT)" : " (stopped by SIGTERM)")
                   : "",
      seconds, o.out_dir.c_str());
  std::printf("seatfe sweep: plots by .venv/bin/python3 scripts/sweep_plots.py %s\n",
              o.out_dir.c_str());
  return failed > 0 || not_run > 0 ? kSolverFailure : code;
}

}  // namespace

int sweep_command(const std::vector<std::string>& args) {
  SweepArgs a;
  if (const int code = parse_sweep_args(args, a); code >= 0) return code;
  io::SweepPlan plan;
  try {  // a bad plan stops before any solve
    plan = io::read_sweep_plan(a.plan);
    study::resolve_sweep_people(plan);
  } catch (const InputError& e) {
    std::fprintf(stderr, "seatfe sweep: bad plan: %s\n", e.what());
    return kInputError;
  }
  if (a.warm >= 0) plan.warm_start = a.warm == 1;
  SweepRanks ranks;
  // under mpirun each rank writes its own log: FILE.rankR
  if (!a.lcm_log.empty() && ranks.distributed())
    a.lcm_log += ".rank" + std::to_string(ranks.rank());
  std::unique_ptr<LcmPublisher> pub;
  if (!a.lcm_url.empty() || !a.lcm_log.empty()) {
    try {
      pub = std::make_unique<LcmPublisher>(a.lcm_url, plan.name, "sweep", a.lcm_rate, 0.0, nullptr,
                                           a.lcm_log);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "seatfe sweep: output error: %s\n", e.what());
      return kOutputError;
    }
  }
  const auto cases = io::sweep_cases(plan);
  study::SweepOptions o;
  o.out_dir = !a.out.empty()          ? a.out
              : !plan.out_dir.empty() ? plan.out_dir
                                      : "out/sweep_" + plan.name;
  o.data_dir = a.data;
  o.calibration = a.calibration;
  o.threads = a.threads;
  o.stop = [] { return g_sweep_stop != 0; };
  std::filesystem::create_directories(o.out_dir);
  struct sigaction sa {};
  sa.sa_handler = on_sweep_signal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  if (ranks.rank() == 0) print_sweep_header(plan, cases.size(), ranks, o.out_dir);
  const auto t0 = std::chrono::steady_clock::now();
  SweepProgress progress(plan, cases.size(), ranks, pub.get());
  o.case_observer = [&](const io::SweepCase& c) { return progress.case_observer(c); };
  o.report = [&](const io::SweepCase& c, bool done, const study::SweepCaseResult* r) {
    progress.report(c, done, r);
  };
  study::run_sweep(plan, o, ranks.cases(cases.size()));
  progress.finish();
  int code = g_sweep_stop ? kSolverFailure : kOk;
  code = ranks.all_done(code);  // every rank has ended its cases
  const long ran_all = ranks.sum(progress.ran());
  if (ranks.rank() != 0) return code;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return finish_sweep(plan, o, ran_all, seconds, code);
}

}  // namespace seatfe::cli
