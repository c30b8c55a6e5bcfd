// Joints (discrete beams between rigid bodies, rigid.md RB-5): a compound pendulum on a
// revolute joint swings with the closed-form small-angle period (explicit); a rotational spring
// under a couple settles at the closed-form angle (explicit and quasi-static); a rigid bar on a
// rotational spring sags under gravity to the closed-form angle (quasi-static).
#include <gtest/gtest.h>

#include <cmath>

#include "seatfe/core/error.hpp"
#include "seatfe/io/keyword_reader.hpp"
#include "seatfe/io/keyword_writer.hpp"
#include "seatfe/rigid/joint.hpp"
#include "seatfe/solve/explicit_solver.hpp"
#include "seatfe/solve/quasi_static_solver.hpp"
#include "support/block_model.hpp"

using namespace seatfe;

namespace {

/// The angle where a rotational spring k balances a moment M cos(theta) (the load keeps its
/// direction while the arm turns): k theta = M cos(theta), by Newton.
double spring_angle(double k, double M) {
  double th = 0.1;
  for (int it = 0; it < 50; ++it) th -= (k * th - M * std::cos(th)) / (k + M * std::sin(th));
  return th;
}

/// A fixed rigid box (part 1) and a free rigid box (part 2) with one extra node each at `pivot`,
/// joined by a discrete beam of the given law.
Model two_bodies(const BoxSpec& fixed, BoxSpec free_box, const Vec3& pivot,
                 const LinearDiscreteBeam& law, double density) {
  Model m;
  m.sections.push_back({1, 1, 0.1});
  Section beam;
  beam.id = 2;
  beam.elform = 6;
  beam.beam = true;
  m.sections.push_back(beam);
  m.materials.push_back({1, "ground", density, RigidMaterial{1.0, 0.3, 1, 7, 7}});
  m.materials.push_back({2, "body", density, RigidMaterial{1.0, 0.3}});
  m.materials.push_back({3, "joint", 0.0, law});
  m.parts.push_back({1, "ground", 1, 1});
  m.parts.push_back({2, "body", 1, 2});
  m.parts.push_back({3, "joint", 2, 3});
  add_box(m, fixed);
  free_box.part_id = 2;
  free_box.first_node_id = 1000;
  free_box.first_element_id = 1000;
  add_box(m, free_box);
  for (Id id : {9001, 9002}) {  // the joint's two nodes, one carried by each body
    m.node_ids.push_back(id);
    m.coords.push_back(pivot);
  }
  const int n1 = static_cast<int>(m.num_nodes()) - 2, n2 = n1 + 1;
  m.extra_nodes.push_back({1, 0, {n1}});
  m.extra_nodes.push_back({2, 0, {n2}});
  m.beams.push_back({1, 3, n1, n2});
  return m;
}

namespace {

/// The compound pendulum: a 20 mm bar hanging from a revolute joint about x (stiff everywhere
/// but the hinge), started on a small swing under gravity.
Model pendulum_model() {
  BoxSpec ground;
  ground.origin = Vec3(-1, -1, 0);
  ground.size = Vec3(2, 2, 2);
  BoxSpec bar;
  bar.origin = Vec3(-1, -1, -20);
  bar.size = Vec3(2, 2, 20);
  bar.divisions = {1, 1, 4};
  LinearDiscreteBeam rev;  // revolute about x: stiff everywhere but the hinge
  rev.tk = Vec3(1e3, 1e3, 1e3);
  rev.rk = Vec3(0.0, 1e4, 1e4);
  Model m = two_bodies(ground, bar, Vec3::Zero(), rev, 1e-6);
  test::add_constant_curve(m, 1);
  m.body_loads.push_back({2, 1, 9810.0});  // gravity -z
  const double theta0 = 0.02;              // rad/s start: a small swing about x
  m.initial_velocities.push_back({2, theta0, Vec3::Zero(), Vec3::Zero(), Vec3::UnitX()});
  m.controls.end_time = 1.0;
  m.controls.output_interval = 1e-4;
  return m;
}

/// The times the swinging body's centre crosses y = 0 upward, interpolated between states.
struct Crossings : solve::Observer {
  const solve::ExplicitSolver* ex = nullptr;
  double prev_y = 0.0, prev_t = 0.0;
  std::vector<double> t_up;
  void output(const solve::StateView& v) override {
    const double y = ex->rigid_bodies()[1].xc.y();
    if (v.time > 0.0 && prev_y < 0.0 && y >= 0.0)  // upward crossing, interpolated
      t_up.push_back(prev_t + (v.time - prev_t) * (-prev_y) / (y - prev_y));
    prev_y = y;
    prev_t = v.time;
  }
};

/// Runs the pendulum and gives its period: the mean spacing of at least `min_crossings`
/// upward zero crossings of the bar's centre.
void measure_period(solve::ExplicitSolver& ex, std::size_t min_crossings, double& period) {
  Crossings obs;
  obs.ex = &ex;
  const auto r = ex.run(&obs);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_GE(obs.t_up.size(), min_crossings);
  period = (obs.t_up.back() - obs.t_up.front()) / (obs.t_up.size() - 1);
}

}  // namespace

TEST(Joints, CompoundPendulumHasTheSmallAnglePeriod) {
  const Model m = pendulum_model();
  solve::ExplicitSolver ex(m);
  const auto& b = ex.rigid_bodies()[1];
  const double d = b.xc.norm();  // pivot to centre of mass
  // the body's own inertia about the hinge axis x (parallel-axis theorem)
  const Mat3 J = b.R * b.inertia.asDiagonal() * b.R.transpose();
  const double Ip = J(0, 0) + b.mass * d * d;
  const double T = 2 * M_PI * std::sqrt(Ip / (b.mass * 9810.0 * d));  // closed form
  double measured = 0.0;
  ASSERT_NO_FATAL_FAILURE(measure_period(ex, 3u, measured));
  std::printf("pendulum: period %.6f s, closed form %.6f s (%+.3f %%)\n", measured, T,
              100 * (measured / T - 1));
  EXPECT_NEAR(measured, T, 0.005 * T);
}

/// The couple problem: a box on a soft-in-z rotational spring, +-F y at x = +-a.
struct Couple {
  Model m;
  int np = -1;
  double F = 10.0, a = 5.0, k = 1e3;
};
Couple couple_model() {
  Couple c;
  BoxSpec ground;
  ground.origin = Vec3(-5, -5, -12);
  ground.size = Vec3(10, 10, 2);
  BoxSpec box;
  box.origin = Vec3(-5, -5, -5);
  box.size = Vec3(10, 10, 10);
  box.divisions = {2, 2, 2};
  LinearDiscreteBeam spring;
  spring.tk = Vec3(1e4, 1e4, 1e4);
  spring.rk = Vec3(1e5, 1e5, c.k);  // soft about z
  c.m = two_bodies(ground, box, Vec3(0, 0, -5), spring, 1e-6);
  int nm = -1;
  for (std::size_t i = 0; i < c.m.num_nodes(); ++i) {
    if (c.m.node_ids[i] < 1000 || c.m.node_ids[i] > 9000) continue;
    const Vec3& p = c.m.coords[i];
    if (std::abs(p.y()) < 1e-9 && std::abs(p.z()) < 1e-9) {
      if (std::abs(p.x() - 5) < 1e-9) c.np = static_cast<int>(i);
      if (std::abs(p.x() + 5) < 1e-9) nm = static_cast<int>(i);
    }
  }
  EXPECT_GE(c.np, 0);
  EXPECT_GE(nm, 0);
  test::add_constant_curve(c.m, 1);
  c.m.nodal_loads.push_back({0, {c.np}, 2, 1, c.F});
  c.m.nodal_loads.push_back({0, {nm}, 2, 1, -c.F});
  return c;
}

double couple_angle(const Couple& c) { return spring_angle(c.k, 2 * c.F * c.a); }

double turned(const Model& m, const std::vector<double>& u, int n) {
  const Vec3 p = m.coords[n] + Vec3(u[3 * n], u[3 * n + 1], u[3 * n + 2]);
  return std::atan2(p.y(), p.x());
}

TEST(Joints, RotationalSpringUnderACoupleReachesTheClosedFormAngle) {
  Couple c = couple_model();
  c.m.controls.damping = 300.0;  // near critical for the soft mode
  c.m.controls.end_time = 0.5;
  solve::ExplicitSolver ex(c.m);
  const auto r = ex.run();
  ASSERT_TRUE(r.ok) << r.error;
  const double th = couple_angle(c), angle = turned(c.m, ex.displacement(), c.np);
  std::printf("rotational spring, explicit: angle %.6f rad, closed form %.6f rad\n", angle, th);
  EXPECT_NEAR(angle, th, 2e-3 * th);
}

TEST(Joints, QuasiStaticRotationalSpringUnderACouple) {
  Couple c = couple_model();
  c.m.controls.end_time = 1.0;
  solve::QuasiStaticSolver qs(c.m);
  const auto r = qs.run();
  ASSERT_TRUE(r.ok) << r.error;
  const double th = couple_angle(c), angle = turned(c.m, qs.displacement(), c.np);
  std::printf("rotational spring, quasi-static: angle %.8f rad, closed form %.8f rad\n", angle, th);
  EXPECT_NEAR(angle, th, 1e-5 * th);
}

// A horizontal rigid bar (length L along x from the hinge) on a rotational spring about y sags
// under gravity: k theta = m g d cos(theta), d the hinge-to-centre distance.
TEST(Joints, QuasiStaticBarSagsToTheClosedFormAngle) {
  BoxSpec ground;
  ground.origin = Vec3(-2, -1, -1);
  ground.size = Vec3(2, 2, 2);
  BoxSpec bar;
  bar.origin = Vec3(0, -1, -1);
  bar.size = Vec3(40, 2, 2);
  bar.divisions = {4, 1, 1};
  LinearDiscreteBeam spring;
  spring.tk = Vec3(1e4, 1e4, 1e4);
  spring.rk = Vec3(1e7, 50.0, 1e7);  // soft about y
  Model m = two_bodies(ground, bar, Vec3::Zero(), spring, 1e-6);
  Curve ramp;
  ramp.id = 1;
  ramp.a = {0.0, 1.0};
  ramp.o = {0.0, 1.0};
  m.curves.push_back(ramp);
  m.body_loads.push_back({2, 1, 9810.0});
  m.controls.end_time = 1.0;
  solve::QuasiStaticSolver qs(m);
  const auto r = qs.run();
  ASSERT_TRUE(r.ok) << r.error;
  const auto& b = qs.rigid_bodies()[1];
  const double d = 20.0, mg = b.mass * 9810.0;
  const double th = spring_angle(spring.rk.y(), mg * d);
  const double sag = std::atan2(-(b.xc.z()), b.xc.x());  // the centre went down by d sin(theta)
  std::printf("bar: sag %.8f rad, closed form %.8f rad\n", sag, th);
  EXPECT_NEAR(sag, th, 2e-3 * th);  // the hinge's translational springs give a little
  // the tangent against central differences at the sagged state and 0.3 rad off it: the arms'
  // turn, the exponential map and the hinge's rotation (RB-6); truncation error h^2 only
  for (double rot : {0.0, 0.3}) {
    const auto c = qs.check_tangent(0.1, rot);
    std::printf("bar tangent (turned %.1f rad): force %.3g / %.3g, moment %.3g / %.3g\n", rot,
                c.force_error, c.force_scale, c.moment_error, c.moment_scale);
    EXPECT_LT(c.force_error, 1e-7 * c.force_scale);
    EXPECT_LT(c.moment_error, 1e-7 * c.moment_scale);
  }
}

}  // namespace

namespace {
// Two rigid segments on a rigid floor with friction, hinged by a rotational spring: the first lies
// on the floor, the second sticks out over its end and bends down under gravity, k theta =
// W2 d cos(theta). The explicit solver (damped to rest) and the quasi-static solver agree on the
// bend within 1 %, and the floor carries both weights.
Model articulated() {
  Model m;
  m.sections.push_back({1, 1, 0.1});
  Section beam;
  beam.id = 2;
  beam.elform = 6;
  beam.beam = true;
  m.sections.push_back(beam);
  m.materials.push_back({1, "segment", 1e-6, RigidMaterial{1.0, 0.3}});
  m.materials.push_back({2, "segment", 1e-6, RigidMaterial{1.0, 0.3}});
  LinearDiscreteBeam hinge;
  hinge.tk = Vec3(1e3, 1e3, 1e3);
  hinge.rk = Vec3(1e5, 2000.0, 1e5);  // soft about y
  m.materials.push_back({3, "hinge", 0.0, hinge});
  m.parts.push_back({1, "thigh", 1, 1});
  m.parts.push_back({2, "shank", 1, 2});
  m.parts.push_back({3, "hinge", 2, 3});
  BoxSpec a;
  a.origin = Vec3(0, -5, 0);
  a.size = Vec3(40, 10, 10);
  a.divisions = {4, 1, 1};
  add_box(m, a);
  BoxSpec b;
  b.origin = Vec3(40.5, -5, 3);  // over the end, clear of the floor
  b.size = Vec3(20, 10, 7);
  b.divisions = {2, 1, 1};
  b.part_id = 2;
  b.first_node_id = 1000;
  b.first_element_id = 1000;
  add_box(m, b);
  for (Id id : {9001, 9002}) {
    m.node_ids.push_back(id);
    m.coords.push_back(Vec3(40.25, 0, 6.5));
  }
  const int n1 = static_cast<int>(m.num_nodes()) - 2;
  m.extra_nodes.push_back({1, 0, {n1}});
  m.extra_nodes.push_back({2, 0, {n1 + 1}});
  m.beams.push_back({1, 3, n1, n1 + 1});
  RigidWall floor;
  floor.id = 1;
  floor.tail = Vec3(0, 0, 0);
  floor.head = Vec3(0, 0, 1);
  floor.friction = 0.8;
  m.rigid_walls.push_back(floor);
  Curve g;
  g.id = 1;
  g.a = {0.0, 0.02, 1e6};  // ramped: no drop
  g.o = {0.0, 1.0, 1.0};
  m.curves.push_back(g);
  m.body_loads.push_back({2, 1, 9810.0});
  return m;
}

/// The shank's bend relative to the thigh: the angle between their bottom edges (nodes 0-4 of
/// the thigh, 20-22 of the shank).
double sag(const Model& m, const std::vector<double>& u) {
  auto at = [&](int n) { return Vec3(m.coords[n] + Vec3(u[3 * n], u[3 * n + 1], u[3 * n + 2])); };
  const Vec3 a = at(4) - at(0), b = at(22) - at(20);
  return std::atan2(a.cross(b).y(), a.dot(b));
}

TEST(Joints, ArticulatedBodyOnAFloorAgreesBetweenSolvers) {
  Model mq = articulated();
  mq.controls.end_time = 1.0;
  solve::QuasiStaticSolver qs(mq);
  const auto rq = qs.run();
  ASSERT_TRUE(rq.ok) << rq.error;
  Model me = articulated();
  me.controls.end_time = 0.4;
  me.controls.damping = 200.0;
  solve::ExplicitSolver ex(me);
  const auto re = ex.run();
  ASSERT_TRUE(re.ok) << re.error;
  const double s_q = sag(mq, qs.displacement()), s_e = sag(me, ex.displacement());
  const double W = (qs.rigid_bodies()[0].mass + qs.rigid_bodies()[1].mass) * 9810.0;
  std::printf(
      "articulated: sag quasi-static %.6f rad, explicit %.6f rad (%+.3f %%); floor force "
      "%.6g / %.6g N of %.6g N\n",
      s_q, s_e, 100 * (s_e / s_q - 1), rq.contacts[0].force_on_master.z(),
      re.contacts[0].force_on_master.z(), W);
  const auto& shank = qs.rigid_bodies()[1];
  const double W2 = shank.mass * 9810.0, d = 50.5 - 40.25, k = 2000.0;
  const double th = spring_angle(k, W2 * d);
  std::printf("articulated: closed form %.6f rad\n", th);
  EXPECT_NEAR(s_q, th, 0.01 * th);
  EXPECT_NEAR(s_e, s_q, 0.01 * s_q);
  EXPECT_NEAR(rq.contacts[0].force_on_master.z(), -W, 1e-4 * W);
  EXPECT_NEAR(re.contacts[0].force_on_master.z(), -W, 0.01 * W);
  // the tangent 0.05 rad off the solution, the floor's nodes sliding (RB-6, CT-10): exact with
  // the sliding law's non-symmetric term (without it the error was 5e-5 of the scale)
  const auto c = qs.check_tangent(0.0, 0.05);
  std::printf("articulated tangent: force %.3g / %.3g, moment %.3g / %.3g\n", c.force_error,
              c.force_scale, c.moment_error, c.moment_scale);
  EXPECT_LT(c.force_error, 1e-6 * c.force_scale);
  EXPECT_LT(c.moment_error, 1e-6 * c.moment_scale);
}
}  // namespace

namespace {
// A Neo-Hookean block bonded to a rigid plate that is turned a quarter turn about z by a
// prescribed rotation (*BOUNDARY_PRESCRIBED_MOTION_RIGID, DOF 7, VAD 2): no spurious stress, and
// the block follows the rotation, in both solvers (the quasi-static turn is exact).
Model turning_plate() {
  // the block off the axis: it is carried round
  Model m = test::plate_with_block(RigidMaterial{10.0, 0.3, 1, 7, 4}, Vec3(0, -5, 0));
  Curve c;  // a smooth quarter turn over 1 s
  c.id = 1;
  for (int k = 0; k <= 40; ++k) {
    const double t = k / 40.0;
    c.a.push_back(t);
    c.o.push_back(0.5 * M_PI * (t - std::sin(2 * M_PI * t) / (2 * M_PI)));
  }
  m.curves.push_back(c);
  m.rigid_motions.push_back({1, 7, 2, 1, 1.0});
  m.controls.end_time = 1.0;
  return m;
}

template <class Solver>
void check_turned(const Model& m, const Solver& s, double pos_tol, double stress_tol) {
  const Mat3 Rz = Eigen::AngleAxisd(0.5 * M_PI, Vec3::UnitZ()).toRotationMatrix();
  const Vec3 c = s.rigid_bodies()[0].xc;  // the turn is about the body's centre (held)
  const auto& u = s.displacement();
  std::vector<double> x(3 * m.num_nodes());
  double worst = 0.0;
  for (std::size_t i = 0; i < m.num_nodes(); ++i) {
    for (int k = 0; k < 3; ++k) x[3 * i + k] = m.coords[i][k] + u[3 * i + k];
    bool used = false;
    for (const auto& eb : m.blocks)
      for (int n : eb.connectivity) used = used || n == static_cast<int>(i);
    if (used)
      worst = std::max(
          worst,
          (Vec3(x[3 * i], x[3 * i + 1], x[3 * i + 2]) - (c + Rz * (m.coords[i] - c))).norm());
  }
  double smax = 0.0;
  for (std::size_t k = 0; k < s.blocks().size(); ++k)
    for (std::size_t e = 0; e < s.blocks()[k].size(); ++e) {
      double s6[6];
      element::element_cauchy(s.blocks()[k], e, x.data(), s.history(k).data(), s6);
      for (double v : s6) smax = std::max(smax, std::abs(v));
    }
  std::printf("turned plate: position error %.3g mm, largest stress %.3g MPa\n", worst, smax);
  EXPECT_LT(worst, pos_tol);
  EXPECT_LT(smax, stress_tol);
}

// The multigrid (QS-3g) on rigid bodies with joints and contact, whose Newton steps are solved
// to 1e-6: the direct path's bend and floor force
TEST(Joints, ArticulatedBodyOnAFloorWithTheMultigrid) {
  double s[2], f[2];
  for (int k = 0; k < 2; ++k) {
    Model m = articulated();
    m.controls.end_time = 1.0;
    solve::QuasiStaticOptions o;
    o.linear_solver = k == 0 ? solve::LinearSolverKind::Direct : solve::LinearSolverKind::Iterative;
    solve::QuasiStaticSolver qs(m, o);
    const auto r = qs.run();
    ASSERT_TRUE(r.ok) << r.error;
    s[k] = sag(m, qs.displacement());
    f[k] = r.contacts[0].force_on_master.z();
  }
  EXPECT_NEAR(s[1], s[0], 1e-4 * std::abs(s[0]));
  EXPECT_NEAR(f[1], f[0], 1e-5 * std::abs(f[0]));
}

TEST(RigidExplicit, PrescribedQuarterTurnCarriesTheBlockUnstrained) {
  const Model m = turning_plate();
  solve::ExplicitSolver ex(m);
  const auto r = ex.run();
  ASSERT_TRUE(r.ok) << r.error;
  check_turned(m, ex, 1e-2, 1e-4);  // inertia of the carried block: a small transient strain
}

TEST(RigidQuasiStatic, PrescribedQuarterTurnCarriesTheBlockUnstrained) {
  const Model m = turning_plate();
  solve::QuasiStaticSolver qs(m);
  const auto r = qs.run();
  ASSERT_TRUE(r.ok) << r.error;
  check_turned(m, qs, 1e-8, 1e-9);
}
}  // namespace

// MAT_067 (rigid.md, RB-8): the same couple on a joint whose rotation about z follows a curve
// that steepens twentyfold past 0.05 rad (a stop): c(theta) = 2 F a cos(theta) lands on the
// stiff branch, theta = 0.05 + (100 cos theta - 50) / 20000, about half the linear spring's
// angle, in both solvers. The axis energy is the exact integral of the curve.
namespace {
Couple stopped_couple() {
  Couple c = couple_model();
  Curve stop;
  stop.id = 41;
  stop.a = {-0.1, -0.05, 0.0, 0.05, 0.1};
  stop.o = {-1050.0, -50.0, 0.0, 50.0, 1050.0};
  c.m.curves.push_back(stop);
  for (auto& mat : c.m.materials)
    if (auto* db = std::get_if<LinearDiscreteBeam>(&mat.law)) db->curve[5] = 41;
  return c;
}
double stopped_angle() {
  double th = 0.05;
  for (int it = 0; it < 50; ++it) th = 0.05 + (100.0 * std::cos(th) - 50.0) / 20000.0;
  return th;
}
}  // namespace

TEST(Joints, NonlinearJointCurveActsAsAStopInBothSolvers) {
  const double th = stopped_angle();
  EXPECT_NEAR(th, 0.0525, 1e-4);
  {
    Couple c = stopped_couple();
    c.m.controls.end_time = 1.0;
    solve::QuasiStaticSolver qs(c.m);
    const auto r = qs.run();
    ASSERT_TRUE(r.ok) << r.error;
    const double angle = turned(c.m, qs.displacement(), c.np);
    std::printf("joint stop, quasi-static: angle %.8f rad, closed form %.8f rad\n", angle, th);
    EXPECT_NEAR(angle, th, 1e-5 * th);
  }
  {
    Couple c = stopped_couple();
    c.m.controls.damping = 300.0;
    c.m.controls.end_time = 0.5;
    solve::ExplicitSolver ex(c.m);
    const auto r = ex.run();
    ASSERT_TRUE(r.ok) << r.error;
    const double angle = turned(c.m, ex.displacement(), c.np);
    std::printf("joint stop, explicit: angle %.6f rad, closed form %.6f rad\n", angle, th);
    EXPECT_NEAR(angle, th, 2e-3 * th);
  }
  // the deck round trip keeps the curve
  const Couple c = stopped_couple();
  const Model back = io::read_keyword_string(io::write_keyword_string(c.m), "stop.k");
  bool found = false;
  for (const auto& mat : back.materials)
    if (const auto* db = std::get_if<LinearDiscreteBeam>(&mat.law))
      found = found || db->curve[5] == 41;
  EXPECT_TRUE(found);
}

TEST(Joints, CurveSpringForceStiffnessAndEnergyAgree) {
  Curve c;
  c.id = 1;
  c.sfa = 2.0;
  c.sfo = 3.0;
  c.a = {-0.1, 0.0, 0.05, 0.1};
  c.o = {-4.0, 0.0, 1.0, 6.0};
  rigid::Joint j;
  j.curve[3] = &c;
  const double h = 1e-7;
  for (double x : {-0.5, -0.13, 0.04, 0.15, 0.31}) {  // inside and beyond the points (x sfa)
    const double e1 = rigid::axis_energy(j, 3, x + h), e0 = rigid::axis_energy(j, 3, x - h);
    EXPECT_NEAR((e1 - e0) / (2 * h), rigid::axis_force(j, 3, x), 1e-6) << x;
    const double f1 = rigid::axis_force(j, 3, x + h), f0 = rigid::axis_force(j, 3, x - h);
    EXPECT_NEAR((f1 - f0) / (2 * h), rigid::axis_stiffness(j, 3, x), 1e-5) << x;
  }
  EXPECT_NEAR(rigid::axis_force(j, 3, 0.1), 3.0 * 1.0, 1e-12);  // the point (0.05, 1) scaled
  EXPECT_NEAR(rigid::axis_max_stiffness(j, 3), 3.0 / 2.0 * 5.0 / 0.05, 1e-9);
  EXPECT_NEAR(rigid::axis_energy(j, 3, 0.0), 0.0, 1e-15);
}

// *PART_INERTIA (rigid.md, RB-9): the pendulum's bar with a given mass (3.75 times its
// elements'), centre (12 mm below the hinge instead of 10) and inertia tensor swings with the
// period of the given body, 2 pi sqrt((Ixx + TM d^2) / (TM g d)); the deck round-trips.
TEST(Joints, GivenMassAndInertiaSetThePendulumPeriod) {
  Model m = pendulum_model();
  GivenInertia gi;
  gi.mass = 3e-4;  // t (the elements: 8e-5)
  gi.xc = Vec3(0.0, 0.0, -12.0);
  gi.inertia << 0.05, 0.0, 0.0, 0.0, 0.05, 0.0, 0.0, 0.0, 0.002;  // t mm^2, about the centre
  for (auto& p : m.parts)
    if (p.id == 2) p.inertia = gi;
  const Model back = io::read_keyword_string(io::write_keyword_string(m), "inertia.k");
  ASSERT_TRUE(back.find_part(2)->inertia.has_value());
  EXPECT_EQ(*back.find_part(2)->inertia, gi);
  solve::ExplicitSolver ex(back);
  const auto& b = ex.rigid_bodies()[1];
  EXPECT_NEAR(b.mass, gi.mass, 1e-15);
  EXPECT_NEAR((b.xc - gi.xc).norm(), 0.0, 1e-9);
  const Mat3 J = b.R * b.inertia.asDiagonal() * b.R.transpose();
  EXPECT_NEAR((J - gi.inertia).norm(), 0.0, 1e-12);
  const double d = 12.0;
  const double T = 2 * M_PI * std::sqrt((0.05 + gi.mass * d * d) / (gi.mass * 9810.0 * d));
  double measured = 0.0;
  ASSERT_NO_FATAL_FAILURE(measure_period(ex, 2u, measured));
  std::printf("given inertia: period %.6f s, closed form %.6f s (%+.3f %%)\n", measured, T,
              100.0 * (measured / T - 1.0));
  EXPECT_NEAR(measured, T, 0.005 * T);
  // a deformable part cannot take one
  Model bad = m;
  bad.materials[1].law = LinearElastic{1.0, 0.3};
  EXPECT_THROW(solve::ExplicitSolver{bad}, InputError);
}
