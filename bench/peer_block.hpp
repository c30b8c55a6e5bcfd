#pragma once
// The peer benchmark's block (bench_peer_calculix, bench_multigrid): a Neo-Hookean block
// 100 x 100 x 50 mm of fully integrated hexahedra, C10 = 0.0005 MPa, K = 0.5 MPa (Poisson's
// ratio 0.499), the bottom held in z (one corner also in x and y, the next along x in y), the
// top displaced -20 mm over the pseudo-time 0..1.
#include "seatfe/mesh/box_mesh.hpp"
#include "seatfe/mesh/model.hpp"

namespace seatfe::bench {

struct Level {
  int nx, ny, nz;
};

inline Model block_model(const Level& L, BoxGrid& g) {
  Model m;
  m.title = "Neo-Hookean block, 40 % compression (peer benchmark)";
  m.parts.push_back({1, "block", 1, 1});
  m.sections.push_back({1, 2, 0.1});  // fully integrated hex8, as CalculiX C3D8
  m.materials.push_back({1, "neo-hookean", 1e-9, NeoHookean::from_moduli(2 * 0.0005, 2.0 / 4.0)});
  BoxSpec s;
  s.size = Vec3(100, 100, 50);
  s.divisions = {L.nx, L.ny, L.nz};
  g = add_box(m, s);
  m.node_sets.push_back({1, "bottom", g.face(2, 0)});
  m.node_sets.push_back({2, "top", g.face(2, 1)});
  m.node_sets.push_back({3, "corner", {g.node(0, 0, 0)}});
  m.node_sets.push_back({4, "corner along x", {g.node(1, 0, 0)}});
  m.spcs.push_back({1, g.face(2, 0), {false, false, true}});
  m.spcs.push_back({3, {g.node(0, 0, 0)}, {true, true, false}});
  m.spcs.push_back({4, {g.node(1, 0, 0)}, {false, true, false}});
  Curve ramp;
  ramp.id = 1;
  ramp.a = {0.0, 1.0};
  ramp.o = {0.0, -20.0};
  m.curves.push_back(ramp);
  PrescribedMotion pm;
  pm.set_id = 2;
  pm.nodes = g.face(2, 1);
  pm.dof = 3;
  pm.kind = PrescribedMotion::Kind::Displacement;
  pm.curve_id = 1;
  m.motions.push_back(pm);
  m.controls.end_time = 1.0;
  m.controls.implicit = true;
  m.controls.implicit_dt0 = 0.1;
  return m;
}

}  // namespace seatfe::bench
