// The cost of one seating configuration, phase by phase (docs/theory/study.md ST-2): building
// and meshing, the explicit settle (cycles, time per cycle, the share of contact), Newton's
// phase (iterations, time), measuring, and the peak memory, in one Markdown row with the machine;
// then a second row with the sub-phases of the settle (element forces, contact with its search
// updates and assembly, stable steps and mass scaling, feedback and output) and of the Newton
// phase (residuals and tangents, factorisations, solves). bench/run_study_benchmark.sh keeps
// the two tables of bench/README.md.
// Usage: bench_study [--full] [--spa DEG] [--elform 10|13] [--threads N]
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "lanes_environment.hpp"
#include "machine.hpp"
#include "seatfe/study/case_setup.hpp"
#include "seatfe/study/seating.hpp"
#include "seatfe/study/seating_run.hpp"

using namespace seatfe;

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
/// "t (p %)": seconds and their share of `of`.
std::string share(double t, double of) {
  char b[64];
  std::snprintf(b, sizeof b, "%.1f (%.0f %%)", t, 100.0 * t / std::max(of, 1e-300));
  return b;
}

/// The second row: the settle's and the Newton phase's sub-phases (solve::RunProfile; their
/// remainders are the vector updates, energies and the solvers' own bookkeeping).
void print_phases(const char* body, double spa, int elform, const study::StudyRun& run) {
  const solve::RunProfile& e = run.settle.profile;
  const double ws = run.settle.wall_s;
  const double rest_s = ws - e.elements_s - e.contact_s - e.step_s - e.report_s;
  const solve::RunProfile& q = run.equilibrium.profile;
  const double wq = run.equilibrium_wall_s;
  const double rest_q = wq - q.residual_s - q.factor_s - q.solve_s;
  std::printf(
      "| %s | %s SPA%g, ELFORM %d | %s | %s (refit %.1f, assembly %.1f) | %s | %s | %s | %ld "
      "(%ld with a tangent): %s (elements' tangents %.1f, their map %.1f, contact %.1f) | %ld: "
      "%s | %ld: %s | %s |\n",
      bench::cpu_name().c_str(), body, spa, elform, share(e.elements_s, ws).c_str(),
      share(e.contact_s, ws).c_str(), e.contact_refit_s, e.contact_assembly_s,
      share(e.step_s, ws).c_str(), share(e.report_s, ws).c_str(), share(rest_s, ws).c_str(),
      q.residuals, q.tangents, share(q.residual_s, wq).c_str(), q.tangent_s, q.tangent_map_s,
      q.newton_contact_s, q.factorisations, share(q.factor_s, wq).c_str(), q.solves,
      share(q.solve_s, wq).c_str(), share(rest_q, wq).c_str());
}
}  // namespace

int main(int argc, char** argv) {
  seatfe::bench::apply_lanes_environment();
  bool full = false;
  double spa = 0.0;
  int elform = 10, threads = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--full") {
      full = true;
    } else if (a == "--spa" && i + 1 < argc) {
      spa = std::atof(argv[++i]);
    } else if (a == "--elform" && i + 1 < argc) {
      elform = std::atoi(argv[++i]);
    } else if (a == "--threads" && i + 1 < argc) {
      threads = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr,
                   "usage: bench_study [--full] [--spa DEG] [--elform 10|13] "
                   "[--threads N]\n");
      return 1;
    }
  }
  const std::string data = std::string(SEATFE_SOURCE_DIR) + "/data";
  const auto t0 = std::chrono::steady_clock::now();
  study::SeatingCase c =
      study::case_from_angles(spa, 100.0, 1.74, 80.0, data + "/foam/seat_foam_estimated.csv");
  if (!full) study::use_coarse_body(c);
  study::apply_calibration(data + "/calibration/seatfe_calibration.toml", c);
  c.body.flesh_elform = elform;
  study::SeatingModel s = study::build_seating_model(c);
  const double t_build = seconds_since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  const study::StudyRun run =
      study::run_seating_study(s, study::StudyMethod::SettleThenEquilibrium, {}, threads);
  const double t_solve = seconds_since(t1);
  if (!run.ok()) {
    std::fprintf(stderr, "bench_study: the run failed: %s%s\n", run.settle.error.c_str(),
                 run.equilibrium.error.c_str());
    return 2;
  }
  const auto t2 = std::chrono::steady_clock::now();
  const measure::Frame f = study::study_frame(s, run);
  const double t_measure = seconds_since(t2);
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  const double settle_s = run.settle.wall_s;
  std::printf(
      "| %s | %s SPA%g, ELFORM %d, %zu elements | %.1f | %.1f (%ld cycles, %.1f ms each, "
      "contact %.0f %%) | %.1f (%d iterations) | %.2f | %.1f | %.2f |\n",
      bench::cpu_name().c_str(), full ? "default body" : "coarse body", spa, elform,
      s.model.num_elements() + s.model.shells.size(), t_build, settle_s, run.settle.cycles,
      1e3 * settle_s / static_cast<double>(run.settle.cycles),
      100.0 * run.settle.contact_wall_s / settle_s, run.equilibrium_wall_s, run.newton_iterations(),
      t_measure, t_build + t_solve + t_measure,
      static_cast<double>(ru.ru_maxrss) / (1024.0 * 1024.0));
  print_phases(full ? "default body" : "coarse body", spa, elform, run);
  std::printf("(CA_SP %.0f mm^2, PP_SP %.2f kPa, Fz_SP_G %.1f N)\n", *f.get("CA_SP_mm2"),
              *f.get("PP_SP_kPa"), f.forces->sp.g.fz);
  return 0;
}
