// CGAL Mesh_3 on a labelled implicit domain: the only CGAL translation unit of the library
// (docs/theory/body.md, BD-5).
#include "seatfe/generate/tet_mesher.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Random.h>
#include <CGAL/make_mesh_3.h>
#include <CGAL/refine_mesh_3.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace seatfe::generate {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using LabelFunction = std::function<int(const Point&)>;
using Domain = CGAL::Labeled_mesh_domain_3<K>;
using Tr = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr>;
using Criteria = CGAL::Mesh_criteria_3<Tr>;

/// The size field in CGAL's form (a point, its dimension and index are given; only the point
/// is used).
struct SizeField {
  using FT = K::FT;
  using Index = Domain::Index;
  const LabelledDomain* d;
  const Domain* domain;
  FT operator()(const Point& p, int dim, const Index& index) const {
    if (dim == 3 && !d->free_labels.empty()) {
      const int label = static_cast<int>(domain->subdomain_index(index));
      if (std::find(d->free_labels.begin(), d->free_labels.end(), label) != d->free_labels.end())
        return d->free_cell_size;
    }
    return d->size(Vec3(p.x(), p.y(), p.z()));
  }
};

}  // namespace

double tet_quality(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  // 3 V / A_max is the shortest altitude; over the longest edge (a scale-free measure)
  const double v = std::abs((b - a).cross(c - a).dot(d - a)) / 6.0;
  const std::array<Vec3, 4> p{a, b, c, d};
  double amax = 0.0, lmax = 0.0;
  for (int i = 0; i < 4; ++i) {
    const Vec3& q0 = p[(i + 1) % 4];
    const Vec3& q1 = p[(i + 2) % 4];
    const Vec3& q2 = p[(i + 3) % 4];
    amax = std::max(amax, 0.5 * (q1 - q0).cross(q2 - q0).norm());
    for (int j = i + 1; j < 4; ++j) lmax = std::max(lmax, (p[i] - p[j]).norm());
  }
  if (amax <= 0.0 || lmax <= 0.0) return 0.0;
  return 3.0 * v / amax / lmax;
}

TetMesh mesh_labelled_domain(const LabelledDomain& d) {
  if (!d.label || !d.size) throw std::invalid_argument("mesh_labelled_domain: no label or size");
  if (!((d.hi - d.lo).array() > 0.0).all())
    throw std::invalid_argument("mesh_labelled_domain: empty bounding box");
  const auto& fl = d.label;
  const LabelFunction f = [&fl](const Point& p) { return fl(Vec3(p.x(), p.y(), p.z())); };
  CGAL::Random rng(d.seed);
  const K::Iso_cuboid_3 box(Point(d.lo.x(), d.lo.y(), d.lo.z()),
                            Point(d.hi.x(), d.hi.y(), d.hi.z()));
  namespace p = CGAL::parameters;
  Domain domain(p::function = f, p::bounding_object = box,
                p::relative_error_bound = d.relative_error, p::p_rng = &rng);
  const SizeField size{&d, &domain};
  Criteria criteria(p::facet_angle = d.facet_angle_deg, p::facet_size = size,
                    p::facet_distance = d.facet_distance,
                    p::cell_radius_edge_ratio = d.radius_edge_ratio, p::cell_size = size);
  // initial surface points on rays from every seed (a Fibonacci sphere of directions, a few
  // lengths), then the default initialisation for the rest (BD-5)
  C3t3 c3t3;
  auto& tr = c3t3.triangulation();
  const auto intersect = domain.construct_intersection_object();
  const double diag = (d.hi - d.lo).norm();
  std::vector<Vec3> placed;  // points closer than half the local size would force tiny cells
  for (const Vec3& s : d.seeds) {
    const Point ps(s.x(), s.y(), s.z());
    constexpr int kDirections = 24;
    for (int i = 0; i < kDirections; ++i) {
      const double zc = 1.0 - (2.0 * i + 1.0) / kDirections;
      const double rc = std::sqrt(1.0 - zc * zc), phi = 2.399963229728653 * i;  // golden angle
      const K::Vector_3 dir(rc * std::cos(phi), rc * std::sin(phi), zc);
      for (double len : {25.0, 60.0, 150.0, 0.5 * diag}) {
        const auto hit = intersect(K::Segment_3(ps, ps + len * dir));
        if (std::get<2>(hit) == 0) continue;
        const Point& q = std::get<0>(hit);
        const Vec3 qv(q.x(), q.y(), q.z());
        const double h = 0.5 * d.size(qv);
        if (std::any_of(placed.begin(), placed.end(),
                        [&](const Vec3& o) { return (o - qv).squaredNorm() < h * h; }))
          continue;
        placed.push_back(qv);
        const auto v = tr.insert(Tr::Weighted_point(q));
        if (v == Tr::Vertex_handle()) continue;
        c3t3.set_dimension(v, 2);
        c3t3.set_index(v, std::get<1>(hit));
      }
    }
  }
  if (tr.dimension() != 3) CGAL::Mesh_3::internal::init_c3t3(c3t3, domain, criteria, 20);
  CGAL::refine_mesh_3(
      c3t3, domain, criteria, d.odt_time_s > 0 ? p::odt(p::time_limit = d.odt_time_s) : p::no_odt(),
      d.perturb_time_s > 0
          ? p::perturb(p::time_limit = d.perturb_time_s, p::sliver_bound = d.sliver_bound_deg)
          : p::no_perturb(),
      d.exude ? p::exude(p::time_limit = d.exude_time_s, p::sliver_bound = d.sliver_bound_deg)
              : p::no_exude());  // CGAL: time_limit 0 is no limit
  TetMesh m;
  std::unordered_map<Tr::Vertex_handle, int> index;
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c) {
    std::array<int, 4> t{};
    for (int k = 0; k < 4; ++k) {
      const auto v = c->vertex(k);
      auto [it, fresh] = index.try_emplace(v, static_cast<int>(m.points.size()));
      if (fresh) {
        const auto& q = v->point();
        m.points.emplace_back(CGAL::to_double(q.x()), CGAL::to_double(q.y()),
                              CGAL::to_double(q.z()));
      }
      t[k] = it->second;
    }
    const Vec3& a = m.points[t[0]];
    if ((m.points[t[1]] - a).cross(m.points[t[2]] - a).dot(m.points[t[3]] - a) < 0.0)
      std::swap(t[2], t[3]);
    m.tets.push_back(t);
    m.labels.push_back(static_cast<int>(c3t3.subdomain_index(c)));
  }
  if (m.tets.empty()) throw std::runtime_error("mesh_labelled_domain: the mesher gave no cells");
  return m;
}

}  // namespace seatfe::generate
