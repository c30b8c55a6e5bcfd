#include "seatfe/study/case_setup.hpp"

#include <cmath>
#include <cstdio>

#include "seatfe/generate/anthropometry.hpp"
#include "seatfe/io/foam_curve_file.hpp"

namespace seatfe::study {

SeatingCase case_from_scenario(const study::Scenario& scn) {
  SeatingCase c;
  c.name = scn.name;
  c.seat = scn.seat;
  c.pan_length_from_body = scn.pan_length_from_body;
  c.foot_support_from_body = scn.foot_support_from_body;
  c.body.dims = generate::scaled_anthropometry(scn.stature_m, scn.mass_kg);  // BD-1
  for (const auto& [name, mm] : scn.dimensions) generate::set_dimension(c.body.dims, name, mm);
  return c;
}

SeatingCase case_from_angles(double spa_deg, double sp2ba_deg, double stature_m, double mass_kg,
                             const std::string& foam_csv) {
  SeatingCase c;
  char name[64];
  std::snprintf(name, sizeof name, "SPA%g_SP2BA%g", spa_deg, sp2ba_deg);
  c.name = name;
  c.seat.spa_deg = spa_deg;
  c.seat.sp2ba_deg = sp2ba_deg;
  const auto curve = io::read_foam_curve(foam_csv);
  c.seat.seat_pan->foam.curve = curve.curve;
  c.seat.backrest->foam.curve = curve.curve;
  c.seat.backrest->foam.shape = 5.0;  // docs/reference/experiment.md: backrest SHAPE 5
  c.body.dims = generate::scaled_anthropometry(stature_m, mass_kg);  // BD-1
  return c;
}

void scale_body_mesh(SeatingCase& c, double density) {
  const double h = std::cbrt(1.0 / density);  // sizes for `density` times the elements (ST-9)
  c.body.fine_size *= h;
  c.body.coarse_size *= h;
  c.body.limb_size *= h;
  c.body.facet_distance *= h;
}

void use_coarse_body(SeatingCase& c) {
  c.body.fine_size = 16.0;
  c.body.coarse_size = 36.0;
  c.body.limb_size = 48.0;
  c.body.facet_distance = 2.5;
  for (auto* cushion : {&c.seat.seat_pan, &c.seat.backrest})
    if (*cushion) (*cushion)->element_size = 25.4, (*cushion)->thickness_divisions = 2;
}

solve::QuasiStaticOptions static_equilibrium_options() {
  solve::QuasiStaticOptions o;
  o.pseudo_transient = true;
  // friction's stick stiffness a hundredth of the normal penalty (contact.md CT-5a)
  o.friction_stiffness_scale = 0.01;
  // the unregularised residual to 1e-4 of the reference force (QS-5; about 0.1 N on the seated
  // body, whose reference force is 0.6-2.5 kN), fifty times tighter than the 5e-3 of the mean
  // force that CalculiX and Abaqus take by default; below it the full body's continuation
  // crawls where a foot is at the friction limit on the foot support (SPA0 with the
  // calibration with a fixed foot support raise: 1e-4 after 12 pseudo-time steps, 60 s;
  // 1.5e-5 after 28 more; study.md ST-2)
  o.tolerance = 1e-4;
  return o;
}

std::unique_ptr<solve::QuasiStaticSolver> static_equilibrium_from(
    const SeatingModel& s, const solve::ExplicitSolver& settled, double time,
    solve::RunResult& result, solve::Observer* observer, int threads) {
  solve::QuasiStaticOptions o = static_equilibrium_options();
  o.threads = threads;
  auto qs = std::make_unique<solve::QuasiStaticSolver>(s.model, o);
  qs->start_from(settled.displacement(), settled.histories(), time, settled.contact());
  result = qs->run(observer);
  return qs;
}

solve::QuasiStaticOptions use_quasi_static(SeatingModel& s) {
  constexpr int kSteps = 4;  // the settling, then the raise in the other three
  s.model.controls.implicit = true;
  s.model.controls.end_time = 1.0;
  // gravity at full strength from the first step, the body held by the regularisation until
  // it rests on the seat (pseudo-transient continuation, QS-6a; study.md ST-2): a ramped load
  // leaves the body resting on a few nodes at the first steps, barely supported
  for (const BodyLoad& bl : s.model.body_loads)
    for (Curve& g : s.model.curves)
      if (g.id == bl.curve_id) {
        g.a = {0.0, 1.0};
        g.o = {1.0, 1.0};
      }
  // the foot support's raise (ST-4) after the body has settled, over the last three quarters of
  // the load path: raised with the first step, it would push up the feet of a body that is
  // still in the air
  for (const RigidWall& w : s.model.rigid_walls)
    for (Curve& r : s.model.curves)
      if (w.motion_curve != 0 && r.id == w.motion_curve && !r.o.empty()) {
        const double raise = r.o.back();
        r.a = {0.0, 1.0 / kSteps, 1.0};
        r.o = {0.0, 0.0, raise};
      }
  solve::QuasiStaticOptions o = static_equilibrium_options();
  o.initial_steps = kSteps;
  return o;
}

}  // namespace seatfe::study
