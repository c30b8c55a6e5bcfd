// seatfe run: the seating study for one configuration (docs/theory/study.md): build the body
// and the seat, let the body settle under gravity, measure what the experiment measured, write
// JSON, ParaView and PNG outputs and print the comparison with the measurement when one exists.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "args.hpp"
#include "commands.hpp"
#include "data_dir.hpp"
#include "exit_codes.hpp"
#include "lcm_publisher.hpp"
#include "options.hpp"
#include "run_outputs.hpp"
#include "seatfe/core/error.hpp"
#include "seatfe/generate/anthropometry.hpp"
#include "seatfe/io/experiment_tables.hpp"
#include "seatfe/io/foam_curve_file.hpp"
#include "seatfe/io/frame_json.hpp"
#include "seatfe/io/keyword_writer.hpp"
#include "seatfe/io/png_writer.hpp"
#include "seatfe/io/xsensor_reader.hpp"
#include "seatfe/measure/frame_comparison.hpp"
#include "seatfe/measure/map_comparison.hpp"
#include "seatfe/measure/pressure_metrics.hpp"
#include "seatfe/study/case_setup.hpp"
#include "seatfe/study/scenario.hpp"
#include "seatfe/study/seating.hpp"
#include "seatfe/study/seating_run.hpp"
#include "state_sink.hpp"
#include "terminal_progress.hpp"

namespace seatfe::cli {

namespace fs = std::filesystem;

namespace {

/// --recorded SUPPORT=FILE[,flip-rows][,flip-cols]: a recorded map to put beside the simulation
struct RecordedOption {
  std::string support, path;
  bool flip_rows = false, flip_cols = false;
  measure::PressureMap map;  ///< the mean of the export's frames, flipped as asked
  double threshold_kpa = 0.0;
  std::size_t frames = 0;
};

RecordedOption parse_recorded(const std::string& v) {
  RecordedOption r;
  const auto eq = v.find('=');
  if (eq == std::string::npos) throw std::invalid_argument("--recorded: expected SUPPORT=FILE");
  r.support = v.substr(0, eq);
  if (r.support != "SP" && r.support != "SB")
    throw std::invalid_argument("--recorded: the support is SP or SB, got " + r.support);
  std::string rest = v.substr(eq + 1);
  for (const std::string flag : {",flip-rows", ",flip-cols"})
    for (auto k = rest.find(flag); k != std::string::npos; k = rest.find(flag)) {
      (flag == ",flip-rows" ? r.flip_rows : r.flip_cols) = true;
      rest.erase(k, flag.size());
    }
  if (rest.empty()) throw std::invalid_argument("--recorded: no file for " + r.support);
  r.path = rest;
  return r;
}

/// Reads a --recorded export: the mean of its frames, flipped as asked (MS-10).
void read_recorded(RecordedOption& r) {
  const io::XsensorFile xs = io::read_xsensor(r.path);
  if (xs.frames.empty()) throw InputError(r.path, "the export has no frame");
  std::vector<measure::PressureMap> maps;
  for (const auto& fr : xs.frames) maps.push_back(fr.map);
  r.map = measure::flipped(measure::mean_map(maps), r.flip_rows, r.flip_cols);
  r.threshold_kpa = xs.threshold_kpa;
  r.frames = xs.frames.size();
}

/// A recording must fit the simulated mat of its support: InputError naming the file otherwise.
void check_recorded_fits(const RecordedOption& r, const study::SeatingModel& s) {
  const generate::Cushion* c =
      s.seat.find(r.support == "SP" ? measure::Support::SeatPan : measure::Support::SeatBack);
  if (!c) throw InputError(r.path, "the seat has no " + r.support + " cushion");
  const auto& m = c->mat;
  if (m.rows != r.map.rows || m.cols != r.map.cols ||
      std::abs(m.pitch - r.map.pitch) > 1e-6 * m.pitch)
    throw InputError(r.path, "the recorded map has " + std::to_string(r.map.rows) + " x " +
                                 std::to_string(r.map.cols) + " sensors of " +
                                 std::to_string(r.map.pitch) + " mm; the " + r.support +
                                 " mat has " + std::to_string(m.rows) + " x " +
                                 std::to_string(m.cols) + " of " + std::to_string(m.pitch));
}

struct Timer {
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  double lap() {
    const auto t = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(t - t0).count();
    t0 = t;
    return s;
  }
};

void print_table(const measure::Frame& sim, const measure::Frame& exp) {
  const auto rows = measure::compare_frames(sim, exp);
  std::printf("\n%s, simulation against experiment (Liu et al. 2023):\n",
              sim.configuration.c_str());
  std::printf("  %-18s %10s %10s %10s %8s\n", "quantity", "Exp", "Sim", "D", "D %");
  for (const auto& r : rows)
    std::printf("  %-18s %10.1f %10.1f %10.1f %7.1f%%\n", r.quantity.c_str(), r.experiment,
                r.simulation, r.d, r.d_pct);
  const double h = measure::mean_abs_d(rows, {"Fx_SB_G", "Fx_SP_G", "Fx_FS_G"});
  const double v = measure::mean_abs_d(rows, {"Fz_SB_G", "Fz_SP_G", "Fz_FS_G"});
  std::printf(
      "  mean |D| global forces: horizontal %.1f N, vertical %.1f N "
      "(reference model: 22.3 N, 15.5 N)\n",
      h, v);
}

/// What was built: the body, the fitted seat, the sliding interface, the skin, the model's size.
void print_model_summary(const study::SeatingModel& s, const study::SeatingCase& sc) {
  const auto& B = s.body;
  std::printf(
      "  body: %zu tetrahedra (%zu nodes), %zu segments, %zu joints, %.3f kg; meshed in "
      "%.1f s; worst flesh tetrahedron quality %.3f\n",
      B.elements, B.nodes, B.segments.size(), B.joints.size(), B.mass_kg, B.mesh_seconds,
      B.min_quality);
  std::printf(
      "  seat pan length %.1f mm; foot support at x %.1f, z %.1f mm; IT apexes %.1f mm "
      "apart, %.1f mm of tissue below\n",
      s.seat.spec.seat_pan ? s.seat.spec.seat_pan->length : 0.0,
      s.seat.spec.foot_support ? s.seat.spec.foot_support->x : 0.0,
      s.seat.spec.foot_support ? s.seat.spec.foot_support->z : 0.0,
      (B.it_apex[0] - B.it_apex[1]).norm(), B.tissue_under_it_mm);
  if (B.it_sliding_contact != 0)
    std::printf(
        "  sliding interface at the ITs: %zu flesh nodes on %zu triangles within %.0f mm of the "
        "apexes (contact %lld)\n",
        B.it_sliding_nodes, B.it_sliding_faces, sc.body.it_sliding_radius,
        static_cast<long long>(B.it_sliding_contact));
  if (sc.body.skin_thickness > 0.0) {
    std::size_t n = 0;
    double area = 0.0, kg = 0.0;
    for (const auto& bs : B.segments) n += bs.skin_elements, area += bs.skin_area, kg += bs.skin_kg;
    std::printf("  skin: %zu membrane triangles, %.1f mm thick, %.2f m^2, %.2f kg (BD-10)\n", n,
                sc.body.skin_thickness, area * 1e-6, kg);
  }
  if (B.cavity != 0)
    std::printf("  abdominal cavity: %zu triangles, %.2f l of fluid, K %.3g MPa (BD-12)\n",
                B.cavity_faces, B.cavity_volume_mm3 * 1e-6, sc.body.cavity_bulk);
  std::printf("  model: %zu elements (%zu of them skin membranes), %zu nodes\n",
              s.model.num_elements() + s.model.shells.size(), s.model.shells.size(),
              s.model.num_nodes());
}

/// The frame's support forces, the sliding interface's state and every metric (the terminal).
void print_forces_and_metrics(const measure::Frame& frame, const study::SeatingModel& s,
                              const solve::RunResult& rr) {
  const auto& B = s.body;
  const auto& f = *frame.forces;
  std::printf(
      "\n  forces on the supports (N, global): SB (%.1f, %.1f)  SP (%.1f, %.1f)  FS "
      "(%.1f, %.1f);  Sum_Fx %.1f, Sum_Fz %.1f (weight %.1f N)\n",
      f.sb.global.x(), f.sb.global.z(), f.sp.global.x(), f.sp.global.z(), f.fs.global.x(),
      f.fs.global.z(), f.sum_fx, f.sum_fz, s.weight_n);
  for (const auto& ir : rr.contacts)  // the sliding interface at the ITs (BD-9): still tied?
    if (ir.kind == "contact" && B.it_sliding_contact != 0 && ir.id == B.it_sliding_contact)
      std::printf(
          "  sliding interface at the ITs: %d flesh nodes tied, force of the flesh on the pelvis "
          "(%.1f, %.1f, %.1f) N, gap change at most %.2f mm\n",
          ir.active_nodes, ir.force_on_master.x(), ir.force_on_master.y(), ir.force_on_master.z(),
          ir.max_penetration);
  for (const auto& [k, v] : frame.metrics) std::printf("  %s = %.2f\n", k.c_str(), v);
}

}  // namespace

/// The measured frame of this run's configuration: the same seat (SPA and SP2BA) and the
/// measured subject (the reference subject's stature and mass, no dimension overridden), found
/// whatever the run's name. `why` says why none applies when the seat was measured.
std::optional<measure::Frame> measurement_of(const std::vector<measure::Frame>& table, double spa,
                                             double sp2ba, double stature_m, double mass_kg,
                                             bool dims_given, std::string& why) {
  const generate::Anthropometry subject;  // the measured subject (BD-1)
  for (const auto& e : table) {
    if (std::abs(e.spa_deg - spa) > 1e-9 || std::abs(e.sp2ba_deg - sp2ba) > 1e-9) continue;
    const bool same = std::abs(1000.0 * stature_m - subject.stature_mm) < 0.5 &&
                      std::abs(mass_kg - subject.mass_kg) < 0.05 && !dims_given;
    if (same) return e;
    char b[200];
    std::snprintf(b, sizeof b,
                  "%s was measured on the reference subject (%.2f m, %.0f kg, dimensions scaled "
                  "from them), not on this run's person",
                  e.configuration.c_str(), subject.stature_mm / 1000.0, subject.mass_kg);
    why = b;
  }
  return std::nullopt;
}

/// The command line of `seatfe run` (run_usage); the case and method come from the scenario
/// where the command line leaves them.
struct RunArgs {
  std::string scenario_path, out, calibration, experiments, deck, data = default_data_dir();
  bool have_spa = false, coarse = false, vtu = true;
  io::VtuEncoding vtu_format = io::VtuEncoding::Binary;
  double mesh_density = 1.0;
  // from the command line; empty: the scenario's ("quasi-static" without one)
  std::string method;
  double stature = 1.74, mass = 80.0, spa = 0.0, sp2ba = 100.0;
  double settle = study::SeatingCase{}.settle_time_s, dt2ms = study::SeatingCase{}.dt2ms;
  double it_sliding = -1.0;                          // < 0: the body's default
  double skin = -1.0;                                // < 0: the calibration file's
  std::vector<std::pair<std::string, double>> dims;  // --dim NAME=MM
  std::vector<RecordedOption> recorded;              // --recorded SUPPORT=FILE
  int threads = 0;
  std::string lcm_url, lcm_log, trial = "run";
  double lcm_rate = 10.0;
  solve::LogLevel log_level = solve::LogLevel::Quiet;  // --log
};

/// The command line into `r`; -1 to go on, else the exit code (parse()).
int parse_run_args(const std::vector<std::string>& args, RunArgs& r) {
  const auto app = make_app(
      "seatfe run",
      "Builds the seated body (from stature and mass) and the seat of one configuration, lets "
      "the body settle under gravity, measures support forces, pressure maps and tissue under "
      "the ischial tuberosities, writes the outputs and compares them with the measurement of "
      "the same configuration when data/experiments/ has one. Give a SCENARIO file, or --spa "
      "DEG with --sp2ba, --stature and --mass.");
  app->add_option("scenario", r.scenario_path, "a scenario file (data/scenarios/)")
      ->type_name("SCENARIO");
  app->add_option("--spa", r.spa, "seat pan angle, deg (instead of a scenario)")
      ->check(finite())
      ->type_name("DEG");
  app->add_option("--sp2ba", r.sp2ba, "seat pan to backrest angle, deg")
      ->check(finite())
      ->type_name("DEG");
  app->add_option("--stature", r.stature, "the subject's stature, m")
      ->check(finite())
      ->type_name("M");
  app->add_option("--mass", r.mass, "the subject's mass, kg")->check(finite())->type_name("KG");
  app->add_option("--out", r.out, "output folder (default out/NAME)")->type_name("DIR");
  app->add_flag_callback(
      "--quasi-static,--polish", [&r] { r.method = "quasi-static"; },
      "the static equilibrium (the default): an explicit settle, then "
      "Newton's method (KINSOL) from the settled state (study.md ST-2)");
  app->add_flag_callback(
      "--explicit", [&r] { r.method = "explicit"; },
      "the explicit settle only (dynamics, damped; no Newton's method)");
  app->add_flag_callback(
      "--implicit-only", [&r] { r.method = "implicit-only"; },
      "the static equilibrium by a quasi-static load path from the release, "
      "no explicit phase (slower; study.md ST-2)");
  std::vector<std::string> dims, recorded;
  app->add_option("--dim", dims,
                  "a measured body dimension replacing the one scaled from stature and mass "
                  "(repeatable; e.g. thigh_circumference=640; names in docs/user-guide.md, "
                  "\"Body dimensions\")")
      ->type_name("NAME=MM")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app->add_flag("--coarse", r.coarse, "the coarse body (about 15k elements, for quick checks)");
  app->add_option("--mesh-density", r.mesh_density,
                  "about D times the body's elements (its element sizes times D^(-1/3); the "
                  "cushions keep theirs), for mesh studies")
      ->check(finite_in(0.01, 30.0))
      ->type_name("D");
  app->add_option("--data", r.data,
                  "the data folder (share/seatfe of the installation, or the repository's "
                  "data/ from a build tree)")
      ->type_name("DIR");
  app->add_option("--calibration", r.calibration,
                  "tuned parameters (default DIR/calibration/seatfe_calibration.toml)")
      ->type_name("FILE");
  app->add_option("--experiments", r.experiments, "measured tables (default DIR/experiments)")
      ->type_name("DIR");
  app->add_option("--settle", r.settle, "settling time, s")
      ->check(finite_in(1e-9, 1e6))
      ->type_name("S");
  app->add_option("--it-sliding", r.it_sliding,
                  "the flesh on the pelvis within MM of an IT apex slides on the bone "
                  "(frictionless, normal gap held; default 40; 0: tied)")
      ->check(finite_in(0.0, 200.0))
      ->type_name("MM")
      ->default_str("");
  app->add_option("--skin", r.skin,
                  "a membrane skin MM thick on the body (the reference model's 1 mm shells; "
                  "default: the calibration file's, 0 none)")
      ->check(finite_in(0.0, 5.0))
      ->type_name("MM")
      ->default_str("");
  double dt2ms = -r.dt2ms;
  app->add_option("--mass-scaling", dt2ms,
                  "explicit: elements below this step get mass without weight (0: none)")
      ->check(finite())
      ->type_name("DT");
  app->add_option("--threads", r.threads, "OpenMP threads")
      ->check(whole_in(1, 4096))
      ->type_name("N")
      ->default_str("");
  app->add_option("--deck", r.deck, "also write the built model as a keyword deck")
      ->type_name("FILE");
  app->add_flag("!--no-vtu", r.vtu, "no ParaView files");
  std::string vtu = "binary", log = "quiet";
  app->add_option("--vtu-format", vtu, "binary (appended), zlib (appended, compressed) or ascii")
      ->check(parses_as([](const std::string& v) { vtu_encoding(v); }))
      ->type_name("F");
  app->add_option("--recorded", recorded,
                  "a recorded map of the SP or SB mat (XSENSOR export, the mean of its frames; "
                  "rows as the simulated map, row 0 at the pan's rear or the backrest's bottom "
                  "edge, or flipped): written beside the simulated one "
                  "(NAME_SP_vs_recorded.png) and compared (repeatable)")
      ->type_name("SUPPORT=FILE[,flip-rows][,flip-cols]")
      ->check(parses_as([](const std::string& v) { parse_recorded(v); }))
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  LcmOptions lcm;
  add_lcm_options(*app, lcm);
  app->add_option("--log", log,
                  "the solvers' diagnostics on stderr: quiet, info, stats (linear algebra "
                  "costs), debug, trace (KINSOL's lines)")
      ->check(parses_as([](const std::string& l) { solve::parse_log_level(l); }))
      ->type_name("LEVEL");
  app->add_option("--trial", r.trial, "trial id in the messages")->type_name("ID");
  app->footer(
      "--lcm publishes solver_status on SEATFE_STATUS, the supports' forces at every "
      "output state on SEATFE_FORCES_SIM, and at the end the frame (forces, metrics on "
      "SEATFE_METRICS_SIM, both maps on SEATFE_PRESSURE_SIM).\n\noutputs in DIR: "
      "NAME.json (the frame: forces, pressure metrics and maps, tissue), NAME.pvd + "
      "NAME_NNNN.vtu, NAME_SP.png and NAME_SB.png (simulated pressure maps), "
      "NAME_SP_vs_recorded.png (with --recorded).");
  if (const int code = parse(*app, args); code >= 0) return code;
  try {
    r.have_spa = app->count("--spa") > 0;
    if (r.scenario_path.empty() == !r.have_spa)
      throw std::invalid_argument("give a SCENARIO file or --spa DEG (not both)");
    for (const std::string& v : dims) {
      const auto eq = v.find('=');
      if (eq == std::string::npos || eq == 0)
        throw std::invalid_argument("--dim: expected NAME=MM, got " + v);
      r.dims.emplace_back(v.substr(0, eq), whole_number(v.substr(eq + 1), "--dim " + v));
    }
    for (const std::string& v : recorded) r.recorded.push_back(parse_recorded(v));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "seatfe run: %s (seatfe run --help)\n", e.what());
    return kUsage;
  }
  r.dt2ms = -std::abs(dt2ms);
  r.vtu_format = vtu_encoding(vtu);
  r.log_level = solve::parse_log_level(log);
  r.lcm_url = lcm.url, r.lcm_log = lcm.log, r.lcm_rate = lcm.rate_hz;
  if (r.calibration.empty()) r.calibration = r.data + "/calibration/seatfe_calibration.toml";
  if (r.experiments.empty()) r.experiments = r.data + "/experiments";
  return -1;
}

/// The Newton phase's outcome printed: its iterations, residual and sums of forces, or why it
/// failed (the outputs are then the settled state's). False when it ran and failed.
bool report_equilibrium(const study::StudyRun& run, const study::SeatingModel& s) {
  if (run.equilibrium_ran && run.equilibrium.ok) {
    const auto* q = run.static_solver.get();
    const auto after =
        measure::seat_forces(q->contact()->results(), s.links, s.seat.tilts(), s.weight_n);
    std::printf(
        "  static equilibrium in %.1f s: %d Newton iterations (%s linear solver), "
        "residual %.2g of the reference force; Sum_Fx %.2g, Sum_Fz %.2g N\n",
        run.equilibrium_wall_s, run.newton_iterations(),
        solve::linear_solver_name(q->linear_solver()),
        q->steps().empty() ? 0.0 : q->steps().back().residual, after.sum_fx, after.sum_fz);
    const std::string sliding = q->contact()->sliding_summary();
    std::printf("  friction at the equilibrium: %s\n",
                sliding.empty() ? "no contact node at the friction limit" : sliding.c_str());
    if (!run.equilibrium.note.empty())
      std::printf("  static equilibrium: %s\n", run.equilibrium.note.c_str());
  } else if (run.equilibrium_ran) {
    // the outputs are the settled state's; the exit status says the method failed
    std::fprintf(stderr,
                 "seatfe run: solver failure: the static equilibrium from the settled state "
                 "failed (%s); the outputs are the settled state's\n",
                 run.equilibrium.error.c_str());
    return false;
  }
  return true;
}

/// Each recorded map beside its simulated one (MS-10), corrected to the load cells' normal force
/// of the configuration when it was measured (f_corr, MS-5): the pair's image and its
/// comparison printed. False, with the message printed, when an image cannot be written.
bool compare_recorded_maps(const std::vector<RecordedOption>& recorded, const measure::Frame& frame,
                           const std::optional<measure::Frame>& measured, const std::string& base) {
  for (const RecordedOption& r : recorded) {
    const auto it = frame.maps.find(r.support);
    if (it == frame.maps.end()) continue;
    const double th = std::max(frame.threshold_kpa, r.threshold_kpa);
    measure::PressureMap rec = r.map;
    double th_rec = th;  // corrected: the loaded sensors are the non-zero ones (MS-5)
    std::string how = "not corrected: no measured force";
    if (measured && measured->forces) {
      const auto& sf = r.support == "SP" ? measured->forces->sp : measured->forces->sb;
      const double fn = -sf.l.fz;  // the body presses along -z local (MS-1)
      if (fn > 0.0 && measure::pressure_metrics(rec, th).force_n > 0.0) {
        const double fc = measure::correction_factor(rec, fn, th);
        rec = measure::corrected(rec, fn, th);
        th_rec = 1e-12;
        char b[96];
        std::snprintf(b, sizeof b, "corrected to the load cells' %.1f N, f_corr %.2f", fn, fc);
        how = b;
      }
    }
    const auto pm = measure::pressure_metrics(rec, th_rec);
    const auto c = measure::compare_maps(it->second, rec, th, th_rec);
    const std::string png = base + "_" + r.support + "_vs_recorded.png";
    try {
      io::write_pressure_pair_png(png, it->second, rec, 8, th);
    } catch (const InputError& e) {
      std::fprintf(stderr, "seatfe run: output error: %s\n", e.what());
      return false;
    }
    std::printf(
        "\n  recorded %s map %s (mean of %zu frames, threshold %.2f kPa, %s): CA %.0f mm^2, PP "
        "%.2f kPa, MP %.2f kPa\n"
        "    against the simulation: loaded sensors %d sim, %d recorded, %d both (overlap "
        "%.2f); difference RMS %.2f kPa, mean %+.2f kPa; centres of pressure %.1f mm apart, "
        "peaks %.1f mm; %s\n",
        r.support.c_str(), r.path.c_str(), r.frames, th, how.c_str(), pm.ca_mm2, pm.pp_kpa,
        pm.mp_kpa, c.loaded_sim, c.loaded_rec, c.loaded_both, c.overlap, c.rms_kpa, c.mean_kpa,
        c.cop_offset_mm, c.peak_offset_mm, png.c_str());
  }
  return true;
}

/// What the command line and the scenario make of the case: the case with its calibration, the
/// built model, the method, the measured dimensions shown.
struct RunCase {
  study::SeatingCase sc;
  study::SeatingModel s;
  bool quasi_static = false, equilibrium = false;
  std::vector<std::pair<std::string, double>> shown_dims;  // the scenario's, then --dim's
};

/// Builds the case and its model (the scenario's or the angles', the command line's options
/// over them, the calibration) and prints what it is; -1, or the exit code of an input error.
int build_run_case(RunArgs& ra, RunCase& rc) {
  auto& [sc, s, quasi_static, equilibrium, shown_dims] = rc;
  try {
    if (!ra.scenario_path.empty()) {
      const study::Scenario scn = study::read_scenario(ra.scenario_path);
      sc = study::case_from_scenario(scn);
      shown_dims = scn.dimensions;  // applied by case_from_scenario
      ra.stature = scn.stature_m;
      ra.mass = scn.mass_kg;
      if (ra.method.empty()) ra.method = scn.method;
      if (ra.out.empty()) ra.out = scn.out_dir;
      std::printf("seatfe run: scenario %s (foam: %s)\n", ra.scenario_path.c_str(),
                  scn.foam_status.c_str());
    } else {
      sc = study::case_from_angles(ra.spa, ra.sp2ba, ra.stature, ra.mass,
                                   ra.data + "/foam/seat_foam_estimated.csv");
    }
    // the command line's after the scenario's: they win (BD-2)
    for (const auto& [name, mm] : ra.dims) generate::set_dimension(sc.body.dims, name, mm);
    shown_dims.insert(shown_dims.end(), ra.dims.begin(), ra.dims.end());
    sc.settle_time_s = ra.settle;
    sc.dt2ms = ra.dt2ms;
    if (ra.method.empty()) ra.method = "quasi-static";  // the angles' case: the default
    // the command line wins over the scenario: the load path from the release, or the
    // explicit settle followed (by default) by Newton's method from the settled state
    quasi_static = ra.method == "implicit-only";
    equilibrium = ra.method == "quasi-static";
    if (ra.out.empty()) ra.out = "out/" + sc.name;
    if (ra.coarse) study::use_coarse_body(sc);
    if (ra.mesh_density != 1.0) study::scale_body_mesh(sc, ra.mesh_density);
    if (ra.it_sliding >= 0.0) sc.body.it_sliding_radius = ra.it_sliding;
    study::apply_calibration(ra.calibration, sc);
    if (ra.skin >= 0.0) sc.body.skin_thickness = ra.skin;  // the command line wins
    std::printf("  subject %.2f m, %.1f kg; SPA %.1f deg, SP2BA %.1f deg; %s\n", ra.stature,
                ra.mass, sc.seat.spa_deg, sc.seat.sp2ba_deg,
                quasi_static  ? "quasi-static load path from the release"
                : equilibrium ? "explicit settle, then the static equilibrium (KINSOL)"
                              : "explicit settle");
    if (!shown_dims.empty()) {  // measured dimensions in place of the scaled ones (BD-2)
      std::printf("  measured dimensions:");
      for (const auto& [name, mm] : shown_dims) std::printf(" %s %.1f mm", name.c_str(), mm);
      std::printf("\n");
    }
    for (RecordedOption& r : ra.recorded) read_recorded(r);  // before the solve: a bad file stops
    s = study::build_seating_model(sc);
    for (const RecordedOption& r : ra.recorded) check_recorded_fits(r, s);
  } catch (const InputError& e) {
    std::fprintf(stderr, "seatfe run: input error: %s\n", e.what());
    return kInputError;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "seatfe run: model error: %s\n", e.what());
    return kInputError;
  }
  return -1;
}

namespace {

/// Writes the frame (JSON, a PNG per map) and publishes it; false when a file cannot be written.
bool write_frame(const measure::Frame& frame, const std::string& base, LcmPublisher* pub,
                 const RunArgs& ra) {
  try {
    io::write_frame_json_file(frame, base + ".json");
    for (const auto& [code, map] : frame.maps)
      io::write_pressure_png(base + "_" + code + ".png", map, 8, 0.0, frame.threshold_kpa);
  } catch (const InputError& e) {
    std::fprintf(stderr, "seatfe run: output error: %s\n", e.what());
    return false;
  }
  if (!pub) return true;
  pub->publish(frame);
  const std::string where = ra.lcm_url + (ra.lcm_url.empty() || ra.lcm_log.empty() ? "" : " and ") +
                            (ra.lcm_log.empty() ? "" : "the log " + ra.lcm_log);
  std::printf("  published on %s: %ld status, %ld force, %ld metrics and %ld map messages\n",
              where.c_str(), pub->status_sent(), pub->forces_sent(), pub->metrics_sent(),
              pub->maps_sent());
  if (pub->not_sent() > 0)
    std::fprintf(stderr,
                 "seatfe run: %ld of those messages could not be sent (the connection to %s "
                 "was lost); the outputs are written\n",
                 pub->not_sent(), where.c_str());
  return true;
}

/// The comparison with the measurement of the same configuration (seat and person), if the
/// tables have one, and with the recorded maps; false when a recorded map cannot be written.
bool compare_with_measurement(const measure::Frame& frame, const RunArgs& ra, const RunCase& rc,
                              const std::string& base) {
  std::optional<measure::Frame> measured;
  std::string tables_error, not_measured;
  try {
    measured =
        measurement_of(io::read_experiment_frames(ra.experiments + "/experiment_forces.csv",
                                                  ra.experiments + "/experiment_pressure.csv"),
                       rc.sc.seat.spa_deg, rc.sc.seat.sp2ba_deg, ra.stature, ra.mass,
                       !rc.shown_dims.empty(), not_measured);
  } catch (const InputError& e) {
    tables_error = e.what();
  }
  if (!compare_recorded_maps(ra.recorded, frame, measured, base)) return false;
  if (!tables_error.empty())
    std::printf("\n  measured tables not read (%s): no comparison\n", tables_error.c_str());
  else if (measured)
    print_table(frame, *measured);
  else if (!not_measured.empty())
    std::printf("\n  %s: nothing to compare\n", not_measured.c_str());
  else
    std::printf("\n  no measurement of %s: nothing to compare (a blind prediction)\n",
                frame.configuration.c_str());
  return true;
}

/// The phases' times, and the settle's share of contact.
void print_times(const double (&t)[4], const std::string& out, const solve::RunResult& rr,
                 bool quasi_static) {
  std::printf(
      "\n  time: build and mesh %.1f s, solve %.1f s, measure %.1f s, write %.1f s; "
      "outputs in %s\n",
      t[0], t[1], t[2], t[3], out.c_str());
  if (!quasi_static && rr.wall_s > 0.0)
    std::printf(
        "  contact: %.1f s of the solver's %.1f s (%.1f %%), %ld cycles, %.1f ms per cycle\n",
        rr.contact_wall_s, rr.wall_s, 100.0 * rr.contact_wall_s / rr.wall_s, rr.cycles,
        1e3 * rr.wall_s / std::max(1L, rr.cycles));
}

/// Solves by the study's pipeline (study/seating_run.hpp, ST-2) with the run's outputs attached
/// to its phases; -1, or the exit code of an input or output error.
int solve_case(const RunArgs& ra, RunCase& rc, TerminalProgress& tp, study::StudyRun& run,
               std::unique_ptr<RunOutputs>& outputs) {
  RunOutputOptions o;
  o.out = ra.out;
  o.name = rc.sc.name;
  o.vtu = ra.vtu;
  o.vtu_encoding = ra.vtu_format;
  o.lcm_url = ra.lcm_url;
  o.lcm_log = ra.lcm_log;
  o.trial = ra.trial;
  o.lcm_rate = ra.lcm_rate;
  o.quasi_static = rc.quasi_static;
  o.equilibrium = rc.equilibrium;
  try {
    outputs = std::make_unique<RunOutputs>(rc.s, o, tp);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "seatfe run: output error: %s\n", e.what());
    return kOutputError;
  }
  const study::StudyMethod method = rc.quasi_static  ? study::StudyMethod::LoadPath
                                    : rc.equilibrium ? study::StudyMethod::SettleThenEquilibrium
                                                     : study::StudyMethod::SettleOnly;
  try {
    run = study::run_seating_study(rc.s, method, outputs->hooks(), ra.threads);
  } catch (const InputError& e) {
    tp.finish();
    std::fprintf(stderr, "seatfe run: input error: %s\n", e.what());
    return kInputError;
  }
  if (rc.quasi_static) outputs->finish_load_path(run.settle);
  if (!std::isnan(run.foot_support_raise_mm))
    std::printf(
        "  foot support: raised %.1f mm in the settle by the relaxed-leg rule, for the "
        "lower legs' %.1f N (%.1f N at the settle's end; study.md ST-10)\n",
        run.foot_support_raise_mm, run.foot_support_target_n, run.foot_support_settle_n);
  return -1;
}

}  // namespace

int run_command(const std::vector<std::string>& args) {
  RunArgs ra;
  if (const int code = parse_run_args(args, ra); code >= 0) return code;
  if (const std::string why = reach_lcm_url(ra.lcm_url); !why.empty()) {  // before any work
    std::fprintf(stderr, "seatfe run: output error: %s\n", why.c_str());
    return kOutputError;
  }
  if (ra.threads > 0) omp_set_num_threads(ra.threads);
  Timer timer;
  double t[4];  // build, solve, measure, write
  RunCase rc;
  if (const int code = build_run_case(ra, rc); code >= 0) return code;
  t[0] = timer.lap();
  print_model_summary(rc.s, rc.sc);
  std::error_code ec;
  fs::create_directories(ra.out, ec);
  if (ec) {
    std::fprintf(stderr, "seatfe run: output error: cannot create %s\n", ra.out.c_str());
    return kOutputError;
  }
  if (!ra.deck.empty()) {
    try {
      io::write_keyword_file(rc.s.model, ra.deck);
    } catch (const InputError& e) {
      std::fprintf(stderr, "seatfe run: output error: %s\n", e.what());
      return kOutputError;
    }
  }
  TerminalProgress tp(false);
  tp.set_log_level(ra.log_level);
  study::StudyRun run;
  std::unique_ptr<RunOutputs> outputs;
  if (const int code = solve_case(ra, rc, tp, run, outputs); code >= 0) return code;
  const solve::RunResult& rr = run.settle;
  const bool equilibrium_failed = !report_equilibrium(run, rc.s);
  tp.finish();
  t[1] = timer.lap();
  if (!rr.ok) std::fprintf(stderr, "seatfe run: solver failure: %s\n", rr.error.c_str());
  std::printf("  solve: %ld %s, %.1f s\n", rr.cycles, rc.quasi_static ? "steps" : "cycles", t[1]);
  measure::Frame frame;
  try {
    const auto tissue = study::measure_tissue_under_its(rc.s, run.displacement());
    frame = study::seating_frame(rc.s, *run.contact(), tissue);
    frame.trial_id = ra.trial;
    frame.time = rr.time;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "seatfe run: measuring failed: %s\n", e.what());
    return kSolverFailure;
  }
  t[2] = timer.lap();
  const std::string base = (fs::path(ra.out) / rc.sc.name).string();
  if (!write_frame(frame, base, outputs->publisher(), ra)) return kOutputError;
  t[3] = timer.lap();
  print_forces_and_metrics(frame, rc.s, rr);
  if (!compare_with_measurement(frame, ra, rc, base)) return kOutputError;
  print_times(t, ra.out, rr, rc.quasi_static);
  return rr.ok && !equilibrium_failed ? kOk : kSolverFailure;
}

}  // namespace seatfe::cli
