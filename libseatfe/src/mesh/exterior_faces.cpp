#include "seatfe/mesh/exterior_faces.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace seatfe {

namespace {

// Local faces, node positions within the element (LS-DYNA numbering, 0-based).
constexpr int kHexFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                 {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

Vec3 coord(const Model& m, int n) { return m.coords[static_cast<std::size_t>(n)]; }

std::array<int, 4> sorted_key(const std::array<int, 4>& n, int nn) {
  std::array<int, 4> k = n;
  if (nn == 3) k[3] = -1;
  std::sort(k.begin(), k.end());
  return k;
}

/// Orients face f of element e outward: its normal must point away from the element centroid.
void orient(const Model& m, const ElementBlock& b, std::size_t e, ElementFace& f) {
  const int npe = nodes_per_element(b.type);
  Vec3 c = Vec3::Zero();
  for (int a = 0; a < npe; ++a) c += coord(m, b.connectivity[e * npe + a]);
  c /= npe;
  Vec3 fc = Vec3::Zero();
  for (int a = 0; a < f.num_nodes; ++a) fc += coord(m, f.nodes[a]);
  fc /= f.num_nodes;
  const Vec3 x0 = coord(m, f.nodes[0]), x1 = coord(m, f.nodes[1]), x2 = coord(m, f.nodes[2]);
  const Vec3 n = f.num_nodes == 4 ? Vec3((x2 - x0).cross(coord(m, f.nodes[3]) - x1))
                                  : Vec3((x1 - x0).cross(x2 - x0));
  if (n.dot(fc - c) < 0.0) {
    if (f.num_nodes == 4)
      std::swap(f.nodes[1], f.nodes[3]);
    else
      std::swap(f.nodes[1], f.nodes[2]), f.nodes[3] = f.nodes[2];
  }
}

template <class F>
void for_each_face(const Model& m, std::size_t k, std::size_t e, F&& fn) {
  const ElementBlock& b = m.blocks[k];
  const int npe = nodes_per_element(b.type);
  const int* cn = &b.connectivity[e * npe];
  if (b.type == ElementType::Hex8) {
    for (const auto& lf : kHexFaces) {
      ElementFace f{{cn[lf[0]], cn[lf[1]], cn[lf[2]], cn[lf[3]]}, 4, k, e};
      // a degenerate hex (collapsed wedge or tet) can have a triangular face
      std::array<int, 4> s = f.nodes;
      std::sort(s.begin(), s.end());
      if (std::unique(s.begin(), s.end()) - s.begin() < 3) continue;
      fn(f);
    }
  } else {
    for (const auto& lf : kTetFaces)
      fn(ElementFace{{cn[lf[0]], cn[lf[1]], cn[lf[2]], cn[lf[2]]}, 3, k, e});
  }
}

}  // namespace

std::vector<ElementFace> exterior_faces(const Model& model, const std::vector<Id>& parts) {
  const std::set<Id> wanted(parts.begin(), parts.end());
  std::map<std::array<int, 4>, std::pair<ElementFace, int>> count;
  for (std::size_t k = 0; k < model.blocks.size(); ++k) {
    if (!wanted.count(model.blocks[k].part_id)) continue;
    for (std::size_t e = 0; e < model.blocks[k].size(); ++e)
      for_each_face(model, k, e, [&](const ElementFace& f) {
        auto [it, fresh] = count.try_emplace(sorted_key(f.nodes, f.num_nodes), f, 0);
        ++it->second.second;
      });
  }
  std::vector<ElementFace> out;
  for (auto& [key, fc] : count)
    if (fc.second == 1) {
      ElementFace f = fc.first;
      orient(model, model.blocks[f.block], f.element, f);
      out.push_back(f);
    }
  // deterministic order: by owning element, then by first node
  std::sort(out.begin(), out.end(), [](const ElementFace& a, const ElementFace& b) {
    return std::tie(a.block, a.element, a.nodes) < std::tie(b.block, b.element, b.nodes);
  });
  return out;
}

std::vector<ElementFace> find_element_faces(const Model& model,
                                            const std::vector<std::array<int, 4>>& nodes,
                                            std::vector<char>& found) {
  // the requested faces by their sorted nodes (as exterior_faces keys them; a triangle: three
  // distinct nodes), then one pass over the elements in block and element order, the first
  // element with a face taking it
  std::map<std::array<int, 4>, std::vector<std::size_t>> wanted;
  std::vector<int> nn(nodes.size());
  for (std::size_t q = 0; q < nodes.size(); ++q) {
    std::array<int, 4> s = nodes[q];
    std::sort(s.begin(), s.end());
    nn[q] = std::unique(s.begin(), s.end()) - s.begin() == 3 ? 3 : 4;
    wanted[sorted_key(nodes[q], nn[q])].push_back(q);
  }
  std::vector<ElementFace> out(nodes.size());
  found.assign(nodes.size(), 0);
  std::size_t left = nodes.size();
  for (std::size_t k = 0; k < model.blocks.size() && left > 0; ++k)
    for (std::size_t e = 0; e < model.blocks[k].size() && left > 0; ++e)
      for_each_face(model, k, e, [&](const ElementFace& f) {
        const auto it = wanted.find(sorted_key(f.nodes, f.num_nodes));
        if (it == wanted.end()) return;
        for (std::size_t q : it->second)
          if (!found[q] && nn[q] == f.num_nodes) {
            out[q] = f;
            orient(model, model.blocks[k], e, out[q]);
            found[q] = 1;
            --left;
          }
      });
  return out;
}

bool find_element_face(const Model& model, const std::array<int, 4>& nodes, ElementFace& out) {
  std::vector<char> found;
  const std::vector<ElementFace> f = find_element_faces(model, {nodes}, found);
  if (found[0]) out = f[0];
  return found[0] != 0;
}

double reference_volume(const Model& model, std::size_t block, std::size_t element) {
  const ElementBlock& b = model.blocks[block];
  const int npe = nodes_per_element(b.type);
  const int* cn = &b.connectivity[element * npe];
  auto tet = [&](int a, int bb, int c, int d) {  // signed tetrahedron volume (elements.md, EL-12)
    const Vec3 x0 = coord(model, cn[a]);
    return (coord(model, cn[bb]) - x0)
               .dot((coord(model, cn[c]) - x0).cross(coord(model, cn[d]) - x0)) /
           6.0;
  };
  if (b.type == ElementType::Tet4) return tet(0, 1, 2, 3);
  // six tetrahedra around the diagonal 0-6
  return tet(0, 1, 2, 6) + tet(0, 2, 3, 6) + tet(0, 3, 7, 6) + tet(0, 7, 4, 6) + tet(0, 4, 5, 6) +
         tet(0, 5, 1, 6);
}

}  // namespace seatfe
