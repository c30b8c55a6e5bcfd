#include "seatfe/mesh/box_mesh.hpp"

#include <utility>

namespace seatfe {

std::vector<int> BoxGrid::face(int axis, int side) const {
  std::vector<int> out;
  for (int k = 0; k <= n[2]; ++k)
    for (int j = 0; j <= n[1]; ++j)
      for (int i = 0; i <= n[0]; ++i) {
        const int c[3] = {i, j, k};
        if (c[axis] == (side ? n[axis] : 0)) out.push_back(node(i, j, k));
      }
  return out;
}

BoxGrid add_box(Model& m, const BoxSpec& s) {
  BoxGrid g;
  g.n = s.divisions;
  const int nx = s.divisions[0], ny = s.divisions[1], nz = s.divisions[2];
  Id nid = s.first_node_id;
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        g.node_index.push_back(static_cast<int>(m.coords.size()));
        m.node_ids.push_back(nid++);
        m.coords.emplace_back(s.origin.x() + s.size.x() * i / nx,
                              s.origin.y() + s.size.y() * j / ny,
                              s.origin.z() + s.size.z() * k / nz);
      }
  ElementBlock b{s.type, s.part_id, {}, {}};
  Id eid = s.first_element_id;
  // Six tetrahedra around the 0-6 diagonal; the split is the same in every cell, so faces match.
  static constexpr int tets[6][4] = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6},
                                     {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int h[8] = {g.node(i, j, k),
                          g.node(i + 1, j, k),
                          g.node(i + 1, j + 1, k),
                          g.node(i, j + 1, k),
                          g.node(i, j, k + 1),
                          g.node(i + 1, j, k + 1),
                          g.node(i + 1, j + 1, k + 1),
                          g.node(i, j + 1, k + 1)};
        if (s.type == ElementType::Hex8) {
          b.element_ids.push_back(eid++);
          b.connectivity.insert(b.connectivity.end(), h, h + 8);
          continue;
        }
        for (const auto& t : tets) {
          int q[4] = {h[t[0]], h[t[1]], h[t[2]], h[t[3]]};
          const Vec3 &p0 = m.coords[q[0]], &p1 = m.coords[q[1]], &p2 = m.coords[q[2]],
                     &p3 = m.coords[q[3]];
          if ((p1 - p0).cross(p2 - p0).dot(p3 - p0) < 0) std::swap(q[1], q[2]);
          b.element_ids.push_back(eid++);
          b.connectivity.insert(b.connectivity.end(), q, q + 4);
        }
      }
  m.blocks.push_back(std::move(b));
  return g;
}

}  // namespace seatfe
