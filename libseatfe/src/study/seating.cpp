// One seating configuration: build, measure (docs/theory/study.md, ST-1..3).
#include "seatfe/study/seating.hpp"

#include <chrono>
#include <cmath>

#include "seatfe/core/error.hpp"
#include "seatfe/io/toml_reader.hpp"
#include "seatfe/study/seat_frame.hpp"

namespace seatfe::study {

void apply_calibration(const std::string& path, SeatingCase& c) {
  generate::BodySpec& b = c.body;
  const io::TomlDocument d = io::read_toml_file(path);
  struct J {
    const char* name;
    generate::JointSpec* spec;
  };
  const J joints[] = {{"spine", &b.spine}, {"neck", &b.neck},         {"hip", &b.hip},
                      {"knee", &b.knee},   {"shoulder", &b.shoulder}, {"elbow", &b.elbow}};
  std::vector<std::string> keys{"flesh.c10_mpa",          "flesh.pr",
                                "flesh.elform",           "foot_support.raise_mm",
                                "foot_support.rule",      "release.backrest_gap_mm",
                                "posture.knee_angle_deg", "foam.stress_scale",
                                "body.thigh_girth_scale", "body.skin_thickness_mm",
                                "friction.backrest",      "friction.seat_pan",
                                "body.lumbar_setback_mm", "body.abdominal_cavity",
                                "body.cleft_blend_mm",    "body.cavity_bulk_mpa",
                                "friction.foot_support"};
  for (const J& j : joints) keys.push_back(std::string("joints.") + j.name + "_k_rot_nmm");
  d.only(keys);
  // the key's value (fallback when absent) if ok(value), else an error at its line
  auto checked = [&](const std::string& key, double fallback, auto ok, const char* expected) {
    const double v = d.number(key, fallback);
    if (!ok(v))
      throw InputError(d.where(key), key + ": expected " + expected + ", got " + std::to_string(v));
    return v;
  };
  auto positive = [&](const std::string& key, double fallback) {
    return checked(
        key, fallback, [](double v) { return v > 0.0; }, "a positive number");
  };
  const double raise = checked(
      "foot_support.raise_mm", c.foot_support_raise_mm,
      [](double v) { return std::abs(v) <= 100.0; }, "a height change within +-100 mm");
  FootSupportRule rule_kind =
      d.has("foot_support.raise_mm") ? FootSupportRule::Raise : c.foot_support_rule;
  if (d.has("foot_support.rule")) {  // the foot support's height by a rule (ST-10)
    const std::string rule = d.string("foot_support.rule", "");
    const std::string where = d.where("foot_support.rule");
    if (d.has("foot_support.raise_mm"))
      throw InputError(where, "foot_support.rule: a rule and a fixed raise_mm exclude each other");
    if (rule == "lower-leg-weight")
      rule_kind = FootSupportRule::LowerLegWeight;
    else if (rule == "lower-leg-moment")
      rule_kind = FootSupportRule::LowerLegMoment;
    else
      throw InputError(where,
                       "foot_support.rule: expected \"lower-leg-weight\" or "
                       "\"lower-leg-moment\", got \"" +
                           rule + "\"");
  }
  b.flesh_c10 = positive("flesh.c10_mpa", b.flesh_c10);
  b.flesh_pr = d.number("flesh.pr", b.flesh_pr);
  b.flesh_elform = static_cast<int>(checked(
      "flesh.elform", b.flesh_elform, [](double v) { return v == 10.0 || v == 13.0; },
      "10 (one-point tetrahedron) or 13 (nodal-pressure tetrahedron)"));
  for (const J& j : joints)  // rotational joint stiffness, N mm/rad (BD-6)
    j.spec->k_rot = positive(std::string("joints.") + j.name + "_k_rot_nmm", j.spec->k_rot);
  c.foot_support_raise_mm = raise;
  c.foot_support_rule = rule_kind;
  if (d.has("release.backrest_gap_mm"))  // the back's clearance at release (BD-8)
    b.backrest_gap = checked(
        "release.backrest_gap_mm", 0.0, [](double v) { return v >= 0.0 && v <= 100.0; },
        "0 to 100 mm");
  // the factor on the foam curve's stress, both cushions (SE-2; the reference study's 1.15 on
  // its measured curves is the default, the estimated curve's level may be tuned: ST-4)
  if (d.has("foam.stress_scale")) {
    const double f = checked(
        "foam.stress_scale", 1.0, [](double v) { return v >= 0.2 && v <= 5.0; }, "0.2 to 5");
    for (auto* cu : {&c.seat.seat_pan, &c.seat.backrest})
      if (*cu) (*cu)->foam.stress_scale = f;
  }
  // the Coulomb coefficients of the body on the cushions and of the feet on the foot support
  // (CT-5; the reference model's 0.1 and 0.4 by default); a support the seat lacks is skipped
  const struct {
    const char* key;
    double* coefficient;
  } frictions[] = {
      {"friction.backrest", c.seat.backrest ? &c.seat.backrest->friction : nullptr},
      {"friction.seat_pan", c.seat.seat_pan ? &c.seat.seat_pan->friction : nullptr},
      {"friction.foot_support", c.seat.foot_support ? &c.seat.foot_support->friction : nullptr}};
  for (const auto& f : frictions)
    if (d.has(f.key) && f.coefficient)
      *f.coefficient = checked(
          f.key, *f.coefficient, [](double v) { return v >= 0.0 && v <= 1.0; }, "0 to 1");
  // the seated thigh section's girth over the thigh circumference (BD-4)
  b.thigh_girth_scale = checked(
      "body.thigh_girth_scale", b.thigh_girth_scale, [](double v) { return v >= 0.7 && v <= 1.5; },
      "0.7 to 1.5");
  // the membrane skin's thickness (BD-10; 0: none)
  b.skin_thickness = checked(
      "body.skin_thickness_mm", b.skin_thickness, [](double v) { return v >= 0.0 && v <= 5.0; },
      "0 (no skin) to 5 mm");
  // the lower back's clearance from the backrest beyond the upper back's (BD-4)
  b.lumbar_setback = checked(
      "body.lumbar_setback_mm", b.lumbar_setback, [](double v) { return v >= 0.0 && v <= 60.0; },
      "0 to 60 mm");
  // the gluteal cleft's blend width between the cheeks (BD-4)
  if (d.has("body.cleft_blend_mm"))
    b.cleft_blend = checked(
        "body.cleft_blend_mm", b.cleft_blend, [](double v) { return v >= 1.0 && v <= 50.0; },
        "1 to 50 mm");
  // the abdominal cavity and its fluid's bulk modulus (BD-12)
  b.abdominal_cavity = d.boolean("body.abdominal_cavity", b.abdominal_cavity);
  b.cavity_bulk = positive("body.cavity_bulk_mpa", b.cavity_bulk);
  // the shank's angle forward of the seat-pan normal, one for every configuration (BD-4)
  b.knee_angle_deg = checked(
      "posture.knee_angle_deg", b.knee_angle_deg, [](double v) { return v >= -10.0 && v <= 60.0; },
      "-10 to 60 degrees");
}

SeatingModel build_seating_model(const SeatingCase& c) {
  const auto t0 = std::chrono::steady_clock::now();
  SeatingModel s;
  s.name = c.name;
  generate::BodyPosture posture;
  posture.spa_deg = c.seat.spa_deg;
  posture.sp2ba_deg = c.seat.sp2ba_deg;
  posture.foot_angle_deg = c.seat.foot_support ? c.seat.foot_support->angle_deg : 0.0;
  s.body = generate::add_body(s.model, c.body, posture);
  s.body_node_count = s.model.coords.size();
  generate::SeatSpec seat = c.seat;
  const generate::SeatSpec fitted = generate::seat_for_body(c.seat, s.body);
  if (c.pan_length_from_body && seat.seat_pan) seat.seat_pan->length = fitted.seat_pan->length;
  if (c.foot_support_from_body && seat.foot_support) seat.foot_support = fitted.foot_support;
  s.seat = generate::add_seat(s.model, seat);
  generate::BodyContact bc;
  bc.surface = {SurfaceRef::Kind::PartSet, s.body.part_set};
  bc.foot_node_set = seat.foot_support ? s.body.foot_node_set : 0;
  s.links = generate::attach_body(s.model, s.seat, bc);
  // gravity on everything (the seat's foam too; its bottom is fixed) (ST-1)
  Curve g;
  g.id = c.body.first_id + 95;
  g.a = {0.0, 1e6};
  g.o = {1.0, 1.0};
  s.model.curves.push_back(g);
  s.model.body_loads.push_back({2, g.id, c.gravity});
  const bool rule = c.foot_support_rule != FootSupportRule::Raise && c.foot_support_from_body;
  if ((rule || c.foot_support_raise_mm != 0.0) && s.seat.foot_wall) {
    // the subject's foot support height (ST-10): by the relaxed-knee rule, a curve that the
    // settle's servo sets (EX-13); or a fixed raise along the normal over the first 0.2 s of
    // the settling, then held (a shorter run ends part of the way up: raised faster, 45 mm in
    // 10 ms of a 20 ms run, the soles' elements inverted)
    Curve r;
    r.id = c.body.first_id + 96;
    const double tr = 0.2, h = rule ? 0.0 : c.foot_support_raise_mm;
    r.a = {0.0, tr, 1e6};
    r.o = {0.0, h, h};
    s.model.curves.push_back(r);
    if (rule) s.foot_rule_curve = r.id, s.foot_rule = c.foot_support_rule;
    // the servo's wall by penalty (RWPNAL -1, CT-12): a constraint wall moved every cycle makes
    // the soles chatter (its force comes in single-cycle impulses, the settle does not come to
    // rest), a penalty wall's force is a spring's; the Newton phase takes walls by penalty too
    if (rule) s.model.controls.contact_rwpnal = -1.0;
    for (RigidWall& w : s.model.rigid_walls)
      if (w.id == *s.seat.foot_wall) {
        w.motion_curve = r.id;
        w.motion_kind = 1;  // displacement (OPT = 1)
        w.motion_dir = (w.head - w.tail).normalized();
      }
  }
  s.weight_n = s.body.mass_kg * 1e-3 * c.gravity;
  // the settling run (ST-2): mass damping near critical for the slowest settling mode, the
  // body sinking into flesh and foam: D = 2 omega, omega^2 = g / delta with delta = 100 mm
  // (the coarse body's sums decayed as that mode, omega about 10 /s, study.md)
  Controls& k = s.model.controls;
  k.end_time = c.settle_time_s;
  k.damping = c.damping > 0 ? c.damping : 2.0 * std::sqrt(c.gravity / 100.0);
  k.dt2ms = c.dt2ms;
  k.output_interval = c.settle_time_s / 10.0;
  s.model.title = "seatfe seating " + c.name;
  s.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

std::vector<TissueResult> measure_tissue_under_its(const SeatingModel& s,
                                                   const std::vector<double>& u) {
  const Id pelvis = s.body.segments[static_cast<int>(generate::Segment::Pelvis)].bone_part;
  const auto flesh0 = measure::boundary_triangles(s.model, s.body.flesh_parts);
  const auto bone0 = measure::boundary_triangles(s.model, {pelvis});
  const auto flesh1 = measure::boundary_triangles(s.model, s.body.flesh_parts, &u);
  const auto bone1 = measure::boundary_triangles(s.model, {pelvis}, &u);
  // the ITs' apexes move with the pelvis: follow the bone node nearest each apex
  std::vector<Vec3> moved;
  for (const Vec3& apex : s.body.it_apex) {
    std::size_t best = 0;
    double bd = 1e300;
    for (const auto& eb : s.model.blocks) {
      if (eb.part_id != pelvis) continue;
      for (int n : eb.connectivity) {
        const double dd = (s.model.coords[n] - apex).squaredNorm();
        if (dd < bd) bd = dd, best = static_cast<std::size_t>(n);
      }
    }
    moved.push_back(apex + Vec3(u[3 * best], u[3 * best + 1], u[3 * best + 2]));
  }
  std::vector<TissueResult> out;
  for (double d : {20.0, 50.0}) {
    TissueResult r;
    r.diameter_mm = d;
    for (std::size_t k = 0; k < moved.size(); ++k) {
      const Vec3& apex = s.body.it_apex[k];
      const auto pre = measure::measure_tissue(flesh0, bone0, {apex.x(), apex.y(), d});
      const auto post = measure::measure_tissue(flesh1, bone1, {moved[k].x(), moved[k].y(), d});
      r.sides.push_back(measure::tissue_change(pre, post));
    }
    out.push_back(r);
  }
  return out;
}

measure::Frame seating_frame(const SeatingModel& s, const contact::ContactSystem& contact,
                             const std::vector<TissueResult>& tissue) {
  study::SeatFrameInput in;
  in.seat = &s.seat;
  in.links = &s.links;
  in.contact = &contact;
  in.coords = &s.model.coords;
  in.body_weight_n = s.weight_n;
  in.configuration = s.name;
  in.trial_id = "seatfe";
  in.time = s.model.controls.end_time;
  measure::Frame f = study::seat_frame(in);
  for (const auto& t : tissue) measure::add_tissue_metrics(f, t.diameter_mm, t.sides);
  return f;
}

}  // namespace seatfe::study
