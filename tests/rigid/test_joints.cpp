// Joints (discrete beams between rigid bodies, rigid.md RB-5) in the explicit solver: a compound
// pendulum on a revolute joint swings with the closed-form small-angle period, and a rotational
// spring under a couple settles at the closed-form angle.
#include <gtest/gtest.h>

#include <cmath>

#include "seatfe/solve/explicit_solver.hpp"
#include "support/block_model.hpp"

using namespace seatfe;

namespace {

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

TEST(Joints, CompoundPendulumHasTheSmallAnglePeriod) {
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
  solve::ExplicitSolver ex(m);
  const auto& b = ex.rigid_bodies()[1];
  const double d = b.xc.norm();  // pivot to centre of mass
  // the body's own inertia about the hinge axis x (parallel-axis theorem)
  const Mat3 J = b.R * b.inertia.asDiagonal() * b.R.transpose();
  const double Ip = J(0, 0) + b.mass * d * d;
  const double T = 2 * M_PI * std::sqrt(Ip / (b.mass * 9810.0 * d));  // closed form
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
  } obs;
  obs.ex = &ex;
  const auto r = ex.run(&obs);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_GE(obs.t_up.size(), 3u);
  const double measured = (obs.t_up.back() - obs.t_up.front()) / (obs.t_up.size() - 1);
  std::printf("pendulum: period %.6f s, closed form %.6f s (%+.3f %%)\n", measured, T,
              100 * (measured / T - 1));
  EXPECT_NEAR(measured, T, 0.005 * T);
}

TEST(Joints, RotationalSpringUnderACoupleReachesTheClosedFormAngle) {
  BoxSpec ground;
  ground.origin = Vec3(-5, -5, -12);
  ground.size = Vec3(10, 10, 2);
  BoxSpec box;
  box.origin = Vec3(-5, -5, -5);
  box.size = Vec3(10, 10, 10);
  box.divisions = {2, 2, 2};
  LinearDiscreteBeam spring;
  spring.tk = Vec3(1e4, 1e4, 1e4);
  spring.rk = Vec3(1e5, 1e5, 1e3);  // soft about z
  Model m = two_bodies(ground, box, Vec3(0, 0, -5), spring, 1e-6);
  // a couple about z: +F y at x = +5, -F y at x = -5 (mid-side nodes of the box's middle layer)
  int np = -1, nm = -1;
  for (std::size_t i = 0; i < m.num_nodes(); ++i) {
    if (m.node_ids[i] < 1000 || m.node_ids[i] > 9000) continue;
    const Vec3& c = m.coords[i];
    if (std::abs(c.y()) < 1e-9 && std::abs(c.z()) < 1e-9) {
      if (std::abs(c.x() - 5) < 1e-9) np = static_cast<int>(i);
      if (std::abs(c.x() + 5) < 1e-9) nm = static_cast<int>(i);
    }
  }
  ASSERT_GE(np, 0);
  ASSERT_GE(nm, 0);
  const double F = 10.0, a = 5.0, k = 1e3;
  test::add_constant_curve(m, 1);
  m.nodal_loads.push_back({0, {np}, 2, 1, F});
  m.nodal_loads.push_back({0, {nm}, 2, 1, -F});
  m.controls.damping = 300.0;  // near critical for the soft mode
  m.controls.end_time = 0.5;
  solve::ExplicitSolver ex(m);
  const auto r = ex.run();
  ASSERT_TRUE(r.ok) << r.error;
  // k theta = 2 F a cos(theta): the loads keep their direction while the arms turn
  double th = 0.1;
  for (int it = 0; it < 50; ++it) th -= (k * th - 2 * F * a * std::cos(th)) / (k + 2 * F * a * std::sin(th));
  // the body's rotation since the start: from a node's turn about the pivot
  const auto& u = ex.displacement();
  const Vec3 p = m.coords[np] + Vec3(u[3 * np], u[3 * np + 1], u[3 * np + 2]);
  const double angle = std::atan2(p.y(), p.x());
  std::printf("rotational spring: angle %.6f rad, closed form %.6f rad\n", angle, th);
  EXPECT_NEAR(angle, th, 2e-3 * th);
}

}  // namespace
