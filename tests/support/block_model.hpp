#pragma once
// Test helpers: small models built in code (so each test states its whole problem).
#include <random>

#include "seatfe/mesh/box_mesh.hpp"
#include "seatfe/mesh/model.hpp"

namespace seatfe::test {

/// A one-part model of a box with the given material law, density and section.
inline Model box_model(const BoxSpec& spec, decltype(Material::law) law, double density,
                       int elform = 1, BoxGrid* grid = nullptr) {
  Model m;
  m.parts.push_back({spec.part_id, "box", 1, 1});
  m.sections.push_back({1, elform, 0.1});
  m.materials.push_back({1, "mat", density, law});
  BoxGrid g = add_box(m, spec);
  if (grid) *grid = g;
  return m;
}

/// Adds a node set and returns its id.
inline Id add_set(Model& m, Id id, const std::vector<int>& nodes) {
  m.node_sets.push_back({id, "", nodes});
  return id;
}

inline Id add_constant_curve(Model& m, Id id, double value = 1.0, int sidr = 0) {
  Curve c;
  c.id = id;
  c.sidr = sidr;
  c.a = {0.0, 1e6};
  c.o = {value, value};
  m.curves.push_back(c);
  return id;
}

/// Bonds parts that touch: every node the same as an earlier one (within 1e-9 mm) is replaced by
/// it in the element connectivity (the later node stays, unused).
inline void merge_coincident_nodes(Model& m) {
  std::vector<int> remap(m.num_nodes());
  for (std::size_t i = 0; i < m.num_nodes(); ++i) {
    remap[i] = static_cast<int>(i);
    for (std::size_t j = 0; j < i; ++j)
      if ((m.coords[i] - m.coords[j]).norm() < 1e-9) {
        remap[i] = static_cast<int>(j);
        break;
      }
  }
  for (auto& eb : m.blocks)
    for (int& n : eb.connectivity) n = remap[static_cast<std::size_t>(n)];
}

/// A 20 x 20 x 2 rigid plate (part 1, z in [-2, 0]) with a bonded 10 x 10 x 10 Neo-Hookean block
/// (part 2) standing on it at `block_origin` (its bottom face shares the plate's nodes).
inline Model plate_with_block(const RigidMaterial& plate, const Vec3& block_origin) {
  Model m;
  m.sections.push_back({1, 1, 0.1});
  m.materials.push_back({1, "plate", 1e-9, plate});
  m.materials.push_back({2, "block", 1e-9, NeoHookean::from_moduli(0.1, 1.0)});
  m.parts.push_back({1, "plate", 1, 1});
  m.parts.push_back({2, "block", 1, 2});
  BoxSpec p;
  p.origin = Vec3(-10, -10, -2);
  p.size = Vec3(20, 20, 2);
  p.divisions = {4, 4, 1};
  add_box(m, p);
  BoxSpec b;
  b.origin = block_origin;
  b.size = Vec3(10, 10, 10);
  b.divisions = {2, 2, 2};
  b.part_id = 2;
  b.first_node_id = 1000;
  b.first_element_id = 1000;
  add_box(m, b);
  merge_coincident_nodes(m);  // bond the parts where they touch
  return m;
}

/// Two Neo-Hookean blocks (parts 1 and 2, the upper one's ids from 1000) and one two-way
/// frictionless contact, part 2 the slave side: the lower block's box is `lower`, the upper
/// one's `upper` (their part ids and first ids are set here).
inline Model two_blocks_in_contact(BoxSpec lower, BoxSpec upper) {
  Model m;
  m.sections.push_back({1, 1, 0.1});
  m.materials.push_back({1, "a", 1e-9, NeoHookean{0.5, 0.45}});
  m.parts.push_back({1, "lower", 1, 1});
  m.parts.push_back({2, "upper", 1, 1});
  lower.part_id = 1;
  add_box(m, lower);
  upper.part_id = 2;
  upper.first_node_id = 1000;
  upper.first_element_id = 1000;
  add_box(m, upper);
  ContactInterface ci;
  ci.id = 1;
  ci.slave = {SurfaceRef::Kind::Part, 2};
  ci.master = {SurfaceRef::Kind::Part, 1};
  m.contacts.push_back(ci);
  return m;
}

/// Random rotation matrix from a seed.
inline Mat3 random_rotation(unsigned seed) {
  std::mt19937 r(seed);
  std::normal_distribution<double> n;
  Eigen::Quaterniond q(n(r), n(r), n(r), n(r));
  q.normalize();
  return q.toRotationMatrix();
}

/// A random deformation gradient near identity with det > 0.
inline Mat3 random_F(unsigned seed, double amp = 0.3) {
  std::mt19937 r(seed);
  std::uniform_real_distribution<double> u(-amp, amp);
  Mat3 F = Mat3::Identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) F(i, j) += u(r);
  if (F.determinant() < 0.2) F = Mat3::Identity() + 0.1 * (F - Mat3::Identity());
  return F;
}

}  // namespace seatfe::test
