// Rigid bodies in the explicit solver: a free rigid body spinning about its intermediate axis
// keeps its angular momentum and energy; a Neo-Hookean block bonded to a rigid plate turns
// 90 degrees with the plate without spurious stress.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "seatfe/core/error.hpp"
#include "seatfe/element/solid_block.hpp"
#include "seatfe/solve/explicit_solver.hpp"
#include "seatfe/solve/quasi_static_solver.hpp"
#include "support/block_model.hpp"

using namespace seatfe;

namespace {

Model rigid_box(double a, double b, double c) {
  BoxSpec s;
  s.origin = Vec3(-a / 2, -b / 2, -c / 2);
  s.size = Vec3(a, b, c);
  s.divisions = {2, 2, 2};
  Model m = test::box_model(s, NeoHookean{0.1, 0.3}, 1e-9);
  m.materials[0].law = RigidMaterial{1.0, 0.3};
  return m;
}

TEST(RigidExplicit, FreeSpinKeepsMomentumAndEnergy) {
  Model m = rigid_box(10, 20, 30);
  // about the intermediate (y) axis with a small perturbation about x
  m.initial_velocities.push_back({1, 10.0, Vec3::Zero(), Vec3::Zero(), Vec3(1e-3, 1.0, 1e-3)});
  m.controls.dt_init = 1e-4;
  m.controls.end_time = 1.0;
  solve::ExplicitOptions o;
  o.max_cycles = 10000;
  solve::ExplicitSolver ex(m, o);
  ASSERT_EQ(ex.rigid_bodies().size(), 1u);
  const Vec3 L0 = ex.rigid_bodies()[0].L;
  const double E0 = ex.rigid_bodies()[0].kinetic_energy();
  const auto r = ex.run();
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.cycles, 10000);
  const auto& b = ex.rigid_bodies()[0];
  EXPECT_LT((b.L - L0).norm() / L0.norm(), 1e-6);
  EXPECT_LT(std::abs(b.kinetic_energy() - E0) / E0, 1e-6);
  EXPECT_LT(b.vc.norm(), 1e-12);
  // the nodes stay a rigid box: the first and last corner 10 20 30 apart
  const auto& u = ex.displacement();
  const std::size_t last = m.num_nodes() - 1;
  const Vec3 p0 = m.coords[0] + Vec3(u[0], u[1], u[2]);
  const Vec3 p1 = m.coords[last] + Vec3(u[3 * last], u[3 * last + 1], u[3 * last + 2]);
  EXPECT_NEAR((p1 - p0).norm(), std::sqrt(100.0 + 400.0 + 900.0), 1e-9);
}

TEST(RigidExplicit, BlockBondedToATurningPlateStaysUnstrained) {
  // a rigid plate (part 1) with a Neo-Hookean block (part 2) on it sharing nodes, both given
  // the same spin about the symmetry axis z; the plate's translations are fixed (CON1 = 7)
  Model m = test::plate_with_block(RigidMaterial{10.0, 0.3, 1, 7, 0}, Vec3(-5, -5, 0));
  const double w = M_PI / 2;  // a quarter turn in 1 s
  m.initial_velocities.push_back({1, w, Vec3::Zero(), Vec3::Zero(), Vec3::UnitZ()});
  m.initial_velocities.push_back({2, w, Vec3::Zero(), Vec3::Zero(), Vec3::UnitZ()});
  m.controls.end_time = 1.0;
  solve::ExplicitSolver ex(m);
  const auto r = ex.run();
  ASSERT_TRUE(r.ok) << r.error;
  const Mat3 Rz = Eigen::AngleAxisd(w * r.time, Vec3::UnitZ()).toRotationMatrix();
  const auto& u = ex.displacement();
  double worst = 0.0;
  for (std::size_t i = 0; i < m.num_nodes(); ++i) {
    bool used = false;
    for (const auto& eb : m.blocks)
      for (int n : eb.connectivity) used = used || n == static_cast<int>(i);
    if (!used) continue;
    const Vec3 x = m.coords[i] + Vec3(u[3 * i], u[3 * i + 1], u[3 * i + 2]);
    worst = std::max(worst, (x - Rz * m.coords[i]).norm());
  }
  EXPECT_LT(worst, 1e-3);  // mm: rigid rotation of everything by 90 degrees
  // no spurious stress from the rigid motion: centrifugal stress is rho w^2 r^2 ~ 1e-7 MPa
  std::vector<double> x(3 * m.num_nodes());
  for (std::size_t i = 0; i < m.num_nodes(); ++i)
    for (int k = 0; k < 3; ++k) x[3 * i + k] = m.coords[i][k] + u[3 * i + k];
  double smax = 0.0;
  for (std::size_t k = 0; k < ex.blocks().size(); ++k) {
    const auto& b = ex.blocks()[k];
    for (std::size_t e = 0; e < b.size(); ++e) {
      double s6[6];
      element::element_cauchy(b, e, x.data(), ex.history(k).data(), s6);
      for (double v : s6) smax = std::max(smax, std::abs(v));
    }
  }
  EXPECT_LT(smax, 1e-5);  // MPa, against a shear modulus of 0.1
}

// Two rigid halves sharing a face: refused until merged (*CONSTRAINED_RIGID_BODIES), then one
// body whose mass and inertia are those of the whole box.
TEST(RigidExplicit, MergedRigidPartsAreOneBody) {
  Model m;
  m.sections.push_back({1, 1, 0.1});
  m.materials.push_back({1, "a", 1e-9, RigidMaterial{1.0, 0.3}});
  m.materials.push_back({2, "b", 2e-9, RigidMaterial{1.0, 0.3}});
  m.parts.push_back({1, "a", 1, 1});
  m.parts.push_back({2, "b", 1, 2});
  BoxSpec a;
  a.size = Vec3(10, 10, 10);
  add_box(m, a);
  BoxSpec b;
  b.origin = Vec3(10, 0, 0);
  b.size = Vec3(10, 10, 10);
  b.part_id = 2;
  b.first_node_id = 100;
  b.first_element_id = 100;
  add_box(m, b);
  test::merge_coincident_nodes(m);  // bond the parts where they touch
  m.controls.end_time = 1e-3;
  m.controls.dt_init = 1e-4;
  try {
    solve::ExplicitSolver bad(m);
    FAIL() << "two rigid parts sharing nodes must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("CONSTRAINED_RIGID_BODIES"), std::string::npos)
        << e.what();
  }
  m.merged_rigid_bodies.push_back({1, 2});
  solve::ExplicitSolver ex(m);
  ASSERT_EQ(ex.rigid_bodies().size(), 1u);
  const auto& body = ex.rigid_bodies()[0];
  EXPECT_NEAR(body.mass, 1e-9 * 1000 + 2e-9 * 1000, 1e-18);
  // the centre of mass lies towards the denser half: x = (5 * 1 + 15 * 2) / 3
  EXPECT_NEAR(body.xc.x(), 35.0 / 3.0, 1e-9);
}

}  // namespace

// A rigid block on a soft block, joined by a frictionless tiebreak interface with the soft block
// the slave side (the flesh sliding on the pelvis at the ITs, body.md BD-9).
Model tied_block(bool with_contact, bool held_in_plane = false) {
  Model m;
  m.sections.push_back({1, 1, 0.1});
  m.materials.push_back({1, "flesh", 1e-9, NeoHookean::from_moduli(0.01, 0.1)});
  // held in its plane (x, y and the turn about z: CMO 1, CON1 4, CON2 3) for the quasi-static
  // solve, where sliding without friction leaves those three modes free
  m.materials.push_back({2, "bone", 1e-9,
                         RigidMaterial{10.0, 0.3, held_in_plane ? 1 : 0, held_in_plane ? 4 : 0,
                                       held_in_plane ? 3 : 0}});
  m.parts.push_back({1, "flesh", 1, 1});
  m.parts.push_back({2, "bone", 1, 2});
  BoxSpec lo;
  lo.origin = Vec3(0, 0, -5);
  lo.size = Vec3(10, 10, 5);
  lo.divisions = {4, 4, 2};
  const BoxGrid gl = add_box(m, lo);
  BoxSpec up;  // wider than the soft block: its top edge bulges but stays under the block
  up.origin = Vec3(-1, -1, 0);
  up.size = Vec3(12, 12, 10);
  up.divisions = {16, 16, 8};
  up.part_id = 2;
  up.first_node_id = 10000;
  up.first_element_id = 10000;
  const BoxGrid gu = add_box(m, up);
  m.spcs.push_back({0, gl.face(2, 0), {true, true, true}});  // the base
  // the weight W = 0.05 N on the block's top face (the soft block shortens by about 0.3 %,
  // so its elements' step stays within 1 % of the undeformed one)
  const std::vector<int> top = gu.face(2, 1);
  test::add_constant_curve(m, 9, 1.0, 0);
  for (int n : top) m.nodal_loads.push_back({0, {n}, 3, 9, -0.05 / double(top.size())});
  if (with_contact) {
    ContactInterface ci;
    ci.id = 1;
    ci.slave = {SurfaceRef::Kind::Part, 1};
    ci.master = {SurfaceRef::Kind::Part, 2};
    ci.tiebreak = true;
    ci.sfs = ci.sfm = 10.0;  // as the body's (BD-9)
    m.contacts.push_back(ci);
  }
  m.controls.end_time = 0.08;
  m.controls.damping = 1500.0;  // about critical for the block on its support
  return m;
}

// A rigid block on a soft block, joined by a frictionless tiebreak interface with the soft block
// the slave side (the flesh sliding on the pelvis at the ITs, body.md BD-9): every slave node
// stays tied, the interface carries the block's weight to the fixed base, and the stable step
// bounds the springs on the rigid block's nodes through the body (rigid.md RB-10), not through
// those nodes' own lumped masses.
TEST(RigidExplicit, TiedInterfaceOnARigidBlockCarriesItsWeight) {
  const Model m = tied_block(true);
  solve::ExplicitSolver ex(m);
  const auto r = ex.run();
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.contacts.size(), 1u);
  EXPECT_EQ(r.contacts[0].active_nodes, 25);  // the soft block's top face, all tied
  // the weight through the interface, within 1 % once settled
  EXPECT_NEAR(r.contacts[0].force_on_slave.z(), -0.05, 5e-4);
  EXPECT_NEAR(r.contacts[0].force_on_master.z(), 0.05, 5e-4);
  // the step: the elements' bound with the larger of the soft nodes' k / m and the body's
  // sum_n k_n (1/M + |r_n|^2 / I_min), recomputed here from the springs and the body
  solve::ExplicitSolver bare(tied_block(false));
  const double w2e = 4.0 / (bare.stable_dt() * bare.stable_dt());
  ASSERT_EQ(ex.rigid_bodies().size(), 1u);
  const rigid::RigidBody& b = ex.rigid_bodies()[0];
  std::map<int, std::size_t> local;
  for (std::size_t k = 0; k < b.nodes.size(); ++k) local[b.nodes[k]] = k;
  double w2_soft = 0.0, w2_body = 0.0, w2_rigid_nodes = 0.0;
  for (const auto& [n, k] : ex.contact()->spring_rows()) {
    const auto it = local.find(n);
    const double w2_node = k / ex.lumped_mass()[std::size_t(n)];
    if (it == local.end()) {
      w2_soft = std::max(w2_soft, w2_node);
    } else {
      w2_body += k * (1.0 / b.mass + b.r[it->second].squaredNorm() / b.inertia.minCoeff());
      w2_rigid_nodes = std::max(w2_rigid_nodes, w2_node);
    }
  }
  EXPECT_GT(w2_soft, 0.0);
  EXPECT_GT(w2_body, 0.0);
  // (the deformed soft block's elements: a step within 3 % of the undeformed one's)
  const double dt = 2.0 / std::sqrt(w2e + std::max(w2_soft, w2_body));
  EXPECT_NEAR(ex.stable_dt(), dt, 0.03 * dt);
  // the rigid nodes' own k / m, which the step no longer takes, would have cut it to less than
  // half (1.4e9 against 6.4e7 of the soft nodes here)
  const double dt_nodes = 2.0 / std::sqrt(w2e + std::max(w2_soft, w2_rigid_nodes));
  EXPECT_LT(dt_nodes, 0.8 * ex.stable_dt());
}

// The same interface in the quasi-static solver: Newton converges, every slave node is tied and
// the interface carries the weight (the equilibrium of the static problem: within 1e-6).
TEST(RigidQuasiStatic, TiedInterfaceOnARigidBlockCarriesItsWeight) {
  const Model m = tied_block(true, true);
  solve::QuasiStaticSolver qs(m);
  const auto r = qs.run();
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.contacts.size(), 1u);
  EXPECT_EQ(r.contacts[0].active_nodes, 25);
  EXPECT_NEAR(r.contacts[0].force_on_slave.z(), -0.05, 5e-8);
  EXPECT_NEAR(r.contacts[0].force_on_master.z(), 0.05, 5e-8);
}

// The quasi-static solve started from the explicit solver's settled state (QS-9): each rigid
// body is placed from its nodes (Kabsch), the friction and the histories carried over, and the
// one step at the full load reaches the equilibrium of the solve along the load path.
TEST(RigidQuasiStatic, StartsFromTheExplicitStateOfATiedBlock) {
  Model m = tied_block(true, true);
  m.controls.end_time = 0.004;  // not settled yet
  solve::ExplicitSolver ex(m);
  ASSERT_TRUE(ex.run().ok);
  solve::QuasiStaticSolver ref(m);
  ASSERT_TRUE(ref.run().ok);
  solve::QuasiStaticSolver qs(m);
  const auto& hist = ex.histories();
  qs.start_from(ex.displacement(), hist, m.controls.end_time, ex.contact());
  // the body where the explicit solver left it
  const Vec3 moved = qs.rigid_bodies()[0].xc - ref.rigid_bodies()[0].xc;
  EXPECT_NEAR((qs.rigid_bodies()[0].xc - ex.rigid_bodies()[0].xc).norm(), 0.0, 1e-9);
  const auto r = qs.run();
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_NEAR((qs.rigid_bodies()[0].xc - ref.rigid_bodies()[0].xc).norm(), 0.0, 1e-6);
  EXPECT_GT(moved.norm(), 1e-4) << "the explicit state was not already the equilibrium";
  EXPECT_NEAR(r.contacts[0].force_on_master.z(), 0.05, 5e-8);
}
