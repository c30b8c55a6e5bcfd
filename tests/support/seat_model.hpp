#pragma once
// Test helpers for seat problems: the shipped foam curve, a cushion spec and a rigid box.
#include <string>

#include "seatfe/generate/seat.hpp"
#include "seatfe/io/foam_curve_file.hpp"
#include "seatfe/mesh/box_mesh.hpp"

namespace seatfe::test {

inline Curve shipped_foam_curve() {
  return io::read_foam_curve(std::string(SEATFE_SOURCE_DIR) + "/data/foam/seat_foam_estimated.csv")
      .curve;
}

/// A seat-pan-only seat (no backrest, no foot support) with a cushion of the given size.
inline generate::SeatSpec seat_pan_only(double spa, double length, double width, double h,
                                        double friction) {
  generate::SeatSpec s;
  s.spa_deg = spa;
  generate::CushionSpec c;
  c.length = length;
  c.width = width;
  c.element_size = h;
  c.friction = friction;
  c.foam.curve = shipped_foam_curve();
  s.seat_pan = c;
  s.backrest.reset();
  s.foot_support.reset();
  return s;
}

/// Appends a rigid box (part `part`, MAT_RIGID of the given mass) with its bottom face on the
/// plane through `origin` spanned by ex and ey (size along ex, ey, ez). con1/con2: MAT_RIGID
/// translation/rotation constraint codes (CMO = 1).
inline BoxGrid add_rigid_box(Model& m, Id part, double mass_t, const Vec3& origin, const Vec3& ex,
                             const Vec3& ez, const Vec3& size, std::array<int, 3> div, int con1 = 0,
                             int con2 = 0) {
  const double density = mass_t / (size.x() * size.y() * size.z());
  m.sections.push_back({part, 1, 0.1});
  m.materials.push_back(
      {part, "rigid box", density, RigidMaterial{1.0, 0.3, (con1 || con2) ? 1 : 0, con1, con2}});
  m.parts.push_back({part, "rigid box", part, part});
  BoxSpec b;
  b.size = size;
  b.divisions = div;
  b.part_id = part;
  b.first_node_id = 1;
  b.first_element_id = 1;
  const std::size_t first = m.num_nodes();
  const BoxGrid g = add_box(m, b);
  const Vec3 ey = ez.cross(ex);
  for (std::size_t i = first; i < m.num_nodes(); ++i) {
    const Vec3 l = m.coords[i];
    m.coords[i] = origin + l.x() * ex + l.y() * ey + l.z() * ez;
  }
  return g;
}

}  // namespace seatfe::test
