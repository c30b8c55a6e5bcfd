// seatfe sweep: every case of a plan (docs/user-guide.md "Sweeps"; study.md ST-12).
#include <signal.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "args.hpp"
#include "commands.hpp"
#include "data_dir.hpp"
#include "exit_codes.hpp"
#include "seatfe/core/error.hpp"
#include "seatfe/io/sweep_plan.hpp"
#include "seatfe/study/sweep.hpp"
#include "sweep_mpi.hpp"

namespace seatfe::cli {
namespace {

volatile sig_atomic_t g_sweep_stop = 0;
extern "C" void on_sweep_signal(int s) { g_sweep_stop = s; }

void sweep_usage(std::FILE* f) {
  std::fprintf(
      f,
      "usage: seatfe sweep PLAN.toml [--out DIR] [--data DIR] [--calibration FILE] "
      "[--threads N]\n\n"
      "Runs every case of a plan (its people times its seats' angles) by the study pipeline of\n"
      "`seatfe run`, one after the other. Each case writes DIR/CASE/CASE.json (its frame, whole\n"
      "or not at all) and its maps; a case whose frame exists is not run again, a failed case\n"
      "is reported and the others go on, SIGINT or SIGTERM stops after keeping every finished\n"
      "case. DIR/results.csv has one row per case: the plan's inputs, the status and every\n"
      "measure of the frame. Plan format: docs/user-guide.md, \"Sweeps\".\n\n"
      "options:\n"
      "  --out DIR            output folder (default out/sweep_NAME, NAME the plan's)\n"
      "  --data DIR           the data folder (foam curve, calibration)\n"
      "  --calibration FILE   tuned parameters (default DIR/calibration/...)\n"
      "  --threads N          OpenMP threads per case\n\n"
      "exit codes: 0 every case done, 1 usage, 2 a bad plan, 3 a case failed or the sweep was\n"
      "stopped, 4 the results could not be written\n");
}

}  // namespace

int sweep_command(const std::vector<std::string>& args) {
  std::string plan_path, out, data = default_data_dir(), calibration;
  int threads = 0;
  try {
    for (Args in(args); in.more();) {
      const std::string a = in.take();
      if (a == "--help" || a == "-h") {
        sweep_usage(stdout);
        return kOk;
      } else if (a == "--out") {
        out = in.value("a folder");
      } else if (a == "--data") {
        data = in.value("a folder");
      } else if (a == "--calibration") {
        calibration = in.value("a file");
      } else if (a == "--threads") {
        threads = static_cast<int>(in.integer("a thread count", 1, 1024));
      } else if (!a.empty() && a[0] == '-') {
        throw std::invalid_argument("unknown option " + a);
      } else if (plan_path.empty()) {
        plan_path = a;
      } else {
        throw std::invalid_argument("one plan only, got also " + a);
      }
    }
    if (plan_path.empty()) throw std::invalid_argument("a plan file is needed");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "seatfe sweep: %s (seatfe sweep --help)\n", e.what());
    return kUsage;
  }
  io::SweepPlan plan;
  try {  // a bad plan stops before any solve
    plan = io::read_sweep_plan(plan_path);
  } catch (const InputError& e) {
    std::fprintf(stderr, "seatfe sweep: bad plan: %s\n", e.what());
    return kInputError;
  }
  const auto cases = io::sweep_cases(plan);
  SweepRanks ranks;
  study::SweepOptions o;
  o.out_dir = out.empty() ? "out/sweep_" + plan.name : out;
  o.data_dir = data;
  o.calibration = calibration;
  o.threads = threads;
  o.stop = [] { return g_sweep_stop != 0; };
  std::filesystem::create_directories(o.out_dir);
  struct sigaction sa {};
  sa.sa_handler = on_sweep_signal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const std::string who =
      ranks.distributed() ? "[rank " + std::to_string(ranks.rank()) + "] " : std::string();
  if (ranks.rank() == 0)
    std::printf(
        "seatfe sweep: %s, %zu cases (%zu people x %zu SPA x %zu SP2BA), %s body, %s; "
        "outputs in %s\n",
        plan.name.c_str(), cases.size(), plan.people.size(), plan.spa_deg.size(),
        plan.sp2ba_deg.size(), plan.coarse ? "coarse" : "default",
        ranks.distributed()
            ? (std::to_string(ranks.size()) + " MPI ranks, each taking the next free case").c_str()
        : SweepRanks::built_with_mpi() ? "one process (started without mpirun)"
                                       : "one process (this build has no MPI)",
        o.out_dir.c_str());
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t ended = 0, ran = 0;
  double ran_s = 0.0;
  o.report = [&](const io::SweepCase& c, bool done, const study::SweepCaseResult* r) {
    if (!done) {
      std::printf("  %s%s ...\n", who.c_str(), c.name.c_str());
      return;
    }
    ++ended;
    if (r->status == study::SweepCaseResult::Status::Done) ++ran, ran_s += r->seconds;
    std::printf("  %s%s: %s%s%s", who.c_str(), c.name.c_str(), study::to_string(r->status),
                r->error.empty() ? "" : ": ", r->error.c_str());
    if (r->status == study::SweepCaseResult::Status::Done) {
      // this rank's mean case time over the cases not yet ended, shared among the ranks
      const double left = ran_s / double(ran) *
                          double(cases.size() > ended * std::size_t(ranks.size())
                                     ? cases.size() - ended * std::size_t(ranks.size())
                                     : 0) /
                          double(ranks.size());
      std::printf(" in %.1f s; about %.0f s left", r->seconds, left);
    }
    std::printf("\n");
  };
  study::run_sweep(plan, o, ranks.cases(cases.size()));
  int code = g_sweep_stop ? kSolverFailure : kOk;
  code = ranks.all_done(code);  // every rank has ended its cases
  const long ran_all = ranks.sum(static_cast<long>(ran));
  if (ranks.rank() != 0) return code;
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
      "seatfe sweep: %zu of %zu cases done (%zu in this run), %zu failed, %zu not run%s; "
      "%.1f s; %s/results.csv\n",
      done, cases.size(), static_cast<std::size_t>(ran_all), failed, not_run,
      g_sweep_stop ? (g_sweep_stop == SIGINT ? " (stopped by SIGINT)" : " (stopped by SIGTERM)")
                   : "",
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
      o.out_dir.c_str());
  std::printf("seatfe sweep: plots by .venv/bin/python3 scripts/sweep_plots.py %s\n",
              o.out_dir.c_str());
  return failed > 0 || not_run > 0 ? kSolverFailure : code;
}

}  // namespace seatfe::cli
