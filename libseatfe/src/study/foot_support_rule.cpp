#include "seatfe/study/foot_support_rule.hpp"

#include <algorithm>
#include <cmath>

#include "seatfe/core/error.hpp"

namespace seatfe::study {
namespace {

/// Volume and first moment of the tetrahedra of `parts` (reference coordinates).
void add_tet_moments(const Model& m, Id part, double& volume, Vec3& moment) {
  for (const ElementBlock& b : m.blocks) {
    if (b.part_id != part || b.type != ElementType::Tet4) continue;
    for (std::size_t e = 0; e < b.size(); ++e) {
      const int* c = &b.connectivity[4 * e];
      const Vec3& a = m.coords[c[0]];
      // V = |(b - a) . ((c - a) x (d - a))| / 6, centroid the nodes' mean
      const double v =
          std::abs((m.coords[c[1]] - a).dot((m.coords[c[2]] - a).cross(m.coords[c[3]] - a))) / 6.0;
      volume += v;
      moment += v * 0.25 * (a + m.coords[c[1]] + m.coords[c[2]] + m.coords[c[3]]);
    }
  }
}

Vec3 sole_centre(const SeatingModel& s, double side_y) {
  Vec3 sum = Vec3::Zero();
  int n = 0;
  if (const NodeSet* ns = s.model.find_node_set(s.body.foot_node_set))
    for (int i : ns->nodes)
      if (s.model.coords[i].y() * side_y > 0.0) sum += s.model.coords[i], ++n;
  if (n == 0) throw InputError("foot support rule", "a foot has no sole nodes");
  return sum / n;
}

}  // namespace

Vec3 foot_support_normal(const SeatingModel& s) {
  if (s.seat.foot_wall)
    for (const RigidWall& w : s.model.rigid_walls)
      if (w.id == *s.seat.foot_wall) return (w.head - w.tail).normalized();
  throw InputError("foot support rule", "the seat has no foot support");
}

std::array<RelaxedLeg, 2> relaxed_legs(const SeatingModel& s) {
  std::array<RelaxedLeg, 2> legs{};
  const double g = s.weight_n / s.body.mass_kg;  // N per kg
  const Vec3 n = foot_support_normal(s);
  int k = 0;
  for (const generate::BodyJoint& j : s.body.joints) {
    const bool knee = (j.a == generate::Segment::FemurL || j.a == generate::Segment::FemurR) &&
                      (j.b == generate::Segment::ShankL || j.b == generate::Segment::ShankR);
    if (!knee || k == 2) continue;
    const generate::BodySegment& seg = s.body.segments[static_cast<int>(j.b)];
    RelaxedLeg& L = legs[k++];
    double v = 0.0;
    Vec3 mv = Vec3::Zero();
    add_tet_moments(s.model, seg.bone_part, v, mv);
    add_tet_moments(s.model, seg.flesh_part, v, mv);
    if (v <= 0.0) throw InputError("foot support rule", "the " + j.name + "'s shank has no mass");
    L.weight_n = seg.mass_kg * g;
    L.knee = j.position;
    L.centre = mv / v;  // one density for a segment's bone and flesh (BD-3)
    L.sole = sole_centre(s, j.position.y());
    // moments about the knee's lateral axis (y): the normal force N n at the sole balances the
    // weight -W z at the centre, (s - k) x N n + (c - k) x (-W z) = 0 along y (ST-10)
    const Vec3 rs = L.sole - L.knee, rc = L.centre - L.knee;
    const double lever = rs.z() * n.x() - rs.x() * n.z();
    if (std::abs(lever) < 1.0)
      throw InputError("foot support rule", "the " + j.name + "'s sole is on its vertical");
    L.load_n = -L.weight_n * rc.x() / lever;
  }
  if (k != 2)
    throw InputError("foot support rule", "the body has no two knees (femur-shank joints)");
  return legs;
}

FootSupportServo::FootSupportServo(Id wall, const Vec3& normal, double target_n)
    : wall_(wall), n_(normal.normalized()), target_(target_n) {}

double FootSupportServo::update(double t, const solve::ExplicitSolver& solver) {
  double load = 0.0;
  if (const auto* cs = solver.contact())
    for (const auto& r : cs->results())
      if (r.kind == "rigid_wall" && r.id == wall_) load = -r.force_on_master.dot(n_);
  const double dt = std::max(0.0, t - t_);
  t_ = t;
  // the wall's force averaged over about 20 ms (exponential, a = dt / tau): the servo follows
  // the legs' settling, not the contact's cycle-to-cycle noise
  load_ += std::min(1.0, dt / 0.02) * (load - load_);
  // an integral servo (ST-10): the support rises while the feet carry less than the target
  const double speed =
      std::clamp(gain_mm_per_ns * (target_ - load_), -max_speed_mm_s, max_speed_mm_s);
  raise_ = std::clamp(raise_ + speed * dt, min_raise_mm, max_raise_mm);
  return raise_;
}

std::shared_ptr<FootSupportServo> attach_foot_support_rule(const SeatingModel& s,
                                                           solve::ExplicitSolver& settle) {
  if (s.foot_rule_curve == 0) return nullptr;
  double target = 0.0;
  for (const RelaxedLeg& L : relaxed_legs(s))
    target += s.foot_rule == FootSupportRule::LowerLegWeight ? L.weight_n : L.load_n;
  auto servo =
      std::make_shared<FootSupportServo>(*s.seat.foot_wall, foot_support_normal(s), target);
  settle.add_curve_feedback(s.foot_rule_curve, [servo](double t, const solve::ExplicitSolver& sv) {
    return servo->update(t, sv);
  });
  return servo;
}

void hold_foot_support(SeatingModel& s, const FootSupportServo& servo) {
  for (Curve& c : s.model.curves)
    if (c.id == s.foot_rule_curve) c.a = {0.0, 1e6}, c.o = {servo.raise_mm(), servo.raise_mm()};
}

}  // namespace seatfe::study
