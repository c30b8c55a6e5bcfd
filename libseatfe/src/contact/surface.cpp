#include "seatfe/contact/surface.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "seatfe/core/error.hpp"
#include "seatfe/mesh/exterior_faces.hpp"

namespace seatfe::contact {

namespace {
/// Largest slope of a curve's scaled points, from (0, 0) (the MAT_57 KCON default, CT-1).
double max_slope(const Curve& c) {
  double a0 = 0.0, o0 = 0.0, s = 0.0;
  for (std::size_t k = 0; k < c.a.size(); ++k) {
    const double a = c.sfa * (c.a[k] + c.offa), o = c.sfo * (c.o[k] + c.offo);
    if (a > a0) s = std::max(s, (o - o0) / (a - a0));
    a0 = a, o0 = o;
  }
  return s;
}
}  // namespace

double contact_bulk_modulus(const Material& m, const Curve* curve) {
  return std::visit(
      [&](const auto& law) -> double {
        using L = std::decay_t<decltype(law)>;
        if constexpr (std::is_same_v<L, LinearElastic>)
          return law.E / (3.0 * (1.0 - 2.0 * law.nu));  // K = E / 3(1 - 2 nu) (CT-1)
        else if constexpr (std::is_same_v<L, NeoHookean>)
          return law.bulk();
        else if constexpr (std::is_same_v<L, RigidMaterial>)
          return law.E / (3.0 * (1.0 - 2.0 * law.nu));  // as LS-DYNA: from E and PR (CT-1)
        else if constexpr (std::is_same_v<L, LinearDiscreteBeam>)
          return 0.0;    // beams have no faces
        else if (curve)  // MAT_57 without KCON: the curve's largest slope (CT-1)
          return std::max(law.E / 3.0, max_slope(*curve));
        else
          return law.E / 3.0;  // MAT_57 has no Poisson effect: K = E / 3 (CT-1)
      },
      m.law);
}

namespace {
double face_area(const Model& m, const std::array<int, 4>& n) {
  auto c = [&](int i) { return m.coords[static_cast<std::size_t>(n[i])]; };
  if (Surface::is_triangle(n)) return 0.5 * (c(1) - c(0)).cross(c(2) - c(0)).norm();
  return 0.5 * (c(2) - c(0)).cross(c(3) - c(1)).norm();  // planar or mildly warped quad
}
}  // namespace

namespace {
Surface from_faces(const Model& model, const std::vector<ElementFace>& faces,
                   const std::vector<const ShellElement*>& shells, const std::string& name);

/// The membrane elements of the given parts (their faces join the surface, CT-1).
std::vector<const ShellElement*> shells_of(const Model& model, const std::vector<Id>& parts) {
  std::vector<const ShellElement*> out;
  for (const auto& se : model.shells)
    if (std::find(parts.begin(), parts.end(), se.part_id) != parts.end()) out.push_back(&se);
  return out;
}

/// The shell with the nodes of segment `seg` (any order), or nullptr.
const ShellElement* shell_with_nodes(const Model& model, const std::array<int, 4>& seg) {
  std::array<int, 4> a = seg;
  std::sort(a.begin(), a.end());
  for (const auto& se : model.shells) {
    std::array<int, 4> b = se.nodes;
    if (se.nn == 3) b[3] = b[2];
    std::sort(b.begin(), b.end());
    if (a == b) return &se;
  }
  return nullptr;
}
}  // namespace

Surface build_surface_of_parts(const Model& model, const std::vector<Id>& parts,
                               const std::string& name) {
  return from_faces(model, exterior_faces(model, parts), shells_of(model, parts), name);
}

Surface build_surface(const Model& model, const SurfaceRef& ref, const std::string& name) {
  std::vector<ElementFace> faces;
  if (ref.kind == SurfaceRef::Kind::SegmentSet) {
    const SegmentSet* ss = model.find_segment_set(ref.id);
    if (!ss) throw InputError("", name + ": missing segment set " + std::to_string(ref.id));
    std::vector<const ShellElement*> shells;
    std::vector<char> found;
    const std::vector<ElementFace> f = find_element_faces(model, ss->segments, found);
    for (std::size_t k = 0; k < ss->segments.size(); ++k) {
      if (found[k]) {
        faces.push_back(f[k]);
        continue;
      }
      if (const ShellElement* se = shell_with_nodes(model, ss->segments[k])) {
        shells.push_back(se);  // a membrane: its own node order gives the normal (CT-1)
        continue;
      }
      throw InputError("", name + ": segment " + std::to_string(k + 1) + " of segment set " +
                               std::to_string(ref.id) + " (nodes " +
                               std::to_string(model.node_ids[ss->segments[k][0]]) +
                               " ...) is not "
                               "a face of any solid element or a shell");
    }
    return from_faces(model, faces, shells, name);
  } else {
    std::vector<Id> parts;
    if (ref.kind == SurfaceRef::Kind::Part) {
      parts.push_back(ref.id);
    } else {
      const PartSet* ps = model.find_part_set(ref.id);
      if (!ps) throw InputError("", name + ": missing part set " + std::to_string(ref.id));
      parts = ps->parts;
    }
    return from_faces(model, exterior_faces(model, parts), shells_of(model, parts), name);
  }
}

namespace {
Surface from_faces(const Model& model, const std::vector<ElementFace>& faces,
                   const std::vector<const ShellElement*>& shells, const std::string& name) {
  Surface s;
  s.name = name;
  if (faces.empty() && shells.empty()) throw InputError("", name + ": the surface has no segments");
  std::map<int, int> local;
  for (const auto& f : faces) {
    const ElementBlock& b = model.blocks[f.block];
    const Part* p = model.find_part(b.part_id);
    const Material* mat = p ? model.find_material(p->material_id) : nullptr;
    const Curve* curve = nullptr;
    if (mat)
      if (const auto* foam = std::get_if<LowDensityFoam>(&mat->law))
        curve = model.find_curve(foam->curve_id);
    const double K = mat ? contact_bulk_modulus(*mat, curve) : 0.0;
    const double A = face_area(model, f.nodes);
    const double V = reference_volume(model, f.block, f.element);
    s.segments.push_back(f.nodes);
    s.seg_stiffness.push_back(V > 0.0 ? K * A * A / V : 0.0);  // k = K A^2 / V (CT-1)
    s.seg_size.push_back(std::sqrt(A));
    for (int a = 0; a < f.num_nodes; ++a) local.emplace(f.nodes[a], 0);
  }
  for (const ShellElement* se : shells) {  // membranes: k = K A / max diagonal (CT-1)
    const Part* p = model.find_part(se->part_id);
    const Material* mat = p ? model.find_material(p->material_id) : nullptr;
    const double K = mat ? contact_bulk_modulus(*mat, nullptr) : 0.0;
    std::array<int, 4> seg = se->nodes;
    if (se->nn == 3) seg[3] = seg[2];
    const double A = face_area(model, seg);
    double diag = 0.0;
    auto c = [&](int i) { return model.coords[static_cast<std::size_t>(seg[i])]; };
    if (se->nn == 3)
      diag = std::max({(c(1) - c(0)).norm(), (c(2) - c(1)).norm(), (c(0) - c(2)).norm()});
    else
      diag = std::max((c(2) - c(0)).norm(), (c(3) - c(1)).norm());
    s.segments.push_back(seg);
    s.seg_stiffness.push_back(diag > 0.0 ? K * A / diag : 0.0);
    s.seg_size.push_back(std::sqrt(A));
    for (int a = 0; a < se->nn; ++a) local.emplace(seg[a], 0);
  }
  for (auto& [n, i] : local) {
    i = static_cast<int>(s.nodes.size());
    s.nodes.push_back(n);
  }
  s.node_stiffness.assign(s.nodes.size(), 0.0);
  s.node_area.assign(s.nodes.size(), 0.0);
  for (std::size_t k = 0; k < s.segments.size(); ++k) {
    const int nn = Surface::is_triangle(s.segments[k]) ? 3 : 4;
    const double A = s.seg_size[k] * s.seg_size[k];
    for (int a = 0; a < nn; ++a) {
      const int i = local[s.segments[k][a]];
      s.node_stiffness[i] += s.seg_stiffness[k] / nn;  // nodal share (CT-1)
      s.node_area[i] += A / nn;                        // tributary area (CT-8)
    }
  }
  for (const auto& seg : s.segments)
    s.seg_local.push_back({local[seg[0]], local[seg[1]], local[seg[2]], local[seg[3]]});
  s.adj_start.assign(s.nodes.size() + 1, 0);
  for (const auto& seg : s.segments)
    for (int a = 0; a < (Surface::is_triangle(seg) ? 3 : 4); ++a) ++s.adj_start[local[seg[a]] + 1];
  for (std::size_t i = 0; i < s.nodes.size(); ++i) s.adj_start[i + 1] += s.adj_start[i];
  s.adj.assign(s.adj_start.back(), 0);
  std::vector<int> fill(s.adj_start.begin(), s.adj_start.end() - 1);
  for (std::size_t k = 0; k < s.segments.size(); ++k)
    for (int a = 0; a < (Surface::is_triangle(s.segments[k]) ? 3 : 4); ++a)
      s.adj[fill[local[s.segments[k][a]]]++] = static_cast<int>(k);
  return s;
}
}  // namespace

}  // namespace seatfe::contact
