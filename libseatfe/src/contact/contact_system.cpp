#include "seatfe/contact/contact_system.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "../core/scoped_timer.hpp"
#include "penalty_law.hpp"
#include "seatfe/contact/closest_point_search.hpp"
#include "seatfe/core/error.hpp"
#include "seatfe/mesh/exterior_faces.hpp"

namespace seatfe::contact {

namespace {

Vec3 node_x(const double* x, int n) { return Vec3(x[3 * n], x[3 * n + 1], x[3 * n + 2]); }

/// Geometry of a rigid wall at point p (CT-7): signed gap g along the outward normal n and the
/// wall point c. False when p is beyond the edges of a finite wall.
bool wall_gap(const RigidWall& w, const Vec3& off, const Vec3& p, double& g, Vec3& n, Vec3& c,
              double& r) {
  r = 0.0;
  if (w.shape == RigidWall::Shape::Sphere) {
    const Vec3 d = p - (w.tail + off);
    r = d.norm();
    if (r == 0.0) return false;
    n = d / r;
    g = r - w.radius;  // g = |x - c| - R (CT-7)
    c = w.tail + off + w.radius * n;
    return true;
  }
  n = (w.head - w.tail).normalized();
  const Vec3 o = w.tail + off;
  g = (p - o).dot(n);  // g = (x - x0) . n (CT-7)
  c = p - g * n;
  if (w.shape == RigidWall::Shape::FlatFinite) {
    const Vec3 l = (w.edge - w.edge.dot(n) * n).normalized(), m = n.cross(l);
    const double sl = (c - o).dot(l), sm = (c - o).dot(m);
    if (sl < 0.0 || sl > w.len_l || sm < 0.0 || sm > w.len_m) return false;
  }
  return true;
}

/// Outward unit normal of every node of s: the sum of its segments' area normals.
std::vector<Vec3> node_normals(const Surface& s, const double* x) {
  std::vector<Vec3> nrm(s.nodes.size(), Vec3::Zero());
  for (std::size_t k = 0; k < s.size(); ++k) {
    const auto& seg = s.segments[k];
    const Vec3 a = node_x(x, seg[0]), b = node_x(x, seg[1]), c = node_x(x, seg[2]);
    const bool tri = Surface::is_triangle(seg);
    const Vec3 n = tri ? Vec3((b - a).cross(c - a)) : Vec3((c - a).cross(node_x(x, seg[3]) - b));
    for (int v = 0; v < (tri ? 3 : 4); ++v) nrm[s.seg_local[k][v]] += n;
  }
  for (auto& n : nrm) n.normalize();
  return nrm;
}

/// Outward unit normal of node i of s alone (the same sum as node_normals, for the few nodes
/// that are searched in a cycle, CT-3).
Vec3 node_normal(const Surface& s, std::size_t i, const double* x) {
  Vec3 nrm = Vec3::Zero();
  for (int q = s.adj_start[i]; q < s.adj_start[i + 1]; ++q) {
    const auto& seg = s.segments[std::size_t(s.adj[q])];
    const Vec3 a = node_x(x, seg[0]), b = node_x(x, seg[1]), c = node_x(x, seg[2]);
    nrm += Surface::is_triangle(seg) ? Vec3((b - a).cross(c - a))
                                     : Vec3((c - a).cross(node_x(x, seg[3]) - b));
  }
  return nrm.normalized();
}

/// Area-weighted outward normal of every segment of s at x (|n| = area).
std::vector<Vec3> segment_area_normals(const Surface& s, const double* x) {
  std::vector<Vec3> out(s.size());
  for (std::size_t k = 0; k < s.size(); ++k) {
    const auto& seg = s.segments[k];
    const Vec3 a = node_x(x, seg[0]), b = node_x(x, seg[1]), c = node_x(x, seg[2]);
    out[k] = Surface::is_triangle(seg) ? Vec3(0.5 * (b - a).cross(c - a))
                                       : Vec3(0.5 * (c - a).cross(node_x(x, seg[3]) - b));
  }
  return out;
}

/// The part of node i's tributary area that faces direction d (unit): the adjacent segments
/// whose reference normal is within 60 degrees of -d (CT-8). A node on an edge carries only its
/// facing side; piecewise constant, so the stiffness has no derivative to miss (CT-10).
double facing_area(const Surface& s, const std::vector<Vec3>& an, std::size_t i, const Vec3& d) {
  double A = 0.0;
  for (int q = s.adj_start[i]; q < s.adj_start[i + 1]; ++q) {
    const int k = s.adj[q];
    const double area = an[k].norm();
    if (area > 0.0 && -an[k].dot(d) > 0.5 * area)
      A += area / (Surface::is_triangle(s.segments[k]) ? 3 : 4);
  }
  return A;
}

/// The nodes of s on a sharp edge: two of its facets that share an edge through it meet at more
/// than 60 degrees (CT-2a; a block's edge: 90, the coarse body's pelvis at the ITs: less).
std::vector<char> sharp_nodes(const Surface& s, const double* x) {
  const std::vector<Vec3> an = segment_area_normals(s, x);
  std::vector<char> sharp(s.nodes.size(), 0);
  auto corners = [&](int k) { return Surface::is_triangle(s.segments[std::size_t(k)]) ? 3 : 4; };
  for (std::size_t i = 0; i < s.nodes.size(); ++i)
    for (int q = s.adj_start[i]; q < s.adj_start[i + 1] && !sharp[i]; ++q)
      for (int r = q + 1; r < s.adj_start[i + 1] && !sharp[i]; ++r) {
        const int ka = s.adj[q], kb = s.adj[r];
        int common = 0;  // nodes the two facets share: 2 for an edge
        for (int a = 0; a < corners(ka); ++a)
          for (int b = 0; b < corners(kb); ++b)
            common += s.seg_local[std::size_t(ka)][a] == s.seg_local[std::size_t(kb)][b];
        const Vec3 &na = an[std::size_t(ka)], &nb = an[std::size_t(kb)];
        if (common >= 2 && na.dot(nb) < 0.5 * na.norm() * nb.norm()) sharp[i] = 1;
      }
  return sharp;
}

/// The master surface's normal at a closest point, interpolated from its nodes' normals `vn`
/// with the point's weights (CT-2a, after Phong's normal interpolation, 1975): continuous where
/// the point crosses from one facet to the next, unlike the facets' own normals. A node on a
/// sharp edge takes the hit facet's normal instead, so the edge is not rounded off.
Vec3 smooth_normal(const Surface& s, const std::vector<Vec3>& vn, const std::vector<char>& sharp,
                   const SurfaceHit& hit) {
  Vec3 n = Vec3::Zero();
  const auto seg = std::size_t(hit.segment);
  const auto& loc = s.seg_local[seg];
  for (int a = 0; a < (Surface::is_triangle(s.segments[seg]) ? 3 : 4); ++a) {
    const auto i = std::size_t(loc[a]);
    n += hit.w[a] * (sharp[i] ? hit.normal : vn[i]);
  }
  const double l = n.norm();
  return l > 0.0 ? Vec3(n / l) : hit.normal;
}

struct Pair {
  bool active = false, slide = false;
  int seg = -1;
  std::array<double, 4> w{};
  Vec3 n = Vec3::Zero();
  // the gap's gradient d g / d x_slave: (n . nf) nf inside a facet (nf its own normal),
  // n - (n . t) t on an edge along t, n at a vertex (CT-2a, CT-10)
  Vec3 dg = Vec3::Zero();
  double k = 0.0, fn = 0.0, dF = 0.0, pen = 0.0, r = 0.0, trial = 0.0;
  double fade = 1.0;   // edge fade-out factor (CT-2)
  bool found = false;  // a closest point within the search radius
  Vec3 ft = Vec3::Zero();
};

struct Pass {
  int result = 0;
  bool reverse = false;  // slave nodes are the interface's master side
  int interface = -1;    // index into model.contacts, -1 for a wall
  int slave_surface = -1, master_surface = -1, wall = -1;
  std::vector<int> nodes;
  std::vector<double> node_k;
  std::vector<double> node_h;     // walls: the node's surface size
  std::vector<double> node_area;  // slave tributary area (CT-8)
  std::vector<int> wall_local;    // walls: the node in the model surface, -1 when not on it
  double scale = 1.0;
  int soft = 0;
  double sofscl = 0.1;
  double fs = 0.0, fd = 0.0, dc = 0.0;
  bool tiebreak = false;
  double radius = 0.0;
  double d0 = 0.0;
  std::vector<double> g0;
  std::vector<char> enabled;
  std::vector<Pair> pair;
  std::vector<Vec3> ft_commit;
  std::vector<double> aug;         // augmented-Lagrangian penetration offsets (CT-11)
  std::vector<double> aug_before;  // the offsets before the last update (undo_augment)
  std::vector<Vec3> kin_f, kin_n;  // walls by constraint: force and normal, last cycle (CT-12)
  // far nodes (CT-3): node i is more than radius + far_slack[i] from every master segment when
  // it was at far_x[i] and the master surface's nodes were within far_motion[i] of its snapshot
  std::vector<double> far_slack, far_motion;
  std::vector<Vec3> far_x;
  std::vector<long> far_epoch;
  std::vector<char> act;  // pair[i].active, as bytes for the serial assembly
  std::vector<int> held;  // the master segment each node keeps while pairs are held (CT-2b)
  // tied nodes, implicit: the master point found in the reference configuration (segment and
  // weights), on which the gap is measured (small sliding, CT-9a)
  std::vector<int> tie_seg;
  std::vector<std::array<double, 4>> tie_w;
  bool friction() const { return fs > 0.0 || fd > 0.0; }
};

}  // namespace

struct ContactSystem::Impl {
  const Model& model;
  std::vector<double> mass;
  ContactOptions opt;
  std::vector<Surface> surfaces;               // stable addresses after construction (reserved)
  int wall_surface = -1;                       // the model's exterior surface, for rigid walls
  std::vector<std::vector<Vec3>> ref_normals;  // per surface: reference area normals
  std::vector<std::vector<Vec3>> master_vn;    // per master surface: node normals at x (CT-2a)
  std::vector<std::vector<char>> sharp;        // per surface: nodes on sharp edges (CT-2a)
  std::vector<std::unique_ptr<ClosestPointSearch>> search;
  std::vector<Pass> passes;
  std::vector<InterfaceResult> results;
  std::vector<InitialPenetration> initial;
  std::vector<Vec3> wall_off, wall_off_ref;
  std::vector<double> wall_t;
  std::vector<Vec3> wall_force_ref;
  double wall_work_done = 0.0;
  std::vector<double> xref;
  // rigid walls by the constraint method (CT-12)
  bool kinematic = false;
  bool hold = false;  // pairs keep their master facet between evaluations (CT-2b)
  // how far past its held facet's edge a node may go before it is searched again, over the
  // facet's size (CT-2b)
  static constexpr double hold_slack = 1e-3;
  std::vector<char> kin_node;            // per model node
  std::vector<Vec3> kin_off_prev;        // walls' offsets at the last constrain_walls
  std::vector<InterfaceResult> kin_res;  // per result, from the last constrain_walls
  double max_w2 = 0.0;
  ContactSystem::Costs cost;  // wall seconds of the search updates and the assembly
  std::vector<char> w2_skip;  // per model node: left out of max_w2 (rigid-body nodes)
  /// The springs' frequency bound: the largest Gershgorin row sum over the nodal mass, nodes
  /// without mass and the caller's (w2_skip) left out (CT-4).
  double spring_w2() const {
    double w2 = 0.0;
    if (mass.empty()) return w2;
    for (int n : spring_nodes) {
      const auto i = std::size_t(n);
      if (mass[i] > 0.0 && (w2_skip.empty() || !w2_skip[i]))
        w2 = std::max(w2, spring_k[i] / mass[i]);
    }
    return w2;
  }
  std::vector<SurfaceRef> surface_refs;           // what each interface surface was built from
  std::vector<std::array<int, 2>> iface_surface;  // per interface: slave and master surface
  // per surface: node coordinates at a snapshot, the largest node motion since, its epoch
  // (the far-node bound of CT-3)
  std::vector<std::vector<double>> snap_x;
  std::vector<double> snap_motion;
  std::vector<long> snap_epoch;
  std::vector<double> snap_limit;  // motion after which a surface takes a new snapshot
  std::vector<double> spring_k;    ///< Gershgorin row sums of the penalty springs per node (CT-4)
  std::vector<int> spring_nodes;   ///< the nodes with a non-zero row sum this evaluation

  Impl(const Model& m, const std::vector<double>& ms, ContactOptions o)
      : model(m), mass(ms), opt(o) {
    surfaces.reserve(2 * m.contacts.size() + 1);
    for (std::size_t c = 0; c < m.contacts.size(); ++c) add_interface(c);
    add_walls();
    make_searches();
    reference_state();
    for (auto& p : passes) reference_gaps(p);
  }

  /// the surface built from `r`: interfaces that name the same surface share it (one set of
  /// normals and one hierarchy)
  int shared_surface(const SurfaceRef& r, const std::string& name) {
    for (std::size_t k = 0; k < surface_refs.size(); ++k)
      if (surface_refs[k] == r) {
        surfaces[k].name += "; " + name;
        return static_cast<int>(k);
      }
    surfaces.push_back(build_surface(model, r, name));
    surface_refs.push_back(r);
    return static_cast<int>(surfaces.size()) - 1;
  }

  static double mean_segment_size(const Surface& sf) {
    double hmean = 0.0;
    for (double h : sf.seg_size) hmean += h / sf.seg_size.size();
    return hmean;
  }

  /// contact interface c: its surfaces, its result, and a pass each way (one for a tie)
  void add_interface(std::size_t c) {
    const ContactInterface& ci = model.contacts[c];
    const std::string who = "contact " + std::to_string(ci.id);
    const int sa = shared_surface(ci.slave, who + " slave");
    const int sb = shared_surface(ci.master, who + " master");
    iface_surface.push_back({sa, sb});
    results.push_back({"contact", ci.id});
    for (int dir = 0; dir < (ci.tiebreak ? 1 : 2); ++dir) {
      Pass p;
      p.result = static_cast<int>(results.size()) - 1;
      p.reverse = dir == 1;
      p.interface = static_cast<int>(c);
      p.slave_surface = dir == 0 ? sa : sb;
      p.master_surface = dir == 0 ? sb : sa;
      const Surface& ss = surfaces[p.slave_surface];
      p.nodes = ss.nodes;
      p.node_k = ss.node_stiffness;
      p.node_area = ss.node_area;
      p.scale = model.controls.contact_slsfac * (dir == 0 ? ci.sfs : ci.sfm);
      p.soft = ci.soft;
      p.sofscl = ci.sofscl;
      p.fs = ci.fs;
      p.fd = ci.fd;
      p.dc = ci.dc;
      p.tiebreak = ci.tiebreak;
      const Surface& ms2 = surfaces[p.master_surface];
      const double hmax = *std::max_element(ms2.seg_size.begin(), ms2.seg_size.end());
      const double hmean = mean_segment_size(ms2);
      // search radius: half the largest master segment, at most the mean size (CT-3)
      p.radius = std::max(std::min(0.5 * hmax, hmean), ci.tie_tolerance);
      p.d0 = opt.scheme == Scheme::Implicit ? opt.smoothing * hmean : 0.0;
      passes.push_back(std::move(p));
    }
  }

  /// per model node, from the exterior surface of the whole model: penalty stiffness, largest
  /// adjacent segment, area and place on that surface (-1: not on it)
  struct ModelSurfaceNodes {
    std::vector<double> k, h, area;
    std::vector<int> local;
  };
  ModelSurfaceNodes model_surface_nodes() {
    ModelSurfaceNodes out;
    std::vector<Id> all;
    for (const auto& part : model.parts) all.push_back(part.id);
    surfaces.push_back(build_surface_of_parts(model, all, "model"));
    wall_surface = static_cast<int>(surfaces.size()) - 1;
    const Surface& ws = surfaces.back();
    const std::size_t nn = model.num_nodes();
    out.k.assign(nn, 0.0);
    out.h.assign(nn, 0.0);
    out.area.assign(nn, 0.0);
    out.local.assign(nn, -1);
    for (std::size_t i = 0; i < ws.nodes.size(); ++i) {
      const int n = ws.nodes[i];
      out.k[n] = ws.node_stiffness[i];
      out.area[n] = ws.node_area[i];
      out.local[n] = static_cast<int>(i);
      for (int q = ws.adj_start[i]; q < ws.adj_start[i + 1]; ++q)
        out.h[n] = std::max(out.h[n], ws.seg_size[ws.adj[q]]);
    }
    return out;
  }

  /// rigid walls: a pass each, its slave nodes' stiffness and facing areas from the exterior
  /// surface of the whole model
  void add_walls() {
    if (model.rigid_walls.empty()) return;
    const ModelSurfaceNodes all = model_surface_nodes();
    double kmean = 0.0;
    int nk = 0;
    for (double kk : all.k)
      if (kk > 0.0) kmean += kk, ++nk;
    kmean /= std::max(1, nk);
    for (std::size_t wdx = 0; wdx < model.rigid_walls.size(); ++wdx) {
      const RigidWall& w = model.rigid_walls[wdx];
      if (opt.scheme == Scheme::Implicit && w.motion_curve != 0 && w.motion_kind != 1)
        throw InputError("", "rigid wall " + std::to_string(w.id) +
                                 ": the quasi-static solver takes displacement motion (OPT = 1)");
      results.push_back({"rigid_wall", w.id});
      Pass p;
      p.result = static_cast<int>(results.size()) - 1;
      p.wall = static_cast<int>(wdx);
      if (w.node_set == 0) {
        for (std::size_t i = 0; i < all.k.size(); ++i)
          if (all.k[i] > 0.0) p.nodes.push_back(static_cast<int>(i));
      } else {
        p.nodes = model.find_node_set(w.node_set)->nodes;
      }
      double hmean = 0.0;
      for (int n : p.nodes) {
        p.node_k.push_back(all.k[n] > 0.0 ? all.k[n] : kmean);  // interior node: a typical value
        p.node_h.push_back(all.h[n]);
        p.node_area.push_back(all.area[n] > 0.0 ? all.area[n] : 1.0);
        p.wall_local.push_back(all.local[n]);
        hmean += all.h[n] / std::max<std::size_t>(1, p.nodes.size());
      }
      // RWPNAL scales the wall penalty when it is not 0 (CT-12)
      const double rw = std::abs(model.controls.contact_rwpnal);
      p.scale = model.controls.contact_slsfac * w.stiffness_scale * (rw > 0.0 ? rw : 1.0);
      p.soft = 1;
      p.sofscl = 0.1;
      p.fs = p.fd = w.friction;
      p.radius = 0.0;
      p.d0 = opt.scheme == Scheme::Implicit ? opt.smoothing * hmean : 0.0;
      passes.push_back(std::move(p));
    }
  }

  /// a search structure only for the surfaces that are searched: the model surface of the
  /// rigid walls is not (walls are analytic, CT-7), and refitting it every cycle cost more than
  /// all the walls' work; the walls' motion state
  void make_searches() {
    for (std::size_t k = 0; k < surfaces.size(); ++k)
      search.push_back(static_cast<int>(k) == wall_surface ? nullptr
                       : opt.embree                        ? make_embree_search(surfaces[k])
                                                           : make_brute_force_search(surfaces[k]));
    wall_off.assign(model.rigid_walls.size(), Vec3::Zero());
    wall_off_ref = wall_off;
    wall_t.assign(model.rigid_walls.size(), 0.0);
    wall_force_ref.assign(model.rigid_walls.size(), Vec3::Zero());
  }

  /// the reference configuration: its normals, sharp nodes, search structures and snapshots
  /// (the far-node bound's, CT-3), and each pass's per-node state
  void reference_state() {
    const std::size_t nn = model.num_nodes();
    xref.resize(3 * nn);
    for (std::size_t i = 0; i < nn; ++i)
      for (int k = 0; k < 3; ++k) xref[3 * i + k] = model.coords[i][k];
    for (const auto& sf : surfaces) {
      ref_normals.push_back(segment_area_normals(sf, xref.data()));
      sharp.push_back(opt.smooth_normals ? sharp_nodes(sf, xref.data()) : std::vector<char>{});
    }
    for (auto& sr : search)
      if (sr) sr->update(xref.data());
    snap_x.resize(surfaces.size());
    snap_motion.assign(surfaces.size(), 0.0);
    snap_epoch.assign(surfaces.size(), 0);
    snap_limit.assign(surfaces.size(), 0.0);
    for (const auto& p : passes)
      if (p.interface >= 0 && !p.tiebreak) {
        double& lim = snap_limit[std::size_t(p.master_surface)];
        lim = lim > 0.0 ? std::min(lim, 0.25 * p.radius) : 0.25 * p.radius;
      }
    for (std::size_t k = 0; k < surfaces.size(); ++k) take_snapshot(k, xref.data());
    for (auto& p : passes) {
      const std::size_t n = p.nodes.size();
      p.far_slack.assign(n, 0.0);
      p.far_motion.assign(n, 0.0);
      p.far_x.assign(n, Vec3::Zero());
      p.far_epoch.assign(n, -1);
      p.act.assign(n, 0);
      p.held.assign(n, -1);
      p.g0.assign(n, 0.0);
      p.enabled.assign(n, 1);
      p.pair.assign(n, Pair{});
      p.ft_commit.assign(n, Vec3::Zero());
      p.aug.assign(n, 0.0);
    }
  }

  /// the master normal at a hit: smoothed from the node normals vn0, or the segment's own
  Vec3 master_normal(const Pass& p, const std::vector<Vec3>& vn0, const SurfaceHit& hit) const {
    return opt.smooth_normals
               ? smooth_normal(surfaces[p.master_surface], vn0, sharp[p.master_surface], hit)
               : hit.normal;
  }

  /// a tied node's master point in the reference configuration (implicit ties, CT-9a), and its
  /// baseline on the gap as evaluate() measures it, so the tie starts unloaded
  void tie_reference(Pass& p, std::size_t i, const Vec3& xp, double tie_tol,
                     const std::vector<Vec3>& ns0, const std::vector<Vec3>& vn0) {
    if (p.tie_seg.empty()) {
      p.tie_seg.assign(p.nodes.size(), -1);
      p.tie_w.assign(p.nodes.size(), {});
    }
    SurfaceHit hit;
    search[p.master_surface]->closest(xp, std::max(p.radius, tie_tol), hit, p.nodes[i], &ns0[i]);
    p.tie_seg[i] = hit.segment;
    p.tie_w[i] = hit.w;
    hit = tie_hit(p, i, xref.data());
    p.g0[i] = (xp - hit.point).dot(master_normal(p, vn0, hit));
  }

  /// the pass's gaps in the reference configuration: ties enabled within their tolerance (CT-9),
  /// initial penetrations recorded (IGNORE = 1 keeps them as baselines, CT-9), a
  /// node that starts behind a wall not one of its slave nodes
  void reference_gaps(Pass& p) {
    const ContactInterface* ci = p.interface >= 0 ? &model.contacts[p.interface] : nullptr;
    std::vector<Vec3> ns0, vn0;
    if (p.slave_surface >= 0) ns0 = node_normals(surfaces[p.slave_surface], xref.data());
    if (p.master_surface >= 0 && opt.smooth_normals)
      vn0 = node_normals(surfaces[p.master_surface], xref.data());
    const bool tie = ci && ci->tiebreak;
    double tie_tol = 0.0;
    if (tie)  // (CT-9)
      tie_tol = ci->tie_tolerance > 0.0 ? ci->tie_tolerance
                                        : 0.1 * mean_segment_size(surfaces[p.master_surface]);
    for (std::size_t i = 0; i < p.nodes.size(); ++i) {
      const Vec3 xp = node_x(xref.data(), p.nodes[i]);
      double g = 0.0;
      bool found = false;
      if (p.wall >= 0) {
        Vec3 n, c;
        double r;
        found = wall_gap(model.rigid_walls[p.wall], Vec3::Zero(), xp, g, n, c, r);
      } else {
        SurfaceHit hit;
        found = search[p.master_surface]->closest(xp, std::max(p.radius, tie_tol), hit, p.nodes[i],
                                                  &ns0[i]);
        if (found) {
          const Vec3 n = master_normal(p, vn0, hit);
          g = (xp - hit.point).dot(n);
          found = (xp - hit.point - g * n).norm() <= std::abs(g) || tie;
        }
      }
      if (tie) {
        p.enabled[i] = found && std::abs(g) <= tie_tol;
        if (p.enabled[i]) p.g0[i] = g;
        if (p.enabled[i] && p.wall < 0 && opt.scheme == Scheme::Implicit)
          tie_reference(p, i, xp, tie_tol, ns0, vn0);
        continue;
      }
      if (!found || g >= 0.0) continue;
      const double tol = 1e-9 * (1.0 + xp.norm());
      if (g > -tol) continue;
      if (p.wall >= 0 && g < -p.node_h[i]) {
        p.enabled[i] = 0;
        continue;
      }
      std::ostringstream who;
      if (ci)
        who << "contact " << ci->id << (p.reverse ? " (master on slave)" : " (slave on master)");
      else
        who << "rigid wall " << model.rigid_walls[p.wall].id;
      initial.push_back({who.str(), model.node_ids[p.nodes[i]], -g});
      if (ci && ci->initial == seatfe::InitialPenetration::Baseline) p.g0[i] = g;
    }
  }

  /// Small sliding (CT-9a): tied node i's master point of the reference configuration (its
  /// segment and weights) at coordinates x, with the segment's own normal there (a triangle's
  /// (b − a) × (c − a), a quadrilateral's diagonals' cross product). The gap's gradient on the
  /// slave is the normal itself: feature 2.
  SurfaceHit tie_hit(const Pass& p, std::size_t i, const double* x) const {
    const auto& mn = surfaces[std::size_t(p.master_surface)].segments[std::size_t(p.tie_seg[i])];
    SurfaceHit hit;
    hit.segment = p.tie_seg[i];
    hit.w = p.tie_w[i];
    for (int a = 0; a < 4; ++a) hit.point += hit.w[a] * node_x(x, mn[a]);
    const Vec3 x0 = node_x(x, mn[0]), x1 = node_x(x, mn[1]), x2 = node_x(x, mn[2]);
    const Vec3 ar = mn[2] == mn[3] ? Vec3((x1 - x0).cross(x2 - x0))
                                   : Vec3((x2 - x0).cross(node_x(x, mn[3]) - x1));
    hit.normal = ar.normalized();
    hit.feature = 2;
    return hit;
  }

  void take_snapshot(std::size_t k, const double* x) {
    const Surface& sf = surfaces[k];
    snap_x[k].resize(3 * sf.nodes.size());
    for (std::size_t i = 0; i < sf.nodes.size(); ++i)
      for (std::size_t c = 0; c < 3; ++c)
        snap_x[k][3 * i + c] = x[3 * std::size_t(sf.nodes[i]) + c];
    snap_motion[k] = 0.0;
    ++snap_epoch[k];
  }

  /// The largest node motion of every searched surface since its snapshot; a new snapshot (and
  /// so a new epoch, which ends every far node's skip) when it exceeds the surface's limit.
  void update_snapshots(const double* x) {
    for (std::size_t k = 0; k < surfaces.size(); ++k) {
      if (!(snap_limit[k] > 0.0)) continue;
      const Surface& sf = surfaces[k];
      const std::vector<double>& X0 = snap_x[k];
      const long nn = static_cast<long>(sf.nodes.size());
      double m2 = 0.0;
#pragma omp parallel for reduction(max : m2) schedule(static) if (nn > 20000)
      for (long i = 0; i < nn; ++i) {
        const std::size_t n = std::size_t(sf.nodes[std::size_t(i)]), j = 3 * std::size_t(i);
        const double dx = x[3 * n] - X0[j], dy = x[3 * n + 1] - X0[j + 1],
                     dz = x[3 * n + 2] - X0[j + 2];
        m2 = std::max(m2, dx * dx + dy * dy + dz * dz);
      }
      snap_motion[k] = std::sqrt(m2);
      if (snap_motion[k] > snap_limit[k]) take_snapshot(k, x);
    }
  }

  double contact_stiffness(const Pass& p, std::size_t i, int seg, double area) const {
    const int n = p.nodes[i];
    // stiffness per unit area of the slave side, of the master segment when softer, times the
    // slave node's facing area (CT-1)
    double per_area = p.node_k[i] / p.node_area[i];
    double mstar = mass.empty() ? 0.0 : mass[n];
    if (seg >= 0) {
      const Surface& ms = surfaces[p.master_surface];
      const double A = ms.seg_size[seg] * ms.seg_size[seg];
      per_area = std::min(per_area, ms.seg_stiffness[seg] / A);
      if (!mass.empty()) {
        const auto& sn = ms.segments[seg];
        double mm = 0.0;
        for (int a = 0; a < 4; ++a) mm += 0.25 * mass[sn[a]];
        mstar = std::min(mstar, mm);
      }
    }
    double k = p.scale * area * per_area;
    // implicit: rigid walls are smooth and take a 10 times stiffer penalty than faceted
    // deformable pairs (fewer augmentation rounds, CT-4)
    if (opt.scheme == Scheme::Implicit) return opt.implicit_scale * (p.wall >= 0 ? 10.0 : 1.0) * k;
    if ((p.soft == 1 || p.wall >= 0) && opt.dt0 > 0.0)
      k = std::max(k, p.sofscl * 0.5 * mstar / (opt.dt0 * opt.dt0));  // SOFT = 1 (CT-4)
    return k;
  }

  /// What one pass's node loop needs besides the pass: its master surface, the slave side's
  /// reference normals, its wall, the master's node normals (CT-2a).
  struct PassView {
    bool far_skip = false;  // far nodes skip the search (CT-3)
    std::size_t msf = 0;
    const std::vector<Vec3>* an = nullptr;
    const RigidWall* w = nullptr;
    const std::vector<Vec3>* vn = nullptr;
  };

  void evaluate(const double* x, double dt, std::vector<double>& f, std::vector<StiffnessEntry>* K,
                std::vector<StiffnessEntry>* K_rest) {
    prepare(x);
    for (auto& p : passes) {
      const long np = static_cast<long>(p.nodes.size());
      PassView v;
      v.far_skip = p.interface >= 0 && !p.tiebreak;
      v.msf = p.master_surface >= 0 ? std::size_t(p.master_surface) : 0;
      v.an = p.slave_surface >= 0 ? &ref_normals[p.slave_surface]
             : p.wall >= 0        ? &ref_normals[wall_surface]
                                  : nullptr;
      v.w = p.wall >= 0 ? &model.rigid_walls[p.wall] : nullptr;
      v.vn = p.master_surface >= 0 && opt.smooth_normals ? &master_vn[v.msf] : nullptr;
      long searched = 0, near = 0;
#pragma omp parallel for schedule(dynamic, 64) reduction(+ : searched, near)
      for (long ii = 0; ii < np; ++ii)
        p.act[std::size_t(ii)] = pair_node(p, v, std::size_t(ii), x, dt, searched, near) ? 1 : 0;
      InterfaceResult& res = results[p.result];
      res.searched_nodes += searched;
      res.near_nodes += near;
      seatfe::detail::ScopedTimer timer(cost.assembly_s);
      assemble(p, v, f, K, K_rest);  // serial: deterministic
    }
    if (kinematic) add_kinematic_results();
    max_w2 = spring_w2();
  }

  /// The searches and snapshots at x, the master surfaces' node normals (CT-2a), the results
  /// and the spring rows of the last evaluation cleared.
  void prepare(const double* x) {
    {
      seatfe::detail::ScopedTimer timer(cost.refit_s);
      for (auto& s : search)
        if (s) s->update(x);
    }
    update_snapshots(x);
    if (opt.smooth_normals) {
      master_vn.resize(surfaces.size());
      std::vector<char> done(surfaces.size(), 0);
      for (const auto& p : passes)
        if (p.master_surface >= 0 && !done[std::size_t(p.master_surface)]++)
          master_vn[std::size_t(p.master_surface)] =
              node_normals(surfaces[std::size_t(p.master_surface)], x);
    }
    for (auto& r : results) {
      const std::string kind = r.kind;
      const Id id = r.id;
      r = InterfaceResult{kind, id};
    }
    max_w2 = 0.0;
    if (spring_k.size() != model.num_nodes()) spring_k.assign(model.num_nodes(), 0.0);
    for (int n : spring_nodes) spring_k[std::size_t(n)] = 0.0;  // only what the last one set
    spring_nodes.clear();
  }

  /// Slave node i of pass p: its master point (or wall), gap, penalty force and friction;
  /// true when it carries a force.
  bool pair_node(Pass& p, const PassView& v, std::size_t i, const double* x, double dt,
                 long& searched, long& near) {
    // a node still farther than the radius from every master segment: no search (CT-3); its
    // pair is clean since the search that found nothing, so it is not touched
    if (v.far_skip && p.far_epoch[i] == snap_epoch[v.msf] &&
        (node_x(x, p.nodes[i]) - p.far_x[i]).norm() + snap_motion[v.msf] + p.far_motion[i] <
            p.far_slack[i])
      return false;
    Pair& q = p.pair[i];
    // reset only what the last evaluation wrote: a pair neither found nor faded is still Pair{}
    // (walls write the normal first)
    if (v.w || q.found || q.fade != 1.0) q = Pair{};
    if (!p.enabled[i]) return false;
    const int sn = p.nodes[i];
    if (v.w && kinematic && kin_node[std::size_t(sn)]) return false;  // held by constraint (CT-12)
    const Vec3 xp = node_x(x, sn);
    double g = 0.0;
    Vec3 slip = xp - node_x(xref.data(), sn);
    if (v.w) {
      Vec3 c;
      if (!wall_gap(*v.w, wall_off[p.wall], xp, g, q.n, c, q.r)) return false;
      slip -= wall_off[p.wall] - wall_off_ref[p.wall];
    } else if (!pair_on_surface(p, v, i, x, xp, g, slip, searched)) {
      return false;
    }
    q.found = true;
    ++near;
    q.pen = p.g0[i] - g;
    return contact_law(p, v, i, slip, dt);
  }

  /// The master facet of a slave node (held, tied or searched; only facets facing the node's
  /// normal are candidates, CT-2), its gap along the interpolated normal (CT-2a), the edge fade
  /// (CT-2) and the master's share of the slip; false where none is near or it faded out.
  bool pair_on_surface(Pass& p, const PassView& v, std::size_t i, const double* x, const Vec3& xp,
                       double& g, Vec3& slip, long& searched) {
    Pair& q = p.pair[i];
    const int sn = p.nodes[i];
    const std::size_t msf = v.msf;
    SurfaceHit hit;
    bool got = false;
    if (!p.tie_seg.empty() && p.tie_seg[i] >= 0) {
      hit = tie_hit(p, i, x);  // small sliding (CT-9a)
      got = true;
    } else if (hold && p.held[i] >= 0) {
      // the held facet while the node stays over it (CT-2b)
      hit = closest_on_segment(surfaces[msf], p.held[i], x, xp);
      const Vec3 d = xp - hit.point;
      const double e = (d - d.dot(hit.normal) * hit.normal).norm();
      got = hit.distance2 <= p.radius * p.radius &&
            e <= hold_slack * surfaces[msf].seg_size[std::size_t(p.held[i])];
    }
    if (!got) {
      const Vec3 ns = node_normal(surfaces[p.slave_surface], i, x);
      ++searched;
      got = search[msf]->closest(xp, p.radius, hit, sn, &ns);
      if (hold) p.held[i] = got ? hit.segment : -1;
    }
    if (!got) {
      if (v.far_skip) remember_far(p, v.msf, i, xp);
      return false;
    }
    p.far_epoch[i] = -1;  // found: no skip until a search finds nothing again
    // the gap along the outward normal (CT-2), interpolated over the facets (CT-2a)
    const Vec3 nf = hit.normal;
    if (opt.smooth_normals) hit.normal = smooth_normal(surfaces[msf], *v.vn, sharp[msf], hit);
    q.dg = hit.feature == 0   ? Vec3(hit.normal.dot(nf) * nf)
           : hit.feature == 1 ? Vec3(hit.normal - hit.normal.dot(hit.edge) * hit.edge)
                              : hit.normal;
    g = (xp - hit.point).dot(hit.normal);
    // a node beside the surface's edge is not over it: its force fades out smoothly with the
    // offset along the surface over a quarter of the segment size (CT-2)
    if (!p.tiebreak) {
      const double e = (xp - hit.point - g * hit.normal).norm();
      const double sz = std::min(1.0, e / (0.25 * surfaces[msf].seg_size[hit.segment]));
      q.fade = 1.0 - sz * sz * (3.0 - 2.0 * sz);
      if (q.fade <= 0.0) return false;
    }
    q.seg = hit.segment;
    q.w = hit.w;
    q.n = hit.normal;
    const auto& mn = surfaces[msf].segments[q.seg];
    for (int a = 0; a < 4; ++a)
      if (q.w[a] != 0.0) slip -= q.w[a] * (node_x(x, mn[a]) - node_x(xref.data(), mn[a]));
    return true;
  }

  /// A node the search did not find: how far it is from any segment, facing or not, up to twice
  /// the radius, so the next evaluations may skip it while it cannot have come near (CT-3).
  void remember_far(Pass& p, std::size_t msf, std::size_t i, const Vec3& xp) {
    SurfaceHit any;
    const double R = 2.0 * p.radius;
    const double d =
        search[msf]->closest(xp, R, any, p.nodes[i], nullptr) ? std::sqrt(any.distance2) : R;
    p.far_epoch[i] = d > p.radius ? snap_epoch[msf] : -1;
    p.far_slack[i] = d - p.radius;
    p.far_x[i] = xp;
    p.far_motion[i] = snap_motion[msf];
  }

  /// The penalty force of a paired node (CT-1, CT-9, CT-11) and its Coulomb friction (CT-5);
  /// false where it carries none.
  bool contact_law(Pass& p, const PassView& v, std::size_t i, const Vec3& slip, double dt) {
    Pair& q = p.pair[i];
    const double pen_eff = q.pen + p.aug[i];  // with the multiplier's offset (CT-11)
    // the slave area that faces the master: the stiffness per unit area times it (CT-1)
    double A = p.node_area[i];
    if (p.slave_surface >= 0)
      A = facing_area(surfaces[p.slave_surface], *v.an, i, q.n);
    else if (p.wall >= 0 && p.wall_local[i] >= 0)
      A = facing_area(surfaces[wall_surface], *v.an, p.wall_local[i], q.n);
    q.k = contact_stiffness(p, i, q.seg, A);
    if (p.tiebreak) {  // gap held both ways (CT-9)
      q.fn = q.k * pen_eff;
      q.dF = q.k;
    } else {
      q.fn = detail::penalty_force(q.k, pen_eff, p.d0, q.dF);
      if (q.fn <= 0.0) return false;
      q.fn *= q.fade;
      q.dF *= q.fade;
    }
    q.active = true;
    if (p.friction()) {
      const Vec3 st = slip - slip.dot(q.n) * q.n;
      Vec3 fo = p.ft_commit[i] - p.ft_commit[i].dot(q.n) * q.n;  // onto the new tangent plane
      if (fo.norm() > 0.0) fo *= p.ft_commit[i].norm() / fo.norm();
      const double mu =
          detail::friction_coefficient(p.fs, p.fd, p.dc, dt > 0.0 ? st.norm() / dt : 0.0);
      q.slide = detail::coulomb_return(fo, st, q.k * opt.tangential_scale, mu, std::abs(q.fn), q.ft,
                                       q.trial);
    }
    return true;
  }

  /// The pass's active pairs into the forces, the spring rows (CT-4), the results and, with K,
  /// the stiffness (CT-10).
  void assemble(const Pass& p, const PassView& v, std::vector<double>& f,
                std::vector<StiffnessEntry>* K, std::vector<StiffnessEntry>* K_rest) {
    InterfaceResult& res = results[p.result];
    for (std::size_t i = 0; i < p.nodes.size(); ++i) {
      if (!p.act[i]) continue;  // a byte per node: the inactive pairs stay out of the cache
      const Pair& q = p.pair[i];
      const int sn = p.nodes[i];
      const Vec3 F = q.fn * q.n + q.ft;  // on the slave node
      for (int k = 0; k < 3; ++k) f[3 * sn + k] += F[k];
      int nodes[5] = {sn, -1, -1, -1, -1};
      double coef[5] = {1.0, 0, 0, 0, 0};
      int nl = 1;
      if (q.seg >= 0) {
        const auto& mn = surfaces[p.master_surface].segments[q.seg];
        for (int a = 0; a < 4; ++a) {
          if (q.w[a] == 0.0) continue;
          for (int k = 0; k < 3; ++k) f[3 * mn[a] + k] -= q.w[a] * F[k];
          nodes[nl] = mn[a];
          coef[nl++] = -q.w[a];
        }
      }
      // the spring k b b^T: node a's Gershgorin row sum is k |b_a| sum_b |b_b| (CT-4)
      double bsum = 0.0;
      for (int a = 0; a < nl; ++a) bsum += std::abs(coef[a]);
      for (int a = 0; a < nl; ++a) {
        double& row = spring_k[std::size_t(nodes[a])];
        if (row == 0.0) spring_nodes.push_back(nodes[a]);
        row += q.k * std::abs(coef[a]) * bsum;
      }
      const bool slave_side = !p.reverse;
      res.force_on_slave += slave_side ? F : Vec3(-F);
      res.force_on_master += slave_side ? Vec3(-F) : F;
      ++res.active_nodes;
      res.sliding_nodes += q.slide;
      res.max_penetration = std::max(res.max_penetration, q.pen);
      if (!K) continue;
      Mat3 M, Mr;
      const bool rest = pair_stiffness(p, v, q, K_rest != nullptr, M, Mr);
      for (int a = 0; a < nl; ++a)
        for (int b = 0; b < nl; ++b)
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) {
              const int row = 3 * nodes[a] + r, col = 3 * nodes[b] + c;
              K->push_back({row, col, coef[a] * coef[b] * M(r, c)});
              if (rest) K_rest->push_back({row, col, coef[a] * coef[b] * Mr(r, c)});
            }
    }
  }

  /// A pair's 3 x 3 stiffness M = dF n n^T + friction (stick: k P; slip: mu fn / |f*| k (P -
  /// t t^T)) and, where asked, its non-symmetric rest Mr (CT-10); true where Mr is not zero.
  bool pair_stiffness(const Pass& p, const PassView& v, const Pair& q, bool with_rest, Mat3& M,
                      Mat3& Mr) const {
    M = q.dF * q.n * q.n.transpose();
    Mr = Mat3::Zero();
    bool rest = false;
    // the interpolated normal: the gap's gradient is q.dg, not n (CT-2a); the difference, dF n
    // (dg - n)^T, goes with the rest
    if (with_rest && q.seg >= 0 && opt.smooth_normals) {
      const Vec3 dg = q.dg - q.n;
      if (dg.squaredNorm() > 1e-24) {
        Mr = q.dF * q.n * dg.transpose();
        rest = true;
      }
    }
    if (p.friction()) {
      const Mat3 P = Mat3::Identity() - q.n * q.n.transpose();
      if (!q.slide) {
        M += q.k * opt.tangential_scale * P;
      } else if (q.trial > 0.0) {
        const Vec3 t = q.ft.normalized();
        M += (q.ft.norm() / q.trial) * q.k * opt.tangential_scale * (P - t * t.transpose());
        // sliding: f_t = mu |f_n| t also grows with f_n, (|f_t| / f_n) dF t n^T: not symmetric,
        // returned apart for the products J v (CT-10)
        if (with_rest && q.fn != 0.0) {
          Mr += (q.ft.norm() / q.fn) * q.dF * t * q.n.transpose();
          rest = true;
        }
      }
    }
    if (v.w && v.w->shape == RigidWall::Shape::Sphere && q.r > 0.0)  // curvature term (CT-10)
      M -= (q.fn / q.r) * (Mat3::Identity() - q.n * q.n.transpose());
    return rest;
  }

  /// The constraint forces of this cycle (CT-12) into the results.
  void add_kinematic_results() {
    for (std::size_t r = 0; r < results.size(); ++r) {
      const InterfaceResult& kr = kin_res[r];
      results[r].force_on_slave += kr.force_on_slave;
      results[r].force_on_master += kr.force_on_master;
      results[r].active_nodes += kr.active_nodes;
      results[r].sliding_nodes += kr.sliding_nodes;
      results[r].max_penetration = std::max(results[r].max_penetration, kr.max_penetration);
    }
  }

  double augment() {
    double worst = 0.0;
    for (auto& p : passes) p.aug_before = p.aug;
    for (auto& p : passes)
      for (std::size_t i = 0; i < p.nodes.size(); ++i) {
        if (p.wall < 0 && !opt.augment_deformable) break;
        const Pair& q = p.pair[i];
        if (!q.found) {
          p.aug[i] = 0.0;
          continue;
        }
        if (q.active) worst = std::max(worst, std::abs(q.pen));
        // Uzawa: lambda <- max(0, lambda + k delta), kept as a length o = lambda / k (CT-11)
        p.aug[i] = p.tiebreak ? p.aug[i] + q.pen : std::max(0.0, p.aug[i] + q.pen);
      }
    return worst;
  }

  void commit(const double* x) {
    // work of the walls on the model: trapezoid of the force over the wall's displacement
    for (std::size_t k = 0; k < passes.size(); ++k) {
      const Pass& p = passes[k];
      if (p.wall < 0) continue;
      const Vec3 F = results[p.result].force_on_slave;
      wall_work_done +=
          0.5 * (F + wall_force_ref[p.wall]).dot(wall_off[p.wall] - wall_off_ref[p.wall]);
      wall_force_ref[p.wall] = F;
    }
    std::copy(x, x + xref.size(), xref.begin());
    wall_off_ref = wall_off;
    for (auto& p : passes)
      for (std::size_t i = 0; i < p.nodes.size(); ++i)
        p.ft_commit[i] = p.pair[i].active ? p.pair[i].ft : Vec3::Zero();
  }
};

ContactSystem::ContactSystem(const Model& model, const std::vector<double>& mass,
                             ContactOptions options)
    : impl_(std::make_unique<Impl>(model, mass, options)) {}
ContactSystem::~ContactSystem() = default;

bool ContactSystem::empty() const { return impl_->passes.empty(); }

void ContactSystem::take_friction_from(const ContactSystem& other) {
  auto& P = impl_->passes;
  const auto& Q = other.impl_->passes;
  bool same = P.size() == Q.size();
  for (std::size_t k = 0; same && k < P.size(); ++k) same = P[k].nodes == Q[k].nodes;
  if (!same)
    throw InputError("", "contact state: the two contact systems are not of the same model");
  for (std::size_t k = 0; k < P.size(); ++k)
    for (std::size_t i = 0; i < P[k].nodes.size(); ++i)
      P[k].ft_commit[i] = Q[k].pair[i].active ? Q[k].pair[i].ft : Vec3::Zero();
}

void ContactSystem::set_time(double t, const std::function<double(Id, double)>& curve) {
  Impl& s = *impl_;
  for (std::size_t k = 0; k < s.model.rigid_walls.size(); ++k) {
    const RigidWall& w = s.model.rigid_walls[k];
    if (w.motion_curve == 0) continue;
    const Vec3 dir = w.motion_dir.normalized();
    if (w.motion_kind == 1) {
      s.wall_off[k] = curve(w.motion_curve, t) * dir;  // displacement along the direction
    } else {
      if (t < s.wall_t[k]) s.wall_off[k].setZero(), s.wall_t[k] = 0.0;  // a new phase
      // velocity integrated by the trapezoid rule
      s.wall_off[k] += 0.5 * (curve(w.motion_curve, s.wall_t[k]) + curve(w.motion_curve, t)) *
                       (t - s.wall_t[k]) * dir;
    }
    s.wall_t[k] = t;
  }
}

void ContactSystem::set_wall_constraint(const std::vector<char>& node_ok) {
  Impl& s = *impl_;
  if (node_ok.size() != s.model.num_nodes())
    throw std::invalid_argument("set_wall_constraint: one flag per node expected");
  s.kinematic = !s.model.rigid_walls.empty();
  s.kin_node = node_ok;
  s.kin_off_prev = s.wall_off;
  s.kin_res.clear();
  for (const auto& r : s.results) s.kin_res.push_back({r.kind, r.id});
}

WallConstraintWork ContactSystem::constrain_walls(double dt, double dt_prev, double dtavg,
                                                  const double* x, const double* v_old, double* v,
                                                  const std::vector<double>& inv_mass) {
  Impl& s = *impl_;
  WallConstraintWork work;
  if (!s.kinematic || dt <= 0.0 || dtavg <= 0.0) return work;
  for (auto& r : s.kin_res) r = InterfaceResult{r.kind, r.id};
  for (auto& p : s.passes) {
    if (p.wall < 0) continue;
    p.kin_f.assign(p.nodes.size(), Vec3::Zero());
    p.kin_n.assign(p.nodes.size(), Vec3::Zero());
    const RigidWall& w = s.model.rigid_walls[std::size_t(p.wall)];
    const Vec3 off = s.wall_off[std::size_t(p.wall)];
    const Vec3 vw = (off - s.kin_off_prev[std::size_t(p.wall)]) / dt;  // the wall's velocity
    const double mu = p.fs;
    InterfaceResult& res = s.kin_res[std::size_t(p.result)];
    for (std::size_t i = 0; i < p.nodes.size(); ++i) {
      const int n = p.nodes[i];
      const auto un = std::size_t(n);
      if (!p.enabled[i] || !s.kin_node[un] || s.mass.empty() || s.mass[un] <= 0.0) continue;
      const Vec3 vb(v[3 * un], v[3 * un + 1], v[3 * un + 2]);
      const Vec3 xp = node_x(x, n) + dt * vb;  // the predicted position at t^{n+1}
      double g = 0.0, r = 0.0;
      Vec3 nrm, c;
      if (!wall_gap(w, off, xp, g, nrm, c, r) || g >= 0.0) continue;
      // deeper than the node's surface size: it came from the far side, not this wall's node
      if (p.node_h[i] > 0.0 && g < -p.node_h[i]) continue;
      const Vec3 P(inv_mass[3 * un] > 0.0 ? 1.0 : 0.0, inv_mass[3 * un + 1] > 0.0 ? 1.0 : 0.0,
                   inv_mass[3 * un + 2] > 0.0 ? 1.0 : 0.0);  // the free dofs
      const Vec3 Pn = P.cwiseProduct(nrm);
      const double nPn = nrm.dot(Pn);
      if (nPn < 1e-6) continue;  // no free dof along the normal
      // back onto the wall along the normal over the free dofs: dv = -g / (dt n.Pn) P n (CT-12)
      Vec3 dv = (-g / (dt * nPn)) * Pn;
      if (mu > 0.0) {  // Coulomb: |m dv_t| <= mu |m dv_n|, stick below it (CT-12)
        const Vec3 vr = vb + dv - vw;
        const Vec3 vt = P.cwiseProduct(vr - vr.dot(nrm) * nrm);
        const double jn = dv.norm(), vtn = vt.norm();
        if (vtn <= mu * jn) {
          dv -= vt;
        } else {
          dv -= (mu * jn / vtn) * vt;
          ++res.sliding_nodes;
        }
      }
      const Vec3 va = vb + dv;
      for (int k = 0; k < 3; ++k) v[3 * un + k] = va[k];
      const double m = s.mass[un];
      const Vec3 F = (m / dtavg) * dv;  // the wall's force on the node at t^n (CT-12)
      const Vec3 vo(v_old[3 * un], v_old[3 * un + 1], v_old[3 * un + 2]);
      // its work over both half intervals beside t^n (trapezoid, EX-10) and the change of the
      // kinetic energy at t^n, taken from the mean of the half-step velocities (EX-9)
      work.work += 0.5 * F.dot(dt_prev * vo + dt * va);
      work.kinetic_change += 0.125 * m * ((vo + va).squaredNorm() - (vo + vb).squaredNorm());
      work.mv2_change += m * (va.squaredNorm() - vb.squaredNorm());
      p.kin_f[i] = F;
      p.kin_n[i] = nrm;
      res.force_on_slave += F;
      res.force_on_master -= F;
      ++res.active_nodes;
      res.max_penetration = std::max(res.max_penetration, -g);
    }
  }
  s.kin_off_prev = s.wall_off;
  return work;
}

void ContactSystem::evaluate(const double* x, double dt, std::vector<double>& f,
                             std::vector<StiffnessEntry>* K, std::vector<StiffnessEntry>* K_rest) {
  impl_->evaluate(x, dt, f, K, K_rest);
}
void ContactSystem::commit(const double* x) { impl_->commit(x); }
void ContactSystem::hold_pairs(bool on) {
  impl_->hold = on;
  for (auto& p : impl_->passes) std::fill(p.held.begin(), p.held.end(), -1);
}
double ContactSystem::augment() { return impl_->augment(); }
void ContactSystem::undo_augment() {
  for (auto& p : impl_->passes)
    if (p.aug_before.size() == p.aug.size()) p.aug = p.aug_before;
}
double ContactSystem::wall_work() const { return impl_->wall_work_done; }
double ContactSystem::typical_stiffness() const {
  double k = 0.0;
  long n = 0;
  for (const auto& p : impl_->passes)
    for (std::size_t i = 0; i < p.nodes.size(); ++i, ++n)
      k += impl_->contact_stiffness(p, i, -1, p.node_area[i]);
  return n ? k / static_cast<double>(n) : 0.0;
}
double ContactSystem::length_scale() const {
  double h = std::numeric_limits<double>::infinity();
  for (const auto& s : impl_->surfaces)
    for (double v : s.seg_size) h = std::min(h, v);
  return std::isfinite(h) ? h : 1.0;
}
double ContactSystem::max_frequency_sq() const { return impl_->max_w2; }

std::vector<std::pair<int, double>> ContactSystem::spring_rows() const {
  std::vector<std::pair<int, double>> out;
  out.reserve(impl_->spring_nodes.size());
  for (int n : impl_->spring_nodes) out.emplace_back(n, impl_->spring_k[std::size_t(n)]);
  return out;
}

void ContactSystem::set_masses(const std::vector<double>& mass) {
  impl_->mass = mass;
  impl_->max_w2 = impl_->spring_w2();  // the bound again with the new masses
}
void ContactSystem::exclude_from_frequency(std::vector<char> nodes) {
  impl_->w2_skip = std::move(nodes);
  impl_->max_w2 = impl_->spring_w2();
}
const std::vector<InterfaceResult>& ContactSystem::results() const { return impl_->results; }

ContactSystem::Costs ContactSystem::costs() const { return impl_->cost; }
const std::vector<InitialPenetration>& ContactSystem::initial_penetrations() const {
  return impl_->initial;
}

std::string ContactSystem::sliding_summary() const {
  std::ostringstream o;
  for (const auto& r : impl_->results)
    if (r.sliding_nodes > 0)
      o << (o.tellp() > 0 ? "; " : "") << (r.kind == "contact" ? "contact " : "rigid wall ") << r.id
        << ": " << r.sliding_nodes << " of " << r.active_nodes
        << " nodes sliding at the friction limit";
  return o.str();
}

std::vector<SurfaceLoad> ContactSystem::surface_loads() const {
  const Impl& s = *impl_;
  std::vector<SurfaceLoad> out;
  for (std::size_t c = 0; c < s.model.contacts.size(); ++c) {
    for (int side = 0; side < 2; ++side) {
      SurfaceLoad L;
      L.interface_id = s.model.contacts[c].id;
      L.side = side == 0 ? "slave" : "master";
      L.surface = &s.surfaces[std::size_t(s.iface_surface[c][side])];
      out.push_back(std::move(L));
    }
  }
  auto local = [](const Surface& sf, int n) {
    auto it = std::lower_bound(sf.nodes.begin(), sf.nodes.end(), n);
    return it != sf.nodes.end() && *it == n ? static_cast<int>(it - sf.nodes.begin()) : -1;
  };
  for (auto& L : out) L.node_force.assign(3 * L.surface->nodes.size(), 0.0);
  for (const auto& p : s.passes) {
    if (p.interface < 0) continue;
    SurfaceLoad& Ls = out[2 * p.interface + (p.reverse ? 1 : 0)];
    SurfaceLoad& Lm = out[2 * p.interface + (p.reverse ? 0 : 1)];
    for (std::size_t i = 0; i < p.nodes.size(); ++i) {
      const Pair& q = p.pair[i];
      if (!q.active) continue;
      const Vec3 F = q.fn * q.n + q.ft;
      const int li = local(*Ls.surface, p.nodes[i]);
      for (int k = 0; k < 3; ++k) Ls.node_force[3 * li + k] += F[k];
      const auto& mn = s.surfaces[p.master_surface].segments[q.seg];
      for (int a = 0; a < 4; ++a) {
        if (q.w[a] == 0.0) continue;
        const int lm = local(*Lm.surface, mn[a]);
        for (int k = 0; k < 3; ++k) Lm.node_force[3 * lm + k] -= q.w[a] * F[k];
      }
    }
  }
  // pressure: the normal force over the reference tributary area (CT-8)
  for (auto& L : out) {
    const Surface& sf = *L.surface;
    const std::vector<Vec3>& an =
        s.ref_normals[static_cast<std::size_t>(L.surface - s.surfaces.data())];
    L.node_pressure.assign(sf.nodes.size(), 0.0);
    for (std::size_t i = 0; i < sf.nodes.size(); ++i) {
      const Vec3 F(L.node_force[3 * i], L.node_force[3 * i + 1], L.node_force[3 * i + 2]);
      if (F.norm() == 0.0) continue;
      // the normal force over the area facing it: the segments the force pushes in (CT-8)
      const Vec3 d = F.normalized();
      Vec3 nf = Vec3::Zero();
      for (int q = sf.adj_start[i]; q < sf.adj_start[i + 1]; ++q) {
        const Vec3& n = an[sf.adj[q]];
        if (-n.dot(d) > 0.5 * n.norm()) nf += n;
      }
      const double A = facing_area(sf, an, i, d);
      if (A > 0.0 && nf.norm() > 0.0) L.node_pressure[i] = -F.dot(nf.normalized()) / A;
    }
    L.segment_pressure.assign(sf.size(), 0.0);
    for (std::size_t k = 0; k < sf.size(); ++k) {
      const auto& seg = sf.segments[k];
      const int nv = Surface::is_triangle(seg) ? 3 : 4;
      for (int v = 0; v < nv; ++v) L.segment_pressure[k] += L.node_pressure[local(sf, seg[v])] / nv;
    }
  }
  return out;
}

std::vector<WallLoad> ContactSystem::wall_loads() const {
  const Impl& s = *impl_;
  std::vector<WallLoad> out(s.model.rigid_walls.size());
  for (std::size_t k = 0; k < out.size(); ++k) out[k].wall_id = s.model.rigid_walls[k].id;
  if (s.wall_surface < 0) return out;
  const Surface& ws = s.surfaces[std::size_t(s.wall_surface)];
  const std::vector<Vec3>& an = s.ref_normals[std::size_t(s.wall_surface)];
  for (const auto& p : s.passes) {
    if (p.wall < 0) continue;
    WallLoad& L = out[std::size_t(p.wall)];
    for (std::size_t i = 0; i < p.nodes.size(); ++i) {
      const Pair& q = p.pair[i];
      Vec3 F = Vec3::Zero(), n = Vec3::Zero();
      double fn = 0.0;
      if (q.active) {  // penalty
        F = q.fn * q.n + q.ft;
        n = q.n;
        fn = q.fn;
      } else if (i < p.kin_f.size() && p.kin_f[i].squaredNorm() > 0.0) {  // constraint
        F = p.kin_f[i];
        n = p.kin_n[i];
        fn = F.dot(n);
      } else {
        continue;
      }
      L.nodes.push_back(p.nodes[i]);
      for (int k = 0; k < 3; ++k) L.node_force.push_back(F[k]);
      // the normal force over the node's area that faces the wall (CT-8)
      const double A =
          p.wall_local[i] >= 0 ? facing_area(ws, an, std::size_t(p.wall_local[i]), n) : 0.0;
      L.node_pressure.push_back(A > 0.0 ? fn / A : 0.0);
    }
  }
  return out;
}

std::vector<InitialPenetration> push_out_initial_penetrations(Model& model) {
  std::vector<InitialPenetration> moved;
  for (const auto& ci : model.contacts) {
    if (ci.tiebreak || ci.initial != seatfe::InitialPenetration::PushOut) continue;
    const Surface slave =
        build_surface(model, ci.slave, "contact " + std::to_string(ci.id) + " slave");
    const Surface master =
        build_surface(model, ci.master, "contact " + std::to_string(ci.id) + " master");
    for (int dir = 0; dir < 2; ++dir) {
      const Surface& ss = dir == 0 ? slave : master;
      const Surface& ms = dir == 0 ? master : slave;
      std::vector<double> x(3 * model.num_nodes());
      for (std::size_t i = 0; i < model.num_nodes(); ++i)
        for (int k = 0; k < 3; ++k) x[3 * i + k] = model.coords[i][k];
      auto srch = make_embree_search(ms);
      srch->update(x.data());
      const double r = 0.5 * *std::max_element(ms.seg_size.begin(), ms.seg_size.end());
      const std::vector<Vec3> ns = node_normals(ss, x.data());
      for (std::size_t i = 0; i < ss.nodes.size(); ++i) {
        const int n = ss.nodes[i];
        const Vec3 p = model.coords[static_cast<std::size_t>(n)];
        SurfaceHit hit;
        if (!srch->closest(p, r, hit, n, &ns[i])) continue;
        const double g = (p - hit.point).dot(hit.normal);
        if (g >= -1e-9 * (1.0 + p.norm())) continue;
        if ((p - hit.point - g * hit.normal).norm() > std::abs(g)) continue;  // beside the edge
        model.coords[static_cast<std::size_t>(n)] = p - g * hit.normal;  // onto the surface (CT-9)
        moved.push_back({"contact " + std::to_string(ci.id) +
                             (dir == 0 ? " (slave on master)" : " (master on slave)"),
                         model.node_ids[static_cast<std::size_t>(n)], -g});
      }
    }
  }
  return moved;
}

}  // namespace seatfe::contact
