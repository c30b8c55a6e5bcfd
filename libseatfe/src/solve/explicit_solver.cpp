#include "seatfe/solve/explicit_solver.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <sstream>

#include "../element/batch_chunk.hpp"
#include "../element/foam_batch.hpp"
#include "../element/solid_batch.hpp"
#include "../element/solid_kernel.hpp"
#include "discretisation.hpp"
#include "seatfe/core/error.hpp"
#include "seatfe/element/cavity_load.hpp"
#include "seatfe/element/colouring.hpp"
#include "seatfe/element/pressure_load.hpp"
#include "seatfe/rigid/rigid_fit.hpp"

namespace seatfe::solve {

using detail::kFixed;
using detail::kFree;
using detail::kRigid;

struct ExplicitSolver::Impl {
  class Run;  // one run of the scheme (below)
  const Model& model;
  ExplicitOptions opt;
  detail::Discretisation disc;
  std::vector<element::SolidBlock>& blocks = disc.blocks;
  std::vector<double>& X = disc.X;
  std::vector<double>& mass = disc.mass;
  std::vector<int>& dof_kind = disc.dof_kind;  // kFree, kFixed, or index into model.motions
  std::map<Id, const Curve*>& curves = disc.curves;
  // curves set by feedback (EX-13): their callbacks and their current values
  std::vector<std::pair<Id, ExplicitSolver::CurveFeedback>> feedback;
  std::map<Id, double> fed;
  std::vector<std::vector<double>> hist, hist_new;
  // per foam block in the batch kernel, each element's principal frame: the Jacobi warm start
  // (foam_batch.hpp; not state, only where the iteration starts)
  std::vector<std::vector<double>> frames;
  // per block in a batch kernel (EL-13, EL-14), its gradients in batch order (solid_batch.hpp);
  // batched[k] says whether block k goes through one
  std::vector<element::detail::BlockLanes> lanes;
  std::vector<char> batched;
  // per block, coloured chunks of elements: race-free, deterministic assembly (colouring.hpp)
  std::vector<element::ChunkColouring> colours;
  std::vector<double> x, u, v, a, fint, fext, u_prev;
  std::vector<double> inv_mass;     // per dof, 0 on constrained and massless dofs
  std::vector<double> weight_mass;  // the physical nodal mass: what gravity acts on (EX-12)
  double added_mass = 0.0;
  double damping_factor = 1.0;  // sqrt(m / (m + added)) with damping_follows_added_mass (EX-12)
  std::size_t nn = disc.num_nodes();
  std::unique_ptr<contact::ContactSystem> contact;
  std::vector<double> fcontact;
  std::vector<double> v_rigid;  // rigid nodes: the body velocity at the node (RB-4)
  std::vector<std::array<int, 2>> body_of_node;  // rigid nodes: body index and its node k
  std::vector<Vec3> xc0, turned;  // bodies' first centres and prescribed turns (RB-7)
  std::vector<char> kinematic;    // bodies with a prescribed rotation
  std::vector<element::CavityLoad> cavities;
  element::PressureLoads pressures;  ///< *LOAD_SEGMENT_SET (loads.md, LD-1)
  bool in_dr = false;                ///< the running phase is dynamic relaxation
  double contact_wall_s = 0.0;       ///< time in contact evaluations, this run
  bool wall_constraint = false;      ///< rigid walls by the constraint method (CT-12)
  std::vector<double> gcav;
  // the membranes' largest omega^2 (EL-M6) and the estimates since it was evaluated (EX-3)
  mutable double membrane_w2 = -1.0;
  mutable int membrane_age = 0;

  Impl(const Model& m, ExplicitOptions o) : model(m), opt(o), disc(m) {
    for (const auto& b : blocks) {
      hist.emplace_back(b.size() * b.ngp, 0.0);
      colours.push_back(element::colour_chunks(b, nn));
      const auto* foam = std::get_if<material::FoamLaw>(&b.law);
      const auto* nh = std::get_if<material::NeoHookeanLaw>(&b.law);
      const bool foam_lanes = foam && element::detail::batch_applies(b, *foam);
      // batches start aligned: chunks are whole batches
      const bool batch = !b.rigid && colours.back().chunk % element::detail::kBatch == 0 &&
                         (foam_lanes || (nh && element::detail::batch_applies(b, *nh)));
      batched.push_back(batch);
      frames.push_back(batch && foam_lanes ? element::detail::initial_frames(b.size())
                                           : std::vector<double>{});
      lanes.push_back(batch ? element::detail::make_lanes(b) : element::detail::BlockLanes{});
    }
    hist_new = hist;
    u.assign(3 * nn, 0.0);
    v = a = fint = fext = u_prev = x = u;
    weight_mass = mass;
    // elements get their share of the step's frequency budget when contact may take the rest
    if (model.controls.dt2ms < 0.0)
      scale_masses(-model.controls.dt2ms / ((model.contacts.empty() && model.rigid_walls.empty())
                                                ? 1.0
                                                : std::sqrt(1.0 - kContactShare)));
    if (opt.damping_follows_added_mass && added_mass > 0.0) {
      double m0 = 0.0;
      for (double w : weight_mass) m0 += w;
      damping_factor = std::sqrt(m0 / (m0 + added_mass));
    }
    inv_mass.assign(3 * nn, 0.0);
    for (std::size_t d = 0; d < 3 * nn; ++d)
      if (dof_kind[d] == kFree) inv_mass[d] = 1.0 / mass[d / 3];
    v_rigid.assign(3 * nn, 0.0);
    for (const auto& cv : model.cavities) cavities.emplace_back(model, cv);
    pressures = element::PressureLoads(model);
    if (!cavities.empty() || !pressures.empty()) gcav.assign(3 * nn, 0.0);
    apply_initial_velocities();
    for (const auto& b : disc.bodies) xc0.push_back(b.xc);
    turned.assign(disc.bodies.size(), Vec3::Zero());
    kinematic.assign(disc.bodies.size(), 0);
    if (!model.contacts.empty() || !model.rigid_walls.empty()) {
      contact::ContactOptions co;
      co.scheme = contact::Scheme::Explicit;
      co.dt0 = model.controls.tssfac * stable_dt();  // the SOFT = 1 reference step (CT-4)
      if (model.controls.dt_init > 0.0) co.dt0 = std::min(co.dt0, model.controls.dt_init);
      contact = std::make_unique<contact::ContactSystem>(model, mass, co);
      fcontact.assign(3 * nn, 0.0);
      // rigid-body nodes: their springs load the body, bounded in stable_dt (CT-4, RB-10)
      std::vector<char> rigid_node(nn, 0);
      body_of_node.assign(nn, {-1, -1});
      for (std::size_t bi = 0; bi < disc.bodies.size(); ++bi)
        for (std::size_t k = 0; k < disc.bodies[bi].nodes.size(); ++k) {
          const auto n = static_cast<std::size_t>(disc.bodies[bi].nodes[k]);
          rigid_node[n] = 1;
          body_of_node[n] = {static_cast<int>(bi), static_cast<int>(k)};
        }
      contact->exclude_from_frequency(std::move(rigid_node));
      if (!model.rigid_walls.empty() && model.controls.contact_rwpnal >= 0.0) {
        // rigid walls by the constraint method on nodes whose dofs are free or fixed (CT-12)
        std::vector<char> ok(nn, 0);
        for (std::size_t n = 0; n < nn; ++n) {
          bool any = false, all = true;
          for (int k = 0; k < 3; ++k) {
            const int kind = dof_kind[3 * n + std::size_t(k)];
            any = any || kind == kFree;
            all = all && (kind == kFree || kind == kFixed);
          }
          ok[n] = any && all;
        }
        contact->set_wall_constraint(ok);
        wall_constraint = true;
      }
    }
  }

  /// *INITIAL_VELOCITY_GENERATION: v = v0 + omega n x (x - c) on the part's nodes; rigid bodies
  /// take their momentum from their nodes (rigid.md, RB-1).
  void apply_initial_velocities() {
    for (const auto& iv : model.initial_velocities) {
      const Vec3 n = iv.axis.normalized();
      for (const auto& eb : model.blocks) {
        if (eb.part_id != iv.part_id) continue;
        for (int nd : eb.connectivity) {
          const Vec3 vel = iv.v + iv.omega * n.cross(model.coords[nd] - iv.centre);
          for (int k = 0; k < 3; ++k) v[3 * nd + k] = vel[k];
        }
      }
    }
    std::vector<double> xr(3 * nn);
    for (std::size_t i = 0; i < 3 * nn; ++i) xr[i] = X[i] + u[i];
    for (auto& b : disc.bodies) rigid::set_from_node_velocities(b, xr, v, mass);
  }

  /// The rigid bodies' kick with the nodal out-of-balance forces (rigid.md, RB-4).
  void rigid_kick(double dtavg, double drf, double D, double t, double dt) {
    // joint loads on the bodies: the force at its nodes, the moment on the bodies (RB-5)
    std::vector<Vec3> jF(disc.bodies.size(), Vec3::Zero()), jM = jF;
    for (const auto& j : disc.joints) {
      auto& b1 = disc.bodies[j.body1];
      auto& b2 = disc.bodies[j.body2];
      const Vec3 x1(x[3 * j.n1], x[3 * j.n1 + 1], x[3 * j.n1 + 2]);
      const Vec3 x2(x[3 * j.n2], x[3 * j.n2 + 1], x[3 * j.n2 + 2]);
      Vec3 F2, M2;
      rigid::joint_load(j, b1, b2, x1, x2, F2, M2);
      jF[j.body2] += F2;
      jM[j.body2] += M2 + (x2 - b2.xc).cross(F2);
      jF[j.body1] -= F2;
      jM[j.body1] += -M2 - (x1 - b1.xc).cross(F2);
    }
    for (std::size_t bi = 0; bi < disc.bodies.size(); ++bi) {
      auto& b = disc.bodies[bi];
      Vec3 F = jF[bi], M = jM[bi];
      for (std::size_t k = 0; k < b.nodes.size(); ++k) {
        const auto n = static_cast<std::size_t>(b.nodes[k]);
        const Vec3 f(fext[3 * n] - fint[3 * n], fext[3 * n + 1] - fint[3 * n + 1],
                     fext[3 * n + 2] - fint[3 * n + 2]);
        F += f;
        M += (Vec3(x[3 * n], x[3 * n + 1], x[3 * n + 2]) - b.xc).cross(f);
      }
      // mass-proportional damping as for the nodes (EX-5)
      const double c1 = 1.0 - 0.5 * D * dtavg, c2 = 1.0 / (1.0 + 0.5 * D * dtavg);
      b.vc = (c1 * b.vc + dtavg * F / b.mass) * c2 * drf;
      b.L = (c1 * b.L + dtavg * M) * c2 * drf;
      for (int k = 0; k < 3; ++k)
        if (b.fix_translation[k]) b.vc[k] = 0.0;
      if (b.fix_rotation[0] || b.fix_rotation[1] || b.fix_rotation[2]) {
        Vec3 w = b.omega();
        for (int k = 0; k < 3; ++k)
          if (b.fix_rotation[k]) w[k] = 0.0;
        b.L = b.R * b.inertia.cwiseProduct(b.R.transpose() * w);  // L = R I R^T omega
      }
      // prescribed motions (RB-7): the centre's velocity and omega components follow the curves
      bool rot = false;
      Vec3 wp = b.omega();
      for (const auto& rm : model.rigid_motions) {
        if (rm.part_id != b.part_id) continue;
        const int k = rm.dof <= 3 ? rm.dof - 1 : rm.dof - 5;
        const double target = rm.vad == 0 ? rm.sf * curve(rm.curve_id, t + 0.5 * dt)
                                          : rm.sf * curve(rm.curve_id, t + dt);
        if (rm.dof <= 3) {
          b.vc[k] = rm.vad == 0 ? target : (target - (b.xc - xc0[bi])[k]) / dt;
        } else {
          wp[k] = rm.vad == 0 ? target : (target - turned[bi][k]) / dt;
          rot = true;
        }
      }
      if (rot) {
        b.L = b.R * b.inertia.cwiseProduct(b.R.transpose() * wp);
        kinematic[bi] = true;
        for (int k = 0; k < 3; ++k) turned[bi][k] += dt * wp[k];
      }
      const Vec3 w = b.omega();
      for (int n : b.nodes)  // v = vc + omega x (x - xc) at the half step (RB-4)
        for (int k = 0; k < 3; ++k) {
          const Vec3 xn(x[3 * n], x[3 * n + 1], x[3 * n + 2]);
          v_rigid[3 * static_cast<std::size_t>(n) + k] = (b.vc + w.cross(xn - b.xc))[k];
        }
    }
  }

  /// Elastic energy of the joints: sum of k d^2 / 2 and k_r theta^2 / 2 per axis (RB-5).
  double joint_energy() const {
    double e = 0.0;
    for (const auto& j : disc.joints)
      e += rigid::joint_energy(j, disc.bodies[j.body1], disc.bodies[j.body2],
                               Vec3(x[3 * j.n1], x[3 * j.n1 + 1], x[3 * j.n1 + 2]),
                               Vec3(x[3 * j.n2], x[3 * j.n2 + 1], x[3 * j.n2 + 2]));
    return e;
  }

  /// The rigid bodies' drift over dt; their nodes placed exactly, with secant velocities.
  void rigid_drift(double dt, std::vector<double>& v_new) {
    for (std::size_t bi = 0; bi < disc.bodies.size(); ++bi) {
      auto& b = disc.bodies[bi];
      b.xc += dt * b.vc;
      if (kinematic[bi] || b.fix_rotation[0] || b.fix_rotation[1] || b.fix_rotation[2]) {
        const Vec3 w = b.omega();  // constrained: a rotation about the fixed-direction omega
        if (w.norm() > 0.0)
          b.R = Eigen::AngleAxisd(dt * w.norm(), w.normalized()).toRotationMatrix() * b.R;
      } else {
        rigid::free_rotation(b, dt);  // (RB-3)
      }
      for (std::size_t k = 0; k < b.nodes.size(); ++k) {
        const auto n = static_cast<std::size_t>(b.nodes[k]);
        const Vec3 p = b.node_position(k);
        for (int c = 0; c < 3; ++c) {
          const std::size_t d = 3 * n + c;
          u[d] = p[c] - X[d];
          x[d] = p[c];
          v_new[d] = (u[d] - u_prev[d]) / dt;
        }
      }
    }
  }

  /// Contact and cavity forces at x (time t, step dt) taken off f_int: they resist like the
  /// elements. Cavity: f = p dV/dx (cavity.md, CV-3).
  void contact_forces(double t, double dt) {
    for (const auto& cv : cavities) {
      const double p = cv.pressure(cv.volume(x.data()));
      cv.volume_gradient(x.data(), gcav);
      for (std::size_t i = 0; i < fint.size(); ++i) fint[i] -= p * gcav[i];
    }
    for (std::size_t k = 0; k < pressures.size(); ++k) {  // follower pressure (LD-1)
      double p = pressures.scale(k);
      if (pressures.curve(k)) {  // the body loads' curve semantics in relaxation (EX-6)
        const Curve& c = *curves.at(pressures.curve(k));
        p *= in_dr ? (c.sidr >= 1 ? c(t) : c(0.0)) : (c.sidr == 1 ? c(0.0) : c(t));
      }
      std::fill(gcav.begin(), gcav.end(), 0.0);
      pressures.add_forces(k, p, x.data(), gcav.data());
      for (std::size_t i = 0; i < fint.size(); ++i) fint[i] -= gcav[i];
    }
    if (!contact) return;
    detail::ScopedTimer timer(contact_wall_s);
    contact->set_time(t, [&](Id id, double tt) { return curve(id, tt); });
    std::fill(fcontact.begin(), fcontact.end(), 0.0);
    contact->evaluate(x.data(), dt, fcontact);
    const long nd = static_cast<long>(fint.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < nd; ++i) fint[i] -= fcontact[i];
  }

  double curve(Id id, double t) const {
    if (id == 0) return 1.0;
    if (const auto f = fed.find(id); f != fed.end()) return f->second;
    return (*curves.at(id))(t);
  }

  /// Internal forces at x (= X + u, kept by the caller) into fint; returns false and names the
  /// element on inversion.
  bool internal_forces(const std::vector<double>& vel, bool with_history, std::string& err) {
    std::fill(fint.begin(), fint.end(), 0.0);
    for (std::size_t k = 0; k < blocks.size(); ++k) {
      const auto& b = blocks[k];
      if (b.rigid) continue;  // carried by its rigid body (rigid.md, RB-4)
      detail::FirstInversion bad;
      const double* hk = hist[k].data();
      double* hn = with_history ? hist_new[k].data() : nullptr;
      std::visit(
          [&](const auto& law) {
            using Law = std::decay_t<decltype(law)>;
            // one-point Neo-Hookean and foam: kBatch elements per call (EL-13, EL-14)
            const bool batch = batched[k];
            double* fr = frames[k].data();
            const auto& lane_data = lanes[k];
            element::detail::with_kernel<Law>(b, [&](auto kernel) {
              const std::size_t chunk = static_cast<std::size_t>(colours[k].chunk);
              for (const auto& col : colours[k].colours) {
                const long nc = static_cast<long>(col.size());
#pragma omp parallel for schedule(static)
                for (long q = 0; q < nc; ++q) {
                  const auto e0 = static_cast<std::size_t>(col[q]);
                  const std::size_t e1 = std::min(b.size(), e0 + chunk);
                  std::size_t e = e0;
                  if constexpr (std::is_same_v<Law, material::NeoHookeanLaw> ||
                                std::is_same_v<Law, material::FoamLaw>) {
                    if (batch) {  // kBatch elements per call, scattered (batch_chunk.hpp)
                      element::detail::ChunkResult r;
                      if constexpr (std::is_same_v<Law, material::NeoHookeanLaw>)
                        r = element::detail::nh_chunk(b, lane_data, law, e0, e1, x.data(), hk, hn,
                                                      fint.data());
                      else
                        r = element::detail::foam_chunk(b, lane_data, law, e0, e1, x.data(), hk, hn,
                                                        fr, fint.data());
                      if (r.bad >= 0) bad.record(r.bad, r.bad_J);
                      e = r.end;
                    }
                  }
                  for (; e < e1; ++e) {
                    double f[24];
                    const double J = kernel(b, law, e, X.data(), x.data(), vel.data(), hk, f, hn);
                    if (!(J > 0.0))
                      bad.record(static_cast<long>(e), J);
                    else
                      element::detail::scatter_forces(b, e, f, 1, fint.data());
                  }
                }
              }
            });
          },
          b.law);
      if (bad.found()) {
        err = detail::inverted_message(b, bad.element, bad.J);
        return false;
      }
      auto& np = disc.nodal_pressure[k];  // ELFORM 13: the nodal volumes' forces (EL-18)
      if (!np.empty()) {
        if (!np.update(x.data(), err)) return false;
        np.add_forces(fint.data());
      }
    }
    if (!disc.membranes.empty() && !disc.membranes.add_forces(x.data(), fint.data(), err))
      return false;  // a collapsed membrane (EL-M4)
    return true;
  }

  void update_x() {
    const long nd = static_cast<long>(3 * nn);
#pragma omp parallel for schedule(static)
    for (long i = 0; i < nd; ++i) x[i] = X[i] + u[i];
  }

  /// f_ext = -m a_base for body loads (explicit.md, EX-6). `dr` evaluates curves for DR.
  void external_forces(double t, bool dr) {
    std::fill(fext.begin(), fext.end(), 0.0);
    for (const auto& l : model.body_loads) {
      double s = l.sf;
      if (l.curve_id) {
        const Curve& c = *curves.at(l.curve_id);
        s *= dr ? (c.sidr >= 1 ? c(t) : c(0.0)) : (c.sidr == 1 ? c(0.0) : c(t));
      }
      const long n = static_cast<long>(nn);
#pragma omp parallel for schedule(static)
      for (long i = 0; i < n; ++i) fext[3 * i + l.direction] -= weight_mass[i] * s;
    }
    for (const auto& l : model.nodal_loads) {  // f = sf curve(t) (explicit.md, EX-6)
      double s = l.sf;
      if (l.curve_id) {
        const Curve& c = *curves.at(l.curve_id);
        s *= dr ? (c.sidr >= 1 ? c(t) : c(0.0)) : (c.sidr == 1 ? c(0.0) : c(t));
      }
      for (int n : l.nodes) fext[3 * static_cast<std::size_t>(n) + l.dof - 1] += s;
    }
  }

  /// Selective mass scaling (explicit.md, EX-12, after LS-DYNA's DT2MS < 0): an element whose
  /// stable step dt_e is below `target` gets its mass times (target / dt_e)^2, spread to its
  /// nodes as the lumped mass is; the added mass has inertia but no weight.
  void scale_masses(double target) {
    for (auto& b : blocks) {
      if (b.rigid) continue;
      b.mass_scale.assign(b.size(), 1.0);
      for (std::size_t e = 0; e < b.size(); ++e) {
        const double w2 = element::max_frequency_sq(b, e, X.data());
        const double dte = 2.0 / std::sqrt(w2);
        if (!(dte < target)) continue;
        const double f = (target / dte) * (target / dte);
        b.mass_scale[e] = f;
        const double dm = (f - 1.0) * b.density * b.volume[e] / b.npe;
        for (int q = 0; q < b.npe; ++q) mass[b.conn[e * b.npe + q]] += dm;
        added_mass += dm * b.npe;
      }
    }
    // the rigid bodies carry their nodes' added mass too, or a light bone under scaled flesh
    // would be the fastest part of the system; the joints keep their reference frames
    for (std::size_t bi = 0; bi < disc.bodies.size(); ++bi) {
      rigid::RigidBody& old = disc.bodies[bi];
      rigid::RigidBody nb = rigid::make_rigid_body(old.part_id, old.nodes, X, mass);
      nb.fix_translation = old.fix_translation;
      nb.fix_rotation = old.fix_rotation;
      for (auto& j : disc.joints) {
        if (j.body1 == static_cast<int>(bi)) j.R1_0 = nb.R;
        if (j.body2 == static_cast<int>(bi)) j.R2_0 = nb.R;
      }
      old = std::move(nb);
    }
  }

  /// The share of the squared frequency budget (2 / target)^2 left to the contact springs when
  /// mass scaling is on: elements are scaled to the rest (EX-12).
  static constexpr double kContactShare = 0.2;

  /// During the run (EX-12): an element whose step at the current configuration fell below
  /// `target` gets more mass, on its free nodes only (the rigid bodies keep theirs); so does a
  /// contact node whose springs' k / m exceed the contact share of the budget. The caller
  /// hands the new masses to the contact system.
  void rescale_masses(double target) {
    if (contact) {
      const double w2c = kContactShare * 4.0 / (target * target);
      for (const auto& [n, k] : contact->spring_rows()) {
        if (dof_kind[3 * std::size_t(n)] == kRigid || mass[n] <= 0.0 || k / mass[n] <= w2c)
          continue;
        const double dm = k / w2c - mass[n];
        mass[n] += dm;
        added_mass += dm;
        for (int q = 0; q < 3; ++q)
          if (dof_kind[3 * n + q] == kFree) inv_mass[3 * n + q] = 1.0 / mass[n];
      }
    }
    target /= std::sqrt(1.0 - kContactShare);  // the elements' share
    std::vector<double> xc(3 * nn);
    for (std::size_t i = 0; i < 3 * nn; ++i) xc[i] = X[i] + u[i];
    for (auto& b : blocks) {
      if (b.rigid || b.mass_scale.empty()) continue;
      for (std::size_t e = 0; e < b.size(); ++e) {
        const double w2 = element::max_frequency_sq(b, e, xc.data());  // includes the scale
        const double dte = 2.0 / std::sqrt(w2);
        if (!(dte < 0.98 * target)) continue;
        const double f_old = b.mass_scale[e], f = f_old * (target / dte) * (target / dte);
        b.mass_scale[e] = f;
        const double dm = (f - f_old) * b.density * b.volume[e] / b.npe;
        for (int q = 0; q < b.npe; ++q) {
          const int n = b.conn[e * b.npe + q];
          if (dof_kind[3 * n] == kRigid) continue;
          mass[n] += dm;
          added_mass += dm;
          for (int k = 0; k < 3; ++k)
            if (dof_kind[3 * n + k] == kFree) inv_mass[3 * n + k] = 1.0 / mass[n];
        }
      }
    }
  }

  double stable_dt() const {
    std::vector<double> xc(3 * nn);
    for (std::size_t i = 0; i < 3 * nn; ++i) xc[i] = X[i] + u[i];
    double dt = 1e300, dt_elements = 1e300;
    for (std::size_t k = 0; k < blocks.size(); ++k) {
      const auto& b = blocks[k];
      if (b.rigid) continue;
      const long ne = static_cast<long>(b.size());
      double bdt = 1e300;
      std::visit(
          [&](const auto& law) {
            double damp = 0.0;
            if constexpr (std::is_same_v<std::decay_t<decltype(law)>, material::FoamLaw>)
              damp = law.damp();
#pragma omp parallel for reduction(min : bdt) schedule(static)
            for (long e = 0; e < ne; ++e) {
              // foam lanes' elements: principal stretches from their frames (EL-14)
              const double* fr =
                  frames[k].empty()
                      ? nullptr
                      : &frames[k][static_cast<std::size_t>(e) * element::detail::kFrameSize];
              const double w2 =
                  element::max_frequency_sq(b, static_cast<std::size_t>(e), xc.data(), fr);
              // dt = 2 / omega_max, reduced for the foam's viscous term (EX-3, EX-4)
              bdt = std::min(bdt, 2.0 / std::sqrt(w2) / (1.0 + damp));
            }
          },
          b.law);
      dt_elements = std::min(dt_elements, bdt);
    }
    if (!disc.membranes.empty()) {  // membranes, with their own lumped masses (EL-M6)
      // evaluated at every tenth estimate while their step exceeds 1.5 times the solids', at
      // every one nearer (EX-3): their 9 x 9 tangents cost more than the solids' bound
      const bool near = membrane_w2 > 0.0 && 2.0 / std::sqrt(membrane_w2) < 1.5 * dt_elements;
      if (membrane_w2 < 0.0 || near || ++membrane_age >= 10) {
        membrane_w2 = disc.membranes.max_frequency_sq(xc.data());
        membrane_age = 0;
      }
      if (membrane_w2 > 0.0) dt_elements = std::min(dt_elements, 2.0 / std::sqrt(membrane_w2));
    }
    dt = std::min(dt, dt_elements);
    for (const auto& cv : cavities) {  // the fluid's rank-one stiffness (K / V) g g^T (CV-6)
      std::vector<double> g(3 * nn);
      cv.volume_gradient(xc.data(), g);
      double s = 0.0;
      for (std::size_t d = 0; d < g.size(); ++d)
        if (mass[d / 3] > 0.0) s += g[d] * g[d] / mass[d / 3];
      const double w2 = cv.bulk() / cv.volume(xc.data()) * s;
      if (w2 > 0.0) dt = std::min(dt, 2.0 / std::sqrt(w2));
    }
    double w2_joints = 0.0;
    for (const auto& j : disc.joints) {  // joint springs (RB-5)
      const Vec3 x1(X[3 * j.n1] + u[3 * j.n1], X[3 * j.n1 + 1] + u[3 * j.n1 + 1],
                    X[3 * j.n1 + 2] + u[3 * j.n1 + 2]);
      const Vec3 x2(X[3 * j.n2] + u[3 * j.n2], X[3 * j.n2 + 1] + u[3 * j.n2 + 1],
                    X[3 * j.n2 + 2] + u[3 * j.n2 + 2]);
      w2_joints = std::max(w2_joints, rigid::joint_frequency_sq(j, disc.bodies[j.body1],
                                                                disc.bodies[j.body2], x1, x2));
    }
    // penalty springs act on the same nodes as the elements: their bounds add (Gershgorin),
    // omega^2 <= omega_el^2 + omega_contact^2 (CT-4, EX-2)
    double w2c = contact ? contact->max_frequency_sq() : 0.0;
    if (contact && !disc.bodies.empty()) {
      // springs on a rigid body's nodes: lambda_max of its 6 x 6 block is at most
      // sum_n k_n (1/M + |r_n|^2 / I_min), r_n the node about the centre of mass (RB-10)
      std::vector<double> w2b(disc.bodies.size(), 0.0);
      for (const auto& [n, k] : contact->spring_rows()) {
        const auto [bi, kk] = body_of_node[std::size_t(n)];
        if (bi < 0) continue;
        const rigid::RigidBody& b = disc.bodies[std::size_t(bi)];
        const double imin = b.inertia.minCoeff();
        w2b[std::size_t(bi)] +=
            k * (1.0 / b.mass + (imin > 0.0 ? b.r[std::size_t(kk)].squaredNorm() / imin : 0.0));
      }
      for (double w : w2b) w2c = std::max(w2c, w);
    }
    if (w2c > 0.0) {
      const double w2e = dt_elements < 1e299 ? 4.0 / (dt_elements * dt_elements) : 0.0;
      dt = std::min(dt, 2.0 / std::sqrt(w2e + w2c));
    }
    // joints load the same bodies as the contact springs on their nodes: the bounds add (RB-5)
    if (w2_joints > 0.0) dt = std::min(dt, 2.0 / std::sqrt(w2_joints + w2c));
    return dt;
  }
};

ExplicitSolver::ExplicitSolver(const Model& model, ExplicitOptions options)
    : impl_(std::make_unique<Impl>(model, options)) {
  if (options.threads > 0) omp_set_num_threads(options.threads);
}
ExplicitSolver::~ExplicitSolver() = default;

double ExplicitSolver::stable_dt() const {
  impl_->membrane_w2 = -1.0;  // the caller's estimate evaluates every term
  return impl_->stable_dt();
}
double ExplicitSolver::added_mass() const { return impl_->added_mass; }
const std::vector<double>& ExplicitSolver::displacement() const { return impl_->u; }
const std::vector<double>& ExplicitSolver::velocity() const { return impl_->v; }
const std::vector<double>& ExplicitSolver::lumped_mass() const { return impl_->mass; }
const std::vector<element::SolidBlock>& ExplicitSolver::blocks() const { return impl_->blocks; }
const element::Membranes& ExplicitSolver::membranes() const { return impl_->disc.membranes; }
const std::vector<double>& ExplicitSolver::history(std::size_t k) const { return impl_->hist[k]; }
const std::vector<std::vector<double>>& ExplicitSolver::histories() const { return impl_->hist; }
const Model& ExplicitSolver::model() const { return impl_->model; }
const contact::ContactSystem* ExplicitSolver::contact() const { return impl_->contact.get(); }
void ExplicitSolver::start_from(const std::vector<double>& u) {
  Impl& s = *impl_;
  if (u.size() != s.u.size())
    throw InputError("", "explicit start state: " + std::to_string(u.size()) +
                             " displacements given, the model has " + std::to_string(s.u.size()));
  s.u = u;
  s.update_x();
  s.membrane_w2 = -1.0;  // the membranes' step of the new state (EX-3)
  std::fill(s.v.begin(), s.v.end(), 0.0);
  for (std::size_t bi = 0; bi < s.disc.bodies.size(); ++bi) {  // each body on the rigid motion
    rigid::RigidBody& b = s.disc.bodies[bi];                   // of its nodes (RB-11)
    const rigid::RigidFit fit = rigid::fit_rigid_motion(b.nodes, s.X, s.x);
    b.xc = fit.apply(s.xc0[bi]);
    b.R = fit.R * b.R;
    b.vc.setZero();
    b.L.setZero();
    for (std::size_t k = 0; k < b.nodes.size(); ++k) {
      const auto n = static_cast<std::size_t>(b.nodes[k]);
      const Vec3 p = b.node_position(k);
      for (int d = 0; d < 3; ++d) s.u[3 * n + d] = p[d] - s.X[3 * n + d];
    }
  }
  s.update_x();
  s.u_prev = s.u;
}

void ExplicitSolver::add_curve_feedback(Id curve, CurveFeedback value) {
  if (!impl_->curves.count(curve))
    throw std::invalid_argument("add_curve_feedback: the model has no curve " +
                                std::to_string(curve));
  impl_->feedback.emplace_back(curve, std::move(value));
}

const std::vector<rigid::RigidBody>& ExplicitSolver::rigid_bodies() const {
  return impl_->disc.bodies;
}

/// One run of the central-difference scheme (explicit.md EX-5..EX-13): dynamic relaxation and
/// the transient, each a loop of cycles; its members are the run's state across cycles.
class ExplicitSolver::Impl::Run {
 public:
  Run(ExplicitSolver& solver, ExplicitSolver::Impl& impl, Observer* obs);
  RunResult run();

 private:
  /// The values of one phase (dynamic relaxation or transient).
  struct Phase {
    std::string name;
    bool dr = false;
    double t_end = 0.0;
    double t = 0.0;
    long cyc = 0;
    double tss = 0.0;
    long last_rescale = -1000000;
    double dt = 0.0, dt_prev = 0.0;
    double next_out = 1e300;
    double ke_peak = 0.0, ke_window = 0.0, ratio = 1.0;
    double e_scale = 1e-300;  // largest energy so far: the balance's scale
    bool converged = false;
    bool first = true;
    double ej_prev = 0.0;
  };
  /// One cycle's step values.
  struct Step {
    double dt = 0.0, dtavg = 0.0, D = 0.0, tn = 0.0, c1 = 1.0, c2 = 1.0, drf = 1.0;
    double ke = 0.0, pdamp = 0.0;
    bool fuse = true;
  };

  double wall() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
  }
  bool phase(const std::string& name, bool dr, double t_end);
  bool start(Phase& p);
  double new_dt(Phase& p);
  bool ended(const Phase& p) const;
  bool cancelled(const Phase& p);
  bool cycle(Phase& p);
  void prescribed_values(const Phase& p, const Step& st);
  void velocities(const Phase& p, Step& st);
  void wall_constraints(const Phase& p, Step& st);
  void energies(Phase& p, const Step& st);
  void positions(const Step& st);
  bool forces(Phase& p, const Step& st);
  void works(Phase& p, const Step& st);
  void report(Phase& p);
  void end(Phase& p);
  void reactions(std::vector<double>& R) const;
  void accelerations();
  void collect_reactions();
  /// The internal forces at the current state, their wall time in the profile.
  bool timed_internal_forces(const std::vector<double>& v, bool with_history) {
    detail::ScopedTimer timer(res_.profile.elements_s);
    return s.internal_forces(v, with_history, err_);
  }

  ExplicitSolver& solver_;
  ExplicitSolver::Impl& s;
  const Model& m;
  const Controls& c;
  Observer* obs_;
  std::chrono::steady_clock::time_point wall0_ = std::chrono::steady_clock::now();
  RunResult res_;
  std::size_t ndof_;
  std::vector<double> fint_old_, fext_old_, react_, react_old_, v_new_, a_presc_;
  std::vector<long> supported_;  // the supported (fixed or prescribed) dofs (EX-7)
  bool fext_const_ = true;       // loads without a curve: f_ext^n = f_ext^{n+1}
  std::vector<double> pm_value_;
  std::vector<char> pm_alive_;
  Energies E_;
  double ke0_ = 0.0;
  contact::ContactSystem::Costs contact0_;  // the contact system's costs before this run
  double last_progress_ = -1e9;
  std::string err_;
};

ExplicitSolver::Impl::Run::Run(ExplicitSolver& solver, ExplicitSolver::Impl& impl, Observer* obs)
    : solver_(solver),
      s(impl),
      m(impl.model),
      c(impl.model.controls),
      obs_(obs),
      ndof_(3 * impl.nn),
      fint_old_(ndof_),
      fext_old_(ndof_),
      react_(ndof_, 0.0),
      react_old_(ndof_, 0.0),
      v_new_(ndof_, 0.0),
      a_presc_(ndof_, 0.0),
      pm_value_(impl.model.motions.size(), 0.0),
      pm_alive_(impl.model.motions.size(), 0) {
  s.contact_wall_s = 0.0;
  for (std::size_t d = 0; d < ndof_; ++d)
    if (s.dof_kind[d] != kFree && s.dof_kind[d] != kRigid)
      supported_.push_back(static_cast<long>(d));
  for (const auto& l : m.body_loads) fext_const_ = fext_const_ && l.curve_id == 0;
  for (const auto& l : m.nodal_loads) fext_const_ = fext_const_ && l.curve_id == 0;
  for (std::size_t d = 0; d < ndof_; ++d) ke0_ += 0.5 * s.mass[d / 3] * s.v[d] * s.v[d];
  if (s.contact) contact0_ = s.contact->costs();
}

/// Reactions at constrained dofs: R = f_int - f_ext + m a (explicit.md, EX-7).
void ExplicitSolver::Impl::Run::reactions(std::vector<double>& R) const {
  for (std::size_t d = 0; d < ndof_; ++d)
    R[d] = s.dof_kind[d] == kFree || s.dof_kind[d] == kRigid
               ? 0.0
               : s.fint[d] - s.fext[d] + s.mass[d / 3] * a_presc_[d];
}

void ExplicitSolver::Impl::Run::accelerations() {
  for (std::size_t d = 0; d < ndof_; ++d)
    s.a[d] = s.dof_kind[d] == kFree ? (s.fext[d] - s.fint[d]) / s.mass[d / 3] : 0.0;
}

void ExplicitSolver::Impl::Run::collect_reactions() {
  res_.reactions = detail::set_reactions(m, react_);
  if (s.contact) res_.contacts = s.contact->results();
}

RunResult ExplicitSolver::Impl::Run::run() {
  bool ok = true;
  if (c.dynamic_relaxation) ok = phase("dynamic relaxation", true, 0.0);
  if (ok && c.end_time > 0.0) {
    if (c.dynamic_relaxation) {  // transient starts from the relaxed state at rest
      E_ = Energies{};
      ke0_ = 0.0;
      std::fill(a_presc_.begin(), a_presc_.end(), 0.0);
    }
    ok = phase("transient", false, c.end_time);
  }
  if (!ok) {
    res_.ok = false;
    res_.error = err_;
    res_.energy = E_;
    collect_reactions();
  }
  res_.wall_s = wall();
  res_.contact_wall_s = s.contact_wall_s;
  res_.profile.contact_s = s.contact_wall_s;
  if (s.contact) {
    const contact::ContactSystem::Costs c1 = s.contact->costs();
    res_.profile.contact_refit_s = c1.refit_s - contact0_.refit_s;
    res_.profile.contact_assembly_s = c1.assembly_s - contact0_.assembly_s;
  }
  return res_;
}

/// One phase (dynamic relaxation or transient); false on a solver failure or a stop.
bool ExplicitSolver::Impl::Run::phase(const std::string& name, bool dr, double t_end) {
  Phase p;
  p.name = name;
  p.dr = dr;
  p.t_end = t_end;
  if (!start(p)) return false;
  while (!ended(p)) {
    if (cancelled(p)) return false;
    if (!cycle(p)) return false;
  }
  end(p);
  return true;
}

/// The phase's first step, forces and accelerations at t = 0.
bool ExplicitSolver::Impl::Run::start(Phase& p) {
  s.in_dr = p.dr;
  p.tss = p.dr && c.dr_tssfac > 0 ? c.dr_tssfac : c.tssfac;
  p.dt = new_dt(p);
  p.dt_prev = p.dt;
  p.next_out = c.output_interval > 0 ? c.output_interval : 1e300;
  p.e_scale = std::max(ke0_, 1e-300);
  s.external_forces(0.0, p.dr);
  s.update_x();
  if (!timed_internal_forces(s.v, false)) return false;
  s.contact_forces(0.0, p.dt);
  accelerations();
  reactions(react_);
  if (obs_ && !p.dr) obs_->output(StateView{p.t, p.cyc, &s.u, &s.v});
  p.ej_prev = s.joint_energy();
  return true;
}

/// The next step: the stable one times TSSFAC (DR's own where set), at most DT2MS's; mass
/// scaling during the run (EX-12) at most every 100 cycles, the pass costing about one element
/// force evaluation.
double ExplicitSolver::Impl::Run::new_dt(Phase& p) {
  detail::ScopedTimer timer(res_.profile.step_s);
  double stable = s.stable_dt();
  if (c.dt2ms < 0.0 && stable < 0.98 * -c.dt2ms && p.cyc - p.last_rescale >= 100) {
    s.rescale_masses(-c.dt2ms);
    if (s.contact) s.contact->set_masses(s.mass);
    p.last_rescale = p.cyc;
    stable = s.stable_dt();
  }
  double d = p.tss * stable;
  if (c.dt_init > 0.0 && !p.dr) d = std::min(d, c.dt_init);
  return d;
}

bool ExplicitSolver::Impl::Run::ended(const Phase& p) const {
  if (p.dr ? (p.converged || p.t >= c.dr_end_time) : p.t >= p.t_end * (1 - 1e-12)) return true;
  if (s.opt.max_cycles > 0 && res_.cycles + p.cyc >= s.opt.max_cycles) return true;
  return p.dr && s.opt.max_dr_cycles > 0 && p.cyc >= s.opt.max_dr_cycles;  // EX-8 bound
}

/// The caller's stop: the state of time t is complete and kept.
bool ExplicitSolver::Impl::Run::cancelled(const Phase& p) {
  if (!obs_ || !obs_->stop_requested()) return false;
  std::ostringstream o;
  o << "cancelled by the caller at time " << p.t << " (" << p.name << ", cycle " << p.cyc << ")";
  err_ = o.str();
  res_.cancelled = true;
  res_.time = p.t;
  res_.cycles += p.cyc;
  return true;
}

/// One cycle from t^n to t^{n+1}; false on a solver failure (the last good state kept).
bool ExplicitSolver::Impl::Run::cycle(Phase& p) {
  Step st;
  if (!p.dr && p.t + p.dt > p.t_end) p.dt = p.t_end - p.t;
  st.dt = p.dt;
  st.dtavg = p.first ? 0.5 * p.dt : 0.5 * (p.dt + p.dt_prev);
  st.D = p.dr ? 0.0
              : s.damping_factor *
                    (c.damping_curve ? c.damping * s.curve(c.damping_curve, p.t) : c.damping);
  st.tn = p.t + p.dt;
  prescribed_values(p, st);
  st.c1 = 1.0 - 0.5 * st.D * st.dtavg;
  st.c2 = 1.0 / (1.0 + 0.5 * st.D * st.dtavg);
  st.drf = p.dr ? c.dr_factor : 1.0;
  s.rigid_kick(st.dtavg, st.drf, st.D, p.t, p.dt);  // bodies first: their velocities enter the KE
  // without rigid walls to correct v^{n+1/2}, u^{n+1} and x^{n+1} follow in the same pass
  st.fuse = !s.wall_constraint;
  s.u_prev.swap(s.u);  // u_prev = u^n, kept as the last good state
  velocities(p, st);
  if (s.wall_constraint) wall_constraints(p, st);
  energies(p, st);
  positions(st);
  if (!forces(p, st)) return false;
  works(p, st);
  report(p);
  return true;
}

/// Prescribed values of this step, once per motion.
void ExplicitSolver::Impl::Run::prescribed_values(const Phase& p, const Step& st) {
  for (std::size_t q = 0; q < m.motions.size(); ++q) {
    const PrescribedMotion& pm = m.motions[q];
    pm_alive_[q] = st.tn >= pm.birth && st.tn <= pm.death;
    pm_value_[q] = pm.kind == PrescribedMotion::Kind::Displacement
                       ? pm.sf * s.curve(pm.curve_id, st.tn)
                   : pm.kind == PrescribedMotion::Kind::Velocity
                       ? pm.sf * s.curve(pm.curve_id, p.t + 0.5 * p.dt)
                       : pm.sf * s.curve(pm.curve_id, p.t);
  }
}

/// v^{n+1/2} of every dof (and u^{n+1}, x^{n+1} where no wall corrects it), the kinetic energy
/// at t^n and the damping power.
void ExplicitSolver::Impl::Run::velocities(const Phase& p, Step& st) {
  const long nd = static_cast<long>(ndof_);
  double ke = 0.0, pdamp = 0.0;
  const double* un = s.u_prev.data();
  const double dt = st.dt, dtavg = st.dtavg, c1 = st.c1, c2 = st.c2, drf = st.drf, D = st.D;
  const bool fuse = st.fuse, first = p.first;
#pragma omp parallel for schedule(static) reduction(+ : ke, pdamp)
  for (long d = 0; d < nd; ++d) {
    double vn = s.v[d];
    const int kind = s.dof_kind[d];
    const double md = s.mass[d / 3];
    if (kind == kFree) {
      // v^{n+1/2} = [(1 - D dt/2) v^{n-1/2} + dt a^n] / (1 + D dt/2) (EX-5); DR scaling (EX-8)
      vn = (c1 * vn + dtavg * s.a[d]) * c2 * drf;
    } else if (kind == kFixed) {
      vn = 0.0;
    } else if (kind == kRigid) {
      vn = s.v_rigid[d];  // the body's velocity at the node; exact secant set below (RB-4)
    } else {
      const auto q = static_cast<std::size_t>(kind);
      const PrescribedMotion::Kind pk = m.motions[q].kind;
      if (!pm_alive_[q])
        vn += dtavg * (s.fext[d] - s.fint[d]) / md;
      else if (pk == PrescribedMotion::Kind::Displacement)
        vn = (pm_value_[q] - un[d]) / dt;
      else if (pk == PrescribedMotion::Kind::Velocity)
        vn = pm_value_[q];
      else
        vn += dtavg * pm_value_[q];
      a_presc_[d] = (vn - s.v[d]) / dtavg;
    }
    v_new_[d] = vn;
    if (fuse) {  // u^{n+1} = u^n + dt v^{n+1/2} (EX-5)
      s.u[d] = un[d] + dt * vn;
      s.x[d] = s.X[d] + s.u[d];
    }
    // kinetic energy at t^n from the mean of the half-step velocities (EX-9)
    const double vv = first ? s.v[d] : 0.5 * (s.v[d] + vn);
    ke += 0.5 * md * vv * vv;
    if (kind != kRigid) pdamp += D * md * vn * vn;  // bodies are not damped
  }
  st.ke = ke;
  st.pdamp = pdamp;
}

/// Nodes the step would put behind a rigid wall (CT-12): a force f changes v^{n+1/2} by
/// dtavg c2 drf f / m (EX-5, EX-8), so the constraint's force is its velocity change over that
/// factor; the walls' work (EX-10) and the kinetic energy and damping power with the corrected
/// velocities.
void ExplicitSolver::Impl::Run::wall_constraints(const Phase& p, Step& st) {
  detail::ScopedTimer timer(s.contact_wall_s);
  s.contact->set_time(st.tn, [&](Id id, double tt) { return s.curve(id, tt); });
  const auto w =
      s.contact->constrain_walls(st.dt, p.first ? 0.0 : p.dt_prev, st.dtavg * st.c2 * st.drf,
                                 s.x.data(), s.v.data(), v_new_.data(), s.inv_mass);
  E_.external_work += w.work;
  if (!p.first) st.ke += w.kinetic_change;
  st.pdamp += st.D * w.mv2_change;
}

/// The kinetic energy and the energy balance at t^n (EX-11), dynamic relaxation's convergence
/// check (EX-8) and the bodies' damping power (EX-10).
void ExplicitSolver::Impl::Run::energies(Phase& p, const Step& st) {
  E_.kinetic = st.ke;
  if (p.dr) {
    E_.balance_error = std::numeric_limits<double>::quiet_NaN();  // not kept in DR
    p.ke_peak = std::max(p.ke_peak, st.ke);
    p.ke_window = std::max(p.ke_window, st.ke);
    if (p.cyc > 0 && p.cyc % std::max(1, c.dr_check_cycles) == 0 && p.ke_peak > 0.0) {
      // largest kinetic energy of the last NRCYCK cycles over its peak (EX-8): a check that
      // falls on a turning point of an oscillation cannot stop the relaxation early
      p.ratio = p.ke_window / p.ke_peak;
      if (p.ratio < c.dr_tolerance) p.converged = true;
      p.ke_window = 0.0;
    }
  } else {
    // balance at t^n: E_kin + E_int + E_damp - W_ext = E_kin(0) (EX-11)
    const double total = E_.kinetic + E_.internal + E_.damping - E_.external_work - ke0_;
    p.e_scale =
        std::max({p.e_scale, std::abs(E_.external_work), E_.kinetic, std::abs(E_.internal)});
    E_.balance_error = std::abs(total) / p.e_scale;
  }
}

/// u^{n+1} from the walls' corrected velocities where the velocity pass did not set it (EX-5),
/// and the bodies' drift.
void ExplicitSolver::Impl::Run::positions(const Step& st) {
  if (!st.fuse) {
    const long nd = static_cast<long>(ndof_);
    const double* un = s.u_prev.data();
    const double dt = st.dt;
#pragma omp parallel for schedule(static)
    for (long d = 0; d < nd; ++d) {
      s.u[d] = un[d] + dt * v_new_[d];
      s.x[d] = s.X[d] + s.u[d];
    }
  }
  s.rigid_drift(st.dt, v_new_);
}

/// The forces at t^{n+1}; false where an element failed (an inverted one), the state of t^n
/// restored and the error naming it and the time.
bool ExplicitSolver::Impl::Run::forces(Phase& p, const Step& st) {
  fint_old_.swap(s.fint);
  react_old_.swap(react_);
  if (!fext_const_) {
    fext_old_.swap(s.fext);
    s.external_forces(st.tn, p.dr);
  }
  if (!timed_internal_forces(v_new_, true)) {
    s.u.swap(s.u_prev);  // keep the last good state (v is still v^{n-1/2})
    s.fint.swap(fint_old_);
    s.update_x();
    std::ostringstream o;
    o << err_ << " at time " << st.tn << " (" << p.name << ", cycle " << p.cyc + 1 << ")";
    err_ = o.str();
    res_.time = p.t;
    res_.cycles += p.cyc;
    res_.dt = p.dt;
    return false;
  }
  s.contact_forces(st.tn, st.dt);
  if (s.contact) s.contact->commit(s.x.data());
  p.t = st.tn;
  ++p.cyc;
  for (std::size_t k = 0; k < s.blocks.size(); ++k) s.hist[k].swap(s.hist_new[k]);
  s.v.swap(v_new_);
  return true;
}

/// Accelerations, reactions (EX-7) and the work increments, trapezoid in time (EX-10).
void ExplicitSolver::Impl::Run::works(Phase& p, const Step& st) {
  const long nd = static_cast<long>(ndof_);
  double dEi = 0.0, dW = 0.0;
  const double* fo = fext_const_ ? s.fext.data() : fext_old_.data();
#pragma omp parallel for schedule(static) reduction(+ : dEi, dW)
  for (long d = 0; d < nd; ++d) {
    const double r = s.fext[d] - s.fint[d];
    s.a[d] = r * s.inv_mass[d];
    const double du = s.u[d] - s.u_prev[d];
    dEi += 0.5 * (fint_old_[d] + s.fint[d]) * du;
    dW += 0.5 * (fo[d] + s.fext[d]) * du;
  }
  for (long d : supported_) {  // the supports' reactions and their work
    react_[d] = s.mass[d / 3] * a_presc_[d] - (s.fext[d] - s.fint[d]);
    dW += 0.5 * (react_old_[d] + react_[d]) * (s.u[d] - s.u_prev[d]);
  }
  // joint springs store energy outside f_int (RB-5)
  const double ej = s.joint_energy();
  E_.internal += dEi + ej - p.ej_prev;
  p.ej_prev = ej;
  E_.external_work += dW;
  E_.damping += st.pdamp * st.dt;
  p.first = false;
  p.dt_prev = p.dt;
}

/// Curves set by feedback (EX-13), the next step, progress and output states.
void ExplicitSolver::Impl::Run::report(Phase& p) {
  {
    detail::ScopedTimer timer(res_.profile.report_s);
    for (const auto& [id, value] : s.feedback) s.fed[id] = value(p.t, solver_);
  }
  if (p.cyc % std::max(1, s.opt.dt_update_cycles) == 0) p.dt = new_dt(p);
  detail::ScopedTimer timer(res_.profile.report_s);
  if (obs_ && wall() - last_progress_ >= s.opt.progress_interval_s) {
    last_progress_ = wall();
    obs_->progress(Progress{p.name, p.t, p.dr ? c.dr_end_time : p.t_end, p.cyc, p.dt, E_, p.ratio});
  }
  if (obs_ && !p.dr && p.t >= p.next_out * (1 - 1e-12) && p.t < p.t_end * (1 - 1e-12)) {
    p.next_out += c.output_interval;
    obs_->output(StateView{p.t, p.cyc, &s.u, &s.v});
  }
}

/// The phase's end: dynamic relaxation leaves the model at rest; the result's time, cycles,
/// energies and reactions.
void ExplicitSolver::Impl::Run::end(Phase& p) {
  if (p.dr) {
    res_.dr_converged = p.converged;
    res_.dr_cycles = p.cyc;
    std::fill(s.v.begin(), s.v.end(), 0.0);
    if (obs_ && c.end_time <= 0.0) obs_->output(StateView{p.t, p.cyc, &s.u, &s.v});
  }
  res_.time = p.t;
  res_.cycles += p.cyc;
  res_.dt = p.dt;
  res_.energy = E_;
  collect_reactions();
  if (obs_) {
    obs_->progress(Progress{p.name, p.t, p.dr ? p.t : p.t_end, p.cyc, p.dt, E_, p.ratio});
    if (!p.dr) obs_->output(StateView{p.t, p.cyc, &s.u, &s.v});
  }
}

RunResult ExplicitSolver::run(Observer* obs) {
  Impl::Run r(*this, *impl_, obs);
  return r.run();
}

}  // namespace seatfe::solve
