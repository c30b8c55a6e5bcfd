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
  std::printf(
      "seatfe sweep: %s, %zu cases (%zu people x %zu SPA x %zu SP2BA), %s body, "
      "one case at a time (this build has no MPI); outputs in %s\n",
      plan.name.c_str(), cases.size(), plan.people.size(), plan.spa_deg.size(),
      plan.sp2ba_deg.size(), plan.coarse ? "coarse" : "default", o.out_dir.c_str());
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t ended = 0, ran = 0;
  double ran_s = 0.0;
  o.report = [&](const io::SweepCase& c, bool done, const study::SweepCaseResult* r) {
    if (!done) {
      std::printf("  [%zu/%zu] %s ...\n", ended + 1, cases.size(), c.name.c_str());
      return;
    }
    ++ended;
    if (r->status == study::SweepCaseResult::Status::Done) ++ran, ran_s += r->seconds;
    const double left = ran > 0 ? ran_s / double(ran) * double(cases.size() - ended) : 0.0;
    std::printf("  [%zu/%zu] %s: %s%s%s", ended, cases.size(), c.name.c_str(),
                study::to_string(r->status), r->error.empty() ? "" : ": ", r->error.c_str());
    if (r->status == study::SweepCaseResult::Status::Done)
      std::printf(" in %.1f s; about %.0f s left", r->seconds, left);
    std::printf("\n");
  };
  const auto results = study::run_sweep(plan, o);
  try {
    study::write_sweep_results(o.out_dir + "/results.csv", cases, results);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "seatfe sweep: %s\n", e.what());
    return kOutputError;
  }
  std::size_t done = 0, skipped = 0, failed = 0;
  for (const auto& r : results) {
    done += r.status == study::SweepCaseResult::Status::Done;
    skipped += r.status == study::SweepCaseResult::Status::Skipped;
    failed += r.status == study::SweepCaseResult::Status::Failed;
  }
  const std::size_t missing = cases.size() - done - skipped - failed;
  std::printf(
      "seatfe sweep: %zu done, %zu done before, %zu failed, %zu not run%s; %.1f s; "
      "%s/results.csv\n",
      done, skipped, failed, missing,
      g_sweep_stop ? (g_sweep_stop == SIGINT ? " (stopped by SIGINT)" : " (stopped by SIGTERM)")
                   : "",
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
      o.out_dir.c_str());
  return failed > 0 || missing > 0 ? kSolverFailure : kOk;
}

}  // namespace seatfe::cli
