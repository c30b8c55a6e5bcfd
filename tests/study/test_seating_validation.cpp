// Validation of the seating study on the coarse body (study.md, ST-1..3) against the measured
// SPA0 and SPA10 (data/experiments, Liu et al. 2023), by the default path (the explicit
// settle, then Newton's method to the static equilibrium): the body is in equilibrium (|Sum_Fx|,
// |Sum_Fz| within 1 % of its weight), the seat pan carries the measured vertical force within 5 %,
// and the backrest's horizontal force is more negative at SPA10 than at SPA0 as measured. Label
// `validation`; a few minutes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "seatfe/io/experiment_tables.hpp"
#include "seatfe/solve/explicit_solver.hpp"
#include "seatfe/study/case_setup.hpp"
#include "seatfe/study/scenario.hpp"
#include "seatfe/study/seating.hpp"
#include "seatfe/study/seating_run.hpp"

using namespace seatfe;

namespace {

// The case as `seatfe run data/scenarios/NAME.toml --coarse` builds it, run by the same
// pipeline (study/seating_run.hpp: the explicit settle, then Newton's method; study.md ST-2)
measure::Frame settle(const std::string& name) {
  const auto scn =
      study::read_scenario(std::string(SEATFE_SOURCE_DIR) + "/data/scenarios/" + name + ".toml");
  study::SeatingCase c = study::case_from_scenario(scn);
  study::use_coarse_body(c);
  study::apply_calibration(
      std::string(SEATFE_SOURCE_DIR) + "/data/calibration/seatfe_calibration.toml", c);
  study::SeatingModel s = study::build_seating_model(c);
  const study::StudyRun run =
      study::run_seating_study(s, study::StudyMethod::SettleThenEquilibrium);
  EXPECT_TRUE(run.settle.ok) << run.settle.error;
  EXPECT_TRUE(run.equilibrium_ran);
  EXPECT_TRUE(run.equilibrium.ok) << run.equilibrium.error;
  EXPECT_GT(run.newton_iterations(), 0) << "the Newton phase ran";
  // the calibration's foot support rule moved the support up to the lower legs (ST-10; the
  // coarse body: 13.1 mm at SPA0, 27.0 mm at SPA10) and left the feet carrying their weight
  EXPECT_GT(run.foot_support_raise_mm, 1.0) << name;
  EXPECT_NEAR(run.foot_support_settle_n, run.foot_support_target_n,
              0.25 * run.foot_support_target_n)
      << name;
  return study::study_frame(s, run);
}

const std::map<std::string, measure::Frame>& frames() {
  static const auto f = [] {
    std::map<std::string, measure::Frame> out;
    for (const char* n : {"SPA0", "SPA10"}) out[n] = settle(n);
    return out;
  }();
  return f;
}

const measure::Frame& measured(const std::string& name) {
  static const auto e = io::read_experiment_frames(
      std::string(SEATFE_SOURCE_DIR) + "/data/experiments/experiment_forces.csv",
      std::string(SEATFE_SOURCE_DIR) + "/data/experiments/experiment_pressure.csv");
  for (const auto& f : e)
    if (f.configuration == name) return f;
  throw std::runtime_error("no measurement " + name);
}

}  // namespace

// One test (ctest runs each test in its own process: the two settling runs are done once)
TEST(SeatingValidation, CoarseBodyOnSpa0AndSpa10AgainstTheMeasurements) {
  for (const auto& [name, f] : frames()) {
    const double w = f.forces->body_weight_n;
    std::printf("%s: Sum_Fx %.2f N, Sum_Fz %.2f N (weight %.1f N)\n", name.c_str(),
                f.forces->sum_fx, f.forces->sum_fz, w);
    EXPECT_LT(std::abs(f.forces->sum_fx), 0.01 * w) << name;
    EXPECT_LT(std::abs(f.forces->sum_fz), 0.01 * w) << name;
    const double sim = f.forces->sp.g.fz, exp = measured(name).forces->sp.g.fz;
    std::printf("%s: Fz_SP_G sim %.1f N, exp %.1f N (%.1f %%)\n", name.c_str(), sim, exp,
                100.0 * (sim - exp) / std::abs(exp));
    EXPECT_NEAR(sim, exp, 0.05 * std::abs(exp)) << name;
  }
  const double f0 = frames().at("SPA0").forces->sb.g.fx, f10 = frames().at("SPA10").forces->sb.g.fx;
  std::printf("Fx_SB_G: SPA0 %.1f N, SPA10 %.1f N (measured %.1f, %.1f)\n", f0, f10,
              measured("SPA0").forces->sb.g.fx, measured("SPA10").forces->sb.g.fx);
  EXPECT_LT(f10, f0);
  // Regression guards on every compared measure, against the measurements of SPA0 and SPA10:
  // the mean |D| of the global forces within a few newtons of the reference model's own (22.3
  // N horizontal, 15.5 N vertical; the coarse body: 7.7 / 3.8 N at SPA0, 7.6 / 7.4 N at SPA10),
  // the seat pan's pressure metrics and shares, and the backrest's area, each with a margin
  // over what the coarse body gives (in the comments) that a regression would use up.
  auto d = [](const measure::Frame& f, const measure::Frame& e, const char* k) {
    return *f.get(k) - *e.get(k);
  };
  for (const auto& [name, f] : frames()) {
    const auto& e = measured(name);
    const auto& F = *f.forces;
    const auto& E = *e.forces;
    const double h = (std::abs(F.sb.g.fx - E.sb.g.fx) + std::abs(F.sp.g.fx - E.sp.g.fx) +
                      std::abs(F.fs.g.fx - E.fs.g.fx)) /
                     3.0;
    const double v = (std::abs(F.sb.g.fz - E.sb.g.fz) + std::abs(F.sp.g.fz - E.sp.g.fz) +
                      std::abs(F.fs.g.fz - E.fs.g.fz)) /
                     3.0;
    std::printf("%s: mean |D| %.1f N horizontal, %.1f N vertical\n", name.c_str(), h, v);
    EXPECT_LT(h, 10.0) << name;
    EXPECT_LT(v, 10.0) << name;
    auto rel = [&](const char* k) { return d(f, e, k) / *e.get(k); };
    EXPECT_LT(std::abs(rel("CA_SP_mm2")), 0.04) << name;  // +0.9 %, -0.7 %
    EXPECT_LT(std::abs(rel("PP_SP_kPa")), 0.24) << name;  // -10.9 %, -21.7 %
    EXPECT_LT(std::abs(rel("MP_SP_kPa")), 0.05) << name;  // -2.1 %, +0.7 %
    EXPECT_LT(std::abs(rel("CA_SB_mm2")), 0.30) << name;  // -21.3 %, -25.1 %
    for (const char* k : {"P_I_pct", "P_II_pct", "P_III_pct", "P_IV_pct"})
      EXPECT_LT(std::abs(d(f, e, k)), 8.0) << name << " " << k;  // at most 7.1 points
  }
  // from SPA0 to SPA10 these change the way they were measured: the backrest takes more of
  // the body (Fx_SB, Fz_SB more negative, its contact area larger) and the seat pan less of
  // its weight with more shear (Fx_SP up, Fz_SP less negative). The foot support's changes go
  // the wrong way (Fx_FS_G -1.3 N against +2.2, Fz_FS_G +6.4 against -7.5 measured), so only
  // their size is checked below
  const auto& a = *frames().at("SPA0").forces;
  const auto& b = *frames().at("SPA10").forces;
  const auto& ea = *measured("SPA0").forces;
  const auto& eb = *measured("SPA10").forces;
  struct Change {
    const char* name;
    double sim, exp, bound;
  };
  // each change against the measured one (the coarse body's miss in the comment): within the
  // 15 N the model is meant to meet, tighter where it does better, so that a regression shows
  const Change changes[] = {
      {"Fx_SB_G", b.sb.g.fx - a.sb.g.fx, eb.sb.g.fx - ea.sb.g.fx, 6.0},   // 1.8 N
      {"Fz_SB_G", b.sb.g.fz - a.sb.g.fz, eb.sb.g.fz - ea.sb.g.fz, 14.0},  // 10.4 N
      {"Fx_SP_G", b.sp.g.fx - a.sp.g.fx, eb.sp.g.fx - ea.sp.g.fx, 6.0},   // 1.3 N
      {"Fz_SP_G", b.sp.g.fz - a.sp.g.fz, eb.sp.g.fz - ea.sp.g.fz, 13.0},  // 9.2 N
      {"Fx_FS_G", b.fs.g.fx - a.fs.g.fx, eb.fs.g.fx - ea.fs.g.fx, 7.0},   // 3.5 N
      {"Fz_FS_G", b.fs.g.fz - a.fs.g.fz, eb.fs.g.fz - ea.fs.g.fz, 15.0},  // 13.9 N
  };
  for (const Change& c : changes) {
    std::printf("%s SPA0 -> SPA10: %+.1f N (measured %+.1f)\n", c.name, c.sim, c.exp);
    EXPECT_LT(std::abs(c.sim - c.exp), c.bound) << c.name;
  }
  EXPECT_LT(b.sb.g.fx, a.sb.g.fx);
  EXPECT_LT(b.sb.g.fz, a.sb.g.fz);
  EXPECT_GT(b.sp.g.fx, a.sp.g.fx);
  EXPECT_GT(b.sp.g.fz, a.sp.g.fz);
  EXPECT_GT(*frames().at("SPA10").get("CA_SB_mm2"), *frames().at("SPA0").get("CA_SB_mm2"));
}
