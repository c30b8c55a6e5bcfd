#pragma once
// Private: the static problem of the quasi-static solver (docs/theory/quasi_static.md): its
// equation numbering with the rigid bodies' unknowns (QS-2, RB-6), loads and prescribed motions
// on the load path (QS-1), the residual and its tangent with the viscous regularisation (QS-6),
// the KINSOL callbacks (the residual, the Jacobian product and the preconditioner's set-up and
// solve with its refactorisation policy, QS-3) and the energy. The load path that drives it is
// in load_stepper.cpp.
#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <omp.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_spfgmr.h>
#include <unistd.h>

#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <utility>

#include "blas_threads.hpp"
#include "body_map_product.hpp"
#include "discretisation.hpp"
#include "float_supernodal_cholesky.hpp"
#include "kinsol_handles.hpp"
#include "preconditioner.hpp"
#include "seatfe/core/cross_matrix.hpp"
#include "seatfe/core/error.hpp"
#include "seatfe/element/cavity_load.hpp"
#include "seatfe/element/pressure_load.hpp"
#include "seatfe/rigid/rigid_fit.hpp"
#include "seatfe/rigid/so3.hpp"
#include "seatfe/solve/quasi_static_solver.hpp"
#include "smoothed_aggregation.hpp"
#include "supernodal_substitution.hpp"
#include "tangent_assembly.hpp"

namespace seatfe::solve {

struct QuasiStaticSolver::Impl {
  using SpMat = Eigen::SparseMatrix<double>;
  using Preconditioner = detail::Preconditioner;
  static constexpr int kFree = detail::kFree;
  class Stepper;  // the load path (load_stepper.cpp)

  const Model& model;
  QuasiStaticOptions opt;
  detail::Discretisation disc;
  std::vector<element::SolidBlock>& blocks = disc.blocks;
  std::vector<double>& X = disc.X;
  std::vector<double>& mass = disc.mass;
  std::vector<int>& dof_kind = disc.dof_kind;
  std::map<Id, const Curve*>& curves = disc.curves;
  std::vector<std::vector<double>> hist;
  std::vector<double> u, x, fint, fext;
  std::vector<int> eq;
  std::vector<int> free_dofs;
  int neq = 0;    // equations: the free dofs, then the rigid bodies' unconstrained dofs
  int nfree = 0;  // free deformable dofs (equations 0..nfree-1)
  // rigid bodies (rigid.md, RB-6): extended numbering of free and rigid-node dofs for the
  // element and contact tangents, and the map P from the equations to it
  std::vector<int> eq_ext;
  int next = 0;
  std::vector<std::array<int, 6>> body_eq;  // equation of each body dof, -1 when constrained
  std::vector<Vec3> xc0;                    // bodies' reference centres
  std::vector<Mat3> R_step;                 // bodies' orientation at the step start
  std::vector<Mat3> R0;                     // and at the start
  std::vector<Vec3> conv_xc;
  std::vector<Mat3> conv_R;
  std::vector<Vec3> joint_moment;  // per body, from the joints at the last residual
  /// per body, the moment's change with the arms turning, sum [f_i]x [r_i]x (RB-6), at the
  /// last tangent: its symmetric part is in the assembled tangent, its skew part in jtimes
  std::vector<Mat3> arm_stiffness;
  /// per body at the last tangent: T(phi), the map of the rotation unknowns' change to the
  /// turn of the body (R = exp(phi) R_step, d exp(phi) = [T dphi]x exp(phi), RB-6), and the
  /// regularisation's eta m J on phi itself
  std::vector<Mat3> rot_map, reg_rot;
  /// per joint at the last tangent: the rotation spring's non-symmetric rest (RB-6)
  struct JointRot {
    std::size_t b1, b2;
    Mat3 A_rest, M_cross;  // A minus its symmetric part; [m]x
  };
  std::vector<JointRot> joint_rot;
  // cavities (cavity.md): the loads, and their rank-one stiffness (K / V) g g^T kept apart from
  // the factorised tangent and added in the Jacobian products (CV-6)
  std::vector<element::CavityLoad> cavities;
  element::PressureLoads pressures;  ///< *LOAD_SEGMENT_SET (loads.md, LD-1)
  std::vector<double> fpress;        ///< their nodal forces at the last evaluation
  std::vector<double> gcav;
  std::vector<std::pair<double, Eigen::VectorXd>> cav_rank1;
  std::unique_ptr<detail::TangentAssembly> asmb;
  std::unique_ptr<contact::ContactSystem> contact;
  std::vector<double> fcontact;
  std::vector<contact::StiffnessEntry> kc_entries;
  std::vector<contact::StiffnessEntry> kc_rest;  // non-symmetric contact terms (CT-10)
  SpMat K_rest;                                  // their map to the equations, applied in J v only
  std::vector<element::MembraneEntry> mem_entries;
  SpMat K_total;  // element tangent plus contact stiffness (when there is contact)
  double t_contact = 0.0, dt_contact = 0.0;
  double t_load = 0.0;  ///< the pseudo-time of the current loads
  Preconditioner prec;
  Log log;                    // the running solve's diagnostics (its observer's)
  std::string linear_choice;  // why Automatic chose the solver (QS-3h)
  std::vector<StepReport> reports;
  // state of the current nonlinear solve
  double eta = 0.0;
  std::vector<double> u_reg;  // regularisation reference
  std::vector<Vec3> reg_xc;   // and the bodies' centres and rotations
  /// Regularisation weight of each rigid body over its mass: the mass its nodes would have as
  /// ordinary nodes of the model's mean nodal mass, so a heavy body on light foam is not held
  /// 1e5 times harder than the foam it rests on (QS-6).
  std::vector<double> body_reg_scale;
  std::vector<Vec3> reg_phi;
  std::vector<double> last_assembled;
  bool assembled = false;
  bool factor_valid = false;
  long its_at_setup = 0;
  long reuse_limit = 10;
  double fnorm_at_setup = -1.0;  // the residual's max-norm at the last psetup kept the factor
  /// the run's observer, told of every Newton iteration (its residual over the step's reference
  /// force) at the preconditioner setup KINSOL calls once per iteration
  Observer* live_observer = nullptr;
  double live_time = 0.0, live_fref = 1.0;
  long live_iterations = 0, live_step = 0;
  bool factored_in_step = false;  // the factor is of a tangent of this load step
  // the last converged state (all dofs) and its time; the unknowns at the step's start
  // (psetup's fallback, QS-3b)
  std::vector<double> u_conv, uf_step;
  double t_conv = 0.0;
  bool strong_shift_in_step = false;  // and one of this step's needed a shift >= 1e-2
  bool cost_based_reuse = false;      // the pseudo-transient continuation's refactoring rule
  std::string err;
  long linear_its = 0;
  /// Residual evaluations in the current KINSol call and their limit: KINSOL's line search
  /// was seen to evaluate the same point without end on a rigid plate pressed into foam from
  /// a zero gap; past the limit the call fails and the step is cut back (QS-7).
  long func_calls = 0, func_limit = 0;
  bool by_factor = false;  // no ENDTIM: the load factor is the pseudo-time
  double size = 1.0;       // diagonal of the model's bounding box, mm
  double t_end = 1.0;
  double t_start = 0.0;  // start_from: the load path begins here (QS-9)

  Impl(const Model& m, QuasiStaticOptions o)
      : model(m),
        opt(o),
        disc(m),
        prec(o.linear_solver, o.single_precision_substitution, o.float_factorisation) {
    const std::size_t nn = model.num_nodes();
    for (const auto& b : blocks) hist.emplace_back(b.size() * b.ngp, 0.0);
    for (const auto& pm : model.motions)
      if (pm.kind != PrescribedMotion::Kind::Displacement)
        throw InputError("", "prescribed motion on set " + std::to_string(pm.set_id) +
                                 ": the quasi-static solver takes displacements only (VAD = 2)");
    number_equations();
    for (const auto& cv : model.cavities) cavities.emplace_back(model, cv);
    pressures = element::PressureLoads(model);
    fpress.assign(3 * model.num_nodes(), 0.0);
    gcav.assign(3 * nn, 0.0);
    u.assign(3 * nn, 0.0);
    x = fint = fext = u;
    asmb = std::make_unique<detail::TangentAssembly>(blocks, disc.nodal_pressure, nn, eq_ext, next);
    choose_linear_solver();
    by_factor = model.controls.end_time <= 0.0;
    t_end = by_factor ? 1.0 : model.controls.end_time;
    Vec3 lo = model.coords.front(), hi = lo;
    for (const auto& c : model.coords) {
      lo = lo.cwiseMin(c);
      hi = hi.cwiseMax(c);
    }
    size = std::max(1e-9, (hi - lo).norm());
    if (!model.contacts.empty() || !model.rigid_walls.empty()) make_contact();
  }

  /// the unknowns: the free dofs, then each rigid body's free translations and rotations; the
  /// extended numbering adds the rigid nodes' dofs after the free ones (RB-6)
  void number_equations() {
    const std::size_t nn = model.num_nodes();
    eq.assign(3 * nn, -1);
    for (std::size_t d = 0; d < 3 * nn; ++d)
      if (dof_kind[d] == kFree) {
        eq[d] = neq++;
        free_dofs.push_back(static_cast<int>(d));
      }
    nfree = neq;
    eq_ext = eq;
    next = neq;
    for (std::size_t d = 0; d < 3 * nn; ++d)
      if (dof_kind[d] == detail::kRigid) eq_ext[d] = next++;
    for (auto& b : disc.bodies) body_equations(b);
    conv_xc = xc0;
    conv_R = R_step;
    joint_moment.assign(disc.bodies.size(), Vec3::Zero());
    arm_stiffness.assign(disc.bodies.size(), Mat3::Zero());
    rot_map.assign(disc.bodies.size(), Mat3::Identity());
    reg_rot.assign(disc.bodies.size(), Mat3::Zero());
  }

  /// a rigid body's unknowns: its translations and rotations neither fixed (CON1, CON2) nor
  /// prescribed (prescribed dofs are no unknowns, RB-7)
  void body_equations(const rigid::RigidBody& b) {
    std::array<int, 6> e{};
    std::array<bool, 6> presc{};  // prescribed dofs are no unknowns (RB-7)
    int nrot = 0;
    for (const auto& rm : model.rigid_motions)
      if (rm.part_id == b.part_id) {
        if (rm.vad != 2)
          throw InputError("", "prescribed rigid motion of part " + std::to_string(b.part_id) +
                                   ": the quasi-static solver takes displacements only (VAD 2)");
        presc[rm.dof <= 3 ? rm.dof - 1 : rm.dof - 2] = true;
        nrot += rm.dof >= 5;
      }
    if (nrot > 1 ||
        (nrot == 1 && !((presc[3] || b.fix_rotation[0]) && (presc[4] || b.fix_rotation[1]) &&
                        (presc[5] || b.fix_rotation[2]))))
      throw InputError("", "prescribed rigid motion of part " + std::to_string(b.part_id) +
                               ": the quasi-static solver takes a rotation about one axis with "
                               "the other two fixed (CON2)");
    for (int k = 0; k < 3; ++k) e[k] = b.fix_translation[k] || presc[k] ? -1 : neq++;
    for (int k = 0; k < 3; ++k) e[3 + k] = b.fix_rotation[k] || presc[3 + k] ? -1 : neq++;
    body_eq.push_back(e);
    xc0.push_back(b.xc);
    R_step.push_back(b.R);
    R0.push_back(b.R);
  }

  /// the direct or the multigrid solver by the factor's predicted cost (QS-3h); the
  /// multigrid's nodes and near null space
  void choose_linear_solver() {
    const std::size_t nn = model.num_nodes();
    // (the flops limit only without contact and rigid bodies: on the seated body the multigrid
    // path took 504 s against the direct one's 74 s at a tenth of that limit)
    const bool plain = model.contacts.empty() && model.rigid_walls.empty() && disc.bodies.empty();
    linear_choice = prec.choose(asmb->matrix(), opt.direct_flops_per_equation,
                                opt.direct_memory_fraction, plain);
    if (prec.kind() == LinearSolverKind::Iterative) {
      std::vector<int> node(neq, -1), comp(neq, 0);
      for (int k = 0; k < nfree; ++k) node[k] = free_dofs[k] / 3, comp[k] = free_dofs[k] % 3;
      for (const auto& e : body_eq)
        for (int c = 0; c < 6; ++c)
          if (e[c] >= 0) comp[e[c]] = c;
      std::vector<double> xyz(3 * nn);
      for (std::size_t i = 0; i < nn; ++i)
        for (int c = 0; c < 3; ++c) xyz[3 * i + c] = model.coords[i][c];
      prec.set_nodes(std::move(node), std::move(comp), std::move(xyz));
    }
  }

  /// the implicit contact system: smoothed normals, continuous across facet edges, for Newton
  /// (CT-2a)
  void make_contact() {
    const std::size_t nn = model.num_nodes();
    contact::ContactOptions co;
    co.scheme = contact::Scheme::Implicit;
    co.implicit_scale = opt.contact_penalty_scale;
    co.augment_deformable = opt.augment_deformable;
    co.smoothing = opt.contact_smoothing;
    co.smooth_normals = true;  // continuous across facet edges, for Newton (CT-2a)
    co.tangential_scale = opt.friction_stiffness_scale;
    contact = std::make_unique<contact::ContactSystem>(model, mass, co);
    fcontact.assign(3 * nn, 0.0);
  }

  bool extended() const {
    return contact || !disc.bodies.empty() || !cavities.empty() || !disc.membranes.empty() ||
           !pressures.empty();
  }
  const SpMat& tangent() const { return extended() ? K_total : asmb->matrix(); }

  /// Body b's displacement unknowns (translation of the centre, rotation since the step start).
  Vec3 body_part(const double* uf, std::size_t b, int off) const {
    Vec3 v = Vec3::Zero();
    for (int k = 0; k < 3; ++k)
      if (body_eq[b][off + k] >= 0) v[k] = uf[body_eq[b][off + k]];
    return v;
  }

  /// eta M a tenth of the mean diagonal stiffness per dof, when there is contact (QS-6).
  double eta0 = -1.0, eta_start = -1.0;
  double automatic_regularization() const {
    if (opt.regularization >= 0.0) return opt.regularization;
    if (!contact) return 0.0;
    if (nfree == 0) {  // rigid bodies only: the contact stiffness over a typical nodal mass
      double mt = 0.0;
      int nm = 0;
      for (double mi : mass)
        if (mi > 0.0) mt += mi, ++nm;
      return nm && mt > 0.0 ? 0.1 * contact->typical_stiffness() / (mt / nm) : 0.0;
    }
    const SpMat& K = asmb->matrix();
    double kd = 0.0, md = 0.0;
    for (int k = 0; k < nfree; ++k) {
      kd += K.coeff(k, k) / nfree;
      md += mass[free_dofs[k] / 3] / nfree;
    }
    return md > 0.0 ? 0.1 * kd / md : 0.0;
  }

  /// Curve value on the load path: with ENDTIM the transient semantics at pseudo-time t; without
  /// it, the load factor t times the end-of-relaxation value (QS-1).
  double load_value(Id id, double t) const {
    if (id == 0) return by_factor ? t : 1.0;
    const Curve& c = *curves.at(id);
    if (!by_factor) return c.sidr == 1 ? c(0.0) : c(t);
    const double end = c.sidr >= 1 ? c(c.sfa * (c.a.back() + c.offa)) : c(0.0);
    return t * end;
  }

  void external_forces(double t) {
    t_load = t;  // the follower pressures take the same load (LD-1)
    std::fill(fext.begin(), fext.end(), 0.0);
    for (const auto& l : model.body_loads) {
      const double a = l.sf * load_value(l.curve_id, t);  // f = -m a (explicit.md, EX-6)
      for (std::size_t i = 0; i < mass.size(); ++i) fext[3 * i + l.direction] -= mass[i] * a;
    }
    for (const auto& l : model.nodal_loads) {
      const double f = l.sf * load_value(l.curve_id, t);
      for (int n : l.nodes) fext[3 * static_cast<std::size_t>(n) + l.dof - 1] += f;
    }
  }

  void prescribed(double t) {
    for (std::size_t q = 0; q < model.motions.size(); ++q) {
      const auto& pm = model.motions[q];
      const bool alive = by_factor || (t >= pm.birth && t <= pm.death);
      if (!alive) continue;
      const double v = pm.sf * load_value(pm.curve_id, t);
      for (int n : pm.nodes) u[3 * static_cast<std::size_t>(n) + pm.dof - 1] = v;
    }
  }

  void set_free(const double* uf) {
    for (int k = 0; k < nfree; ++k) u[free_dofs[k]] = uf[k];
    // rigid bodies: x_c = x_c0 + u_c, R = exp(phi) R_step, nodes placed exactly (RB-6)
    for (std::size_t b = 0; b < disc.bodies.size(); ++b) {
      auto& body = disc.bodies[b];
      const Vec3 phi = body_part(uf, b, 3);
      body.xc = xc0[b] + body_part(uf, b, 0);
      body.R =
          phi.norm() > 0.0
              ? Mat3(Eigen::AngleAxisd(phi.norm(), phi.normalized()).toRotationMatrix() * R_step[b])
              : R_step[b];
      for (const auto& rm : model.rigid_motions) {  // prescribed on the load path (RB-7)
        if (rm.part_id != body.part_id) continue;
        const double v = rm.sf * load_value(rm.curve_id, t_contact);
        if (rm.dof <= 3) {
          body.xc[rm.dof - 1] = xc0[b][rm.dof - 1] + v;
        } else {
          const Vec3 axis = Vec3::Unit(rm.dof - 5);
          body.R = Eigen::AngleAxisd(v, axis).toRotationMatrix() * R0[b];
        }
      }
      for (std::size_t k = 0; k < body.nodes.size(); ++k) {
        const auto n = static_cast<std::size_t>(body.nodes[k]);
        const Vec3 p = body.node_position(k);
        for (int c = 0; c < 3; ++c) u[3 * n + c] = p[c] - X[3 * n + c];
      }
    }
    for (std::size_t d = 0; d < u.size(); ++d) x[d] = X[d] + u[d];
  }

  /// Step start: the bodies' unknowns from their converged state, rotations measured from it.
  void start_bodies(double* uf) {
    for (std::size_t b = 0; b < disc.bodies.size(); ++b) {
      R_step[b] = conv_R[b];
      disc.bodies[b].xc = conv_xc[b];
      disc.bodies[b].R = conv_R[b];
      for (int k = 0; k < 3; ++k) {
        if (body_eq[b][k] >= 0) uf[body_eq[b][k]] = conv_xc[b][k] - xc0[b][k];
        if (body_eq[b][3 + k] >= 0) uf[body_eq[b][3 + k]] = 0.0;
      }
    }
  }
  void set_body_reg_scale() {  // (QS-6)
    body_reg_scale.assign(disc.bodies.size(), 1.0);
    std::vector<char> in_body(mass.size(), 0);
    for (const auto& b : disc.bodies)
      for (int n : b.nodes) in_body[std::size_t(n)] = 1;
    double mt = 0.0;
    int nm = 0;
    for (std::size_t i = 0; i < mass.size(); ++i)
      if (!in_body[i] && mass[i] > 0.0) mt += mass[i], ++nm;
    if (nm == 0) return;
    for (std::size_t b = 0; b < disc.bodies.size(); ++b)
      if (disc.bodies[b].mass > 0.0)
        body_reg_scale[b] = double(disc.bodies[b].nodes.size()) * (mt / nm) / disc.bodies[b].mass;
  }
  void keep_body_centres() {
    reg_xc.resize(disc.bodies.size());
    reg_phi.resize(disc.bodies.size());
    for (std::size_t b = 0; b < disc.bodies.size(); ++b) {
      reg_xc[b] = disc.bodies[b].xc;
      reg_phi[b] = cur_phi(b);
    }
  }
  /// Rotation of body b since the step start, as a rotation vector.
  Vec3 cur_phi(std::size_t b) const {
    const Eigen::AngleAxisd aa(Mat3(disc.bodies[b].R * R_step[b].transpose()));
    return aa.angle() * aa.axis();
  }

  /// Joint loads as internal forces at their nodes and moments on the bodies (RB-5, RB-6).
  void joint_forces() {
    std::fill(joint_moment.begin(), joint_moment.end(), Vec3::Zero());
    for (const auto& j : disc.joints) {
      const Vec3 x1(x[3 * j.n1], x[3 * j.n1 + 1], x[3 * j.n1 + 2]);
      const Vec3 x2(x[3 * j.n2], x[3 * j.n2 + 1], x[3 * j.n2 + 2]);
      Vec3 F2, M2;
      rigid::joint_load(j, disc.bodies[j.body1], disc.bodies[j.body2], x1, x2, F2, M2);
      for (int k = 0; k < 3; ++k) {  // a load on the node is a negative internal force
        fint[3 * j.n2 + k] -= F2[k];
        fint[3 * j.n1 + k] += F2[k];
      }
      joint_moment[j.body2] += M2;
      joint_moment[j.body1] -= M2;
    }
  }

  /// The equations' map to the extended dofs as a sparse matrix, from its rows: identity on
  /// free dofs, x_i = x_c + R r_i linearised on rigid nodes, dx_i = du_c - [x_i - x_c]x dphi
  /// (RB-6).
  SpMat body_map(const std::vector<detail::BodyMapRow>& rows) const {
    std::vector<Eigen::Triplet<double>> t;
    for (int k = 0; k < nfree; ++k) t.emplace_back(k, k, 1.0);
    for (std::size_t r = 0; r < rows.size(); ++r)
      for (int k = 0; k < rows[r].count; ++k)
        t.emplace_back(nfree + int(r), rows[r].eq[std::size_t(k)], rows[r].coef[std::size_t(k)]);
    SpMat P(next, neq);
    P.setFromTriplets(t.begin(), t.end());
    return P;
  }

  /// P's rows for the rigid nodes' dofs, in their extended numbering from nfree on (RB-6),
  /// every rotation term kept so the pattern does not depend on values.
  std::vector<detail::BodyMapRow> body_map_rows() const {
    std::vector<detail::BodyMapRow> rows(std::size_t(next - nfree));
    for (std::size_t b = 0; b < disc.bodies.size(); ++b) {
      const auto& body = disc.bodies[b];
      for (int n : body.nodes) {
        const Mat3 rx = cross_matrix(Vec3(x[3 * n], x[3 * n + 1], x[3 * n + 2]) - body.xc);
        for (int i = 0; i < 3; ++i) {
          const int e = eq_ext[3 * std::size_t(n) + i];
          if (e < nfree) continue;  // not a rigid-node unknown (held by a constraint)
          detail::BodyMapRow& r = rows[std::size_t(e - nfree)];
          r.count = 0;
          if (body_eq[b][i] >= 0) r.eq[r.count] = body_eq[b][i], r.coef[r.count++] = 1.0;
          for (int k = 0; k < 3; ++k)
            if (k != i && body_eq[b][3 + k] >= 0)
              r.eq[r.count] = body_eq[b][3 + k], r.coef[r.count++] = -rx(i, k);
        }
      }
    }
    return rows;
  }

  /// Tangent stiffnesses of a joint's three translational (first = 0) or rotational (first =
  /// 3) axes at its current deformation: linear, or the slopes of its MAT_067 curves (RB-8).
  Vec3 joint_axis_stiffness(const rigid::Joint& j, int first) const {
    Vec3 d, theta;
    rigid::joint_deformation(j, disc.bodies[j.body1], disc.bodies[j.body2],
                             Vec3(x[3 * j.n1], x[3 * j.n1 + 1], x[3 * j.n1 + 2]),
                             Vec3(x[3 * j.n2], x[3 * j.n2 + 1], x[3 * j.n2 + 2]), d, theta);
    const Vec3& q = first == 0 ? d : theta;
    return Vec3(rigid::axis_stiffness(j, first, q[0]), rigid::axis_stiffness(j, first + 1, q[1]),
                rigid::axis_stiffness(j, first + 2, q[2]));
  }

  /// The costs so far, for tuning (the stats level): the factorisations (their symbolic
  /// analyses included), the preconditioner solves, the residual evaluations (their tangents
  /// and contact included).
  void print_costs() const {
    log(LogLevel::Stats,
        "factor %ld x %.3f s (%ld analyses, %.1f s; %ld entries moved to the diagonal; %ld "
        "shifted, %ld LDL^T, %ld given up for the step start's; %ld in float), solve %ld x %.4f s "
        "(%ld refinement sweeps), residual "
        "%ld x %.3f s (%ld with tangent, elements %.3f s each; contact %.1f s, the tangent's "
        "map to the equations %.1f s in all)",
        prec.n_factor, prec.t_factor / std::max(1L, prec.n_factor), prec.n_analyse, prec.t_analyse,
        prec.n_lumped, prec.n_shifted, prec.n_ldlt, prec.n_gave_up, prec.n_float, prec.n_solve,
        prec.t_solve / std::max(1L, prec.n_solve), prec.n_refine, n_res,
        t_res / std::max(1L, n_res), n_asm, t_asm / std::max(1L, n_asm), t_con, t_ktot);
  }

  /// The Newton part of RunProfile: the counts and times so far (QS-10).
  RunProfile profile() const {
    RunProfile r;
    r.residuals = n_res;
    r.tangents = n_asm;
    r.residual_s = t_res;
    r.tangent_s = t_asm;
    r.tangent_map_s = t_ktot;
    r.newton_contact_s = t_con;
    r.factorisations = prec.n_factor;
    r.factor_s = prec.t_factor;
    r.solves = prec.n_solve;
    r.solve_s = prec.t_solve;
    return r;
  }

  /// R = f_int - f_ext (+ eta M (u - u_reg)) on the free equations (QS-2).
  long n_asm = 0, n_res = 0;
  /// The residual KINSOL's last func() call computed, with its point, for the evaluation the
  /// caller repeats at the same point: the convergence check after KINSol returns, and
  /// KINSol's first call at the caller's start (whose residual the caller has); valid while no
  /// other residual has been evaluated and without the regularisation (its reference moves
  /// between calls)
  struct Cached {
    std::vector<double> u, R;
    long n_res = -1;
    bool usable(const double* uf, long n_now) const {
      return n_res == n_now && std::equal(u.begin(), u.end(), uf);
    }
  } cached;
  void keep_residual(const double* uf, const double* Rv) {
    if (eta != 0.0) {
      cached.n_res = -1;
      return;
    }
    cached.u.assign(uf, uf + neq);
    cached.R.assign(Rv, Rv + neq);
    cached.n_res = n_res;
  }
  double t_asm = 0, t_res = 0, t_con = 0, t_ktot = 0;
  /// the bodies' map at this configuration as a sparse matrix, built on first use from its
  /// rows (only the cavities' and the contact's rest products need one; RB-6, QS-3a)
  struct LazyMap {
    const Impl& p;
    const std::vector<detail::BodyMapRow>& rows;
    SpMat built;
    const SpMat& operator()() {
      if (built.rows() == 0) built = p.body_map(rows);
      return built;
    }
  };

  /// f_int of the elements, joints and membranes at x (EL-M4, EL-M5); their tangent entries
  /// beside the elements' matrix in kc_entries
  bool internal_forces(bool tangent) {
    const auto ta = std::chrono::steady_clock::now();
    const bool okk = asmb->evaluate(X.data(), x.data(), hist, fint, tangent, err);
    if (tangent) {
      ++n_asm;
      t_asm += std::chrono::duration<double>(std::chrono::steady_clock::now() - ta).count();
    }
    if (!okk) return false;
    joint_forces();
    kc_entries.clear();
    kc_rest.clear();
    if (disc.membranes.empty()) return true;
    if (!disc.membranes.add_forces(x.data(), fint.data(), err)) return false;
    if (tangent) {
      mem_entries.clear();
      disc.membranes.tangent(x.data(), mem_entries);
      for (const auto& e : mem_entries) kc_entries.push_back({e.row, e.col, e.value});
    }
    return true;
  }

  /// contact resists like the elements: f_int - f_contact (CT-10)
  void contact_forces(bool tangent) {
    contact->set_time(t_contact, [&](Id id, double tt) { return load_value(id, tt); });
    std::fill(fcontact.begin(), fcontact.end(), 0.0);
    detail::ScopedTimer ct(t_con);
    contact->evaluate(x.data(), dt_contact, fcontact, tangent ? &kc_entries : nullptr,
                      tangent ? &kc_rest : nullptr);
    for (std::size_t d = 0; d < fint.size(); ++d) fint[d] -= fcontact[d];
  }

  /// follower pressure at the step's load (LD-1..LD-3)
  void pressure_forces(bool tangent) {
    std::fill(fpress.begin(), fpress.end(), 0.0);
    if (tangent) mem_entries.clear();
    for (std::size_t k = 0; k < pressures.size(); ++k) {
      const double p = pressures.scale(k) * load_value(pressures.curve(k), t_load);
      pressures.add_forces(k, p, x.data(), fpress.data());
      if (tangent) pressures.stiffness(k, p, x.data(), mem_entries);
    }
    for (std::size_t d = 0; d < fint.size(); ++d) fint[d] -= fpress[d];
    if (tangent)
      for (const auto& e : mem_entries) kc_entries.push_back({e.row, e.col, e.value});
  }

  /// f_int - p dV/dx; K += (K/V) g g^T - p d2V/dx2, g through the bodies' map (CV-6, RB-6)
  void cavity_forces(bool tangent, LazyMap& P) {
    if (tangent) cav_rank1.clear();
    for (const auto& cv : cavities) {
      const double V = cv.volume(x.data()), p = cv.pressure(V);
      cv.volume_gradient(x.data(), gcav);
      for (std::size_t d = 0; d < fint.size(); ++d) fint[d] -= p * gcav[d];
      if (!tangent) continue;
      std::vector<element::CavityEntry> h;
      cv.volume_hessian(x.data(), -p, h);
      for (const auto& e : h) kc_entries.push_back({e.row, e.col, e.value});
      Eigen::VectorXd gr = Eigen::VectorXd::Zero(neq);
      for (int k = 0; k < nfree; ++k) gr[k] = gcav[free_dofs[k]];
      if (!disc.bodies.empty()) {
        Eigen::VectorXd ge = Eigen::VectorXd::Zero(next);
        for (std::size_t d = 0; d < gcav.size(); ++d)
          if (eq_ext[d] >= 0) ge[eq_ext[d]] = gcav[d];
        gr = P().transpose() * ge;
      }
      cav_rank1.emplace_back(cv.bulk() / V, gr);
    }
  }

  /// the free dofs' out-of-balance f_int - f_ext, with the regularisation eta m (u - u_reg)
  /// (QS-6)
  void free_residual(double* R) const {
    for (int k = 0; k < nfree; ++k) {
      const int d = free_dofs[k];
      R[k] = fint[d] - fext[d];
      if (eta > 0.0) R[k] += eta * mass[d / 3] * (u[d] - u_reg[d]);
    }
  }

  /// rigid bodies: the force and moment of their nodes' out-of-balance (RB-6), with the
  /// regularisation on the centre and the rotation (QS-6); the arms' stiffness kept for the
  /// tangent
  void body_residuals(const double* uf, double* R, bool tangent) {
    for (std::size_t b = 0; b < disc.bodies.size(); ++b) {
      const auto& body = disc.bodies[b];
      Vec3 F = Vec3::Zero(), M = -joint_moment[b];
      Mat3 G = Mat3::Zero();
      for (int n : body.nodes) {
        const Vec3 r(fint[3 * n] - fext[3 * n], fint[3 * n + 1] - fext[3 * n + 1],
                     fint[3 * n + 2] - fext[3 * n + 2]);
        const Vec3 arm = Vec3(x[3 * n], x[3 * n + 1], x[3 * n + 2]) - body.xc;
        F += r;
        M += arm.cross(r);
        // d(arm x f) = (dphi x arm) x f = [f]x [arm]x dphi: the arms turn with the body (RB-6)
        if (tangent) G += cross_matrix(r) * cross_matrix(arm);
      }
      // the regularisation's eta m J on the rotation (J = R I R^T, QS-6)
      const Mat3 J = body.R * body.inertia.asDiagonal() * body.R.transpose();
      const Vec3 Mreg = eta > 0.0 ? Vec3(eta * body_reg_scale[b] * (J * (cur_phi(b) - reg_phi[b])))
                                  : Vec3::Zero();
      if (tangent) {
        arm_stiffness[b] = G;
        rot_map[b] = rigid::exp_map_jacobian(body_part(uf, b, 3));
        reg_rot[b] = eta > 0.0 ? Mat3(eta * body_reg_scale[b] * J) : Mat3::Zero();
      }
      for (int k = 0; k < 3; ++k) {
        if (body_eq[b][k] >= 0)
          R[body_eq[b][k]] =
              F[k] +
              (eta > 0.0 ? eta * body_reg_scale[b] * body.mass * (body.xc - reg_xc[b])[k] : 0.0);
        if (body_eq[b][3 + k] >= 0) R[body_eq[b][3 + k]] = M[k] + Mreg[k];
      }
    }
  }

  /// a non-finite residual is a failed evaluation (QS-7)
  bool finite_residual(const double* R) {
    for (int k = 0; k < neq; ++k)
      if (!std::isfinite(R[k])) {
        err = "the residual is not finite (equation " + std::to_string(k) + ")";
        if (log.on(LogLevel::Debug)) {
          int nf = 0, nc = 0;
          for (double v : fint) nf += !std::isfinite(v);
          for (double v : fcontact) nc += !std::isfinite(v);
          log(LogLevel::Debug, "non-finite: fint %d fcontact %d", nf, nc);
        }
        return false;
      }
    return true;
  }

  /// the tangent on the equations: the entries beside the elements' matrix (contact, membranes,
  /// pressures, cavities, joint springs), through the bodies' map P^T K P with the bodies' own
  /// blocks (RB-6, QS-3a); the contact's non-symmetric rest kept apart (CT-10)
  /// the bodies' own tangent blocks: the joint rotation springs on the bodies' turns (their
  /// non-symmetric part kept in joint_rot for J v), the arms' symmetric part and the
  /// regularisation (RB-6, QS-6)
  std::vector<Eigen::Triplet<double>> body_blocks() {
    std::vector<Eigen::Triplet<double>> tb;
    joint_rot.clear();
    for (const auto& j : disc.joints) {  // joint rotation springs on the bodies' turns
      // m = Q1 k theta on body 2 (minus on body 1), theta = log(Q1^T Q2): dm/dw2 = A,
      // dm/dw1 = -A - [m]x with A = Q1 K T(theta)^-1 Q1^T (RB-6); the symmetric part of A
      // is assembled, the rest is applied in J v
      const auto& b1 = disc.bodies[j.body1];
      const auto& b2 = disc.bodies[j.body2];
      const Mat3 Q1 = b1.R * j.R1_0.transpose(), Q2 = b2.R * j.R2_0.transpose();
      const Eigen::AngleAxisd aa(Mat3(Q1.transpose() * Q2));
      const Vec3 th = aa.angle() * aa.axis();
      Vec3 ml;
      for (int k = 0; k < 3; ++k) ml[k] = rigid::axis_force(j, 3 + k, th[k]);
      const Mat3 A = Q1 * joint_axis_stiffness(j, 3).asDiagonal() *
                     rigid::exp_map_jacobian(th).inverse() * Q1.transpose();
      const Mat3 As = 0.5 * (A + A.transpose());
      joint_rot.push_back(
          {std::size_t(j.body1), std::size_t(j.body2), A - As, cross_matrix(Q1 * ml)});
      for (int a = 0; a < 2; ++a)
        for (int bb = 0; bb < 2; ++bb)
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) {
              const int ea = body_eq[a == 0 ? j.body1 : j.body2][3 + r];
              const int eb = body_eq[bb == 0 ? j.body1 : j.body2][3 + c];
              if (ea >= 0 && eb >= 0) tb.emplace_back(ea, eb, (a == bb ? 1.0 : -1.0) * As(r, c));
            }
    }
    for (std::size_t b = 0; b < disc.bodies.size(); ++b) {
      // rotations: the arms' symmetric part (RB-6) and the regularisation (QS-6)
      const Mat3 Kr = 0.5 * (arm_stiffness[b] + arm_stiffness[b].transpose()) + reg_rot[b];
      for (int k = 0; k < 3; ++k) {
        if (eta > 0.0 && body_eq[b][k] >= 0)
          tb.emplace_back(body_eq[b][k], body_eq[b][k],
                          eta * body_reg_scale[b] * disc.bodies[b].mass);
        for (int c = 0; c < 3; ++c)
          if (body_eq[b][3 + k] >= 0 && body_eq[b][3 + c] >= 0)
            tb.emplace_back(body_eq[b][3 + k], body_eq[b][3 + c], Kr(k, c));
      }
    }
    return tb;
  }

  void extended_tangent(const std::vector<detail::BodyMapRow>& map_rows, LazyMap& P) {
    detail::ScopedTimer tk(t_ktot);
    std::vector<Eigen::Triplet<double>> trip;
    trip.reserve(kc_entries.size());
    for (const auto& e : kc_entries)
      if (eq_ext[e.row] >= 0 && eq_ext[e.col] >= 0)
        trip.emplace_back(eq_ext[e.row], eq_ext[e.col], e.value);
    for (const auto& j : disc.joints) {  // joint translation springs on their nodes (RB-6)
      const Mat3 Q1 = disc.bodies[j.body1].R * j.R1_0.transpose();
      const Mat3 Kt = Q1 * joint_axis_stiffness(j, 0).asDiagonal() * Q1.transpose();
      for (int a = 0; a < 2; ++a)
        for (int b2 = 0; b2 < 2; ++b2)
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) {
              const int na = a == 0 ? j.n1 : j.n2, nb = b2 == 0 ? j.n1 : j.n2;
              const double sgn = a == b2 ? 1.0 : -1.0;
              trip.emplace_back(eq_ext[3 * na + r], eq_ext[3 * nb + c], sgn * Kt(r, c));
            }
    }
    SpMat Kc(next, next);
    Kc.setFromTriplets(trip.begin(), trip.end());
    K_rest = SpMat();
    if (!kc_rest.empty()) {  // the contact's non-symmetric rest, on the equations (CT-10, RB-6)
      std::vector<Eigen::Triplet<double>> tr;
      for (const auto& e : kc_rest)
        if (eq_ext[e.row] >= 0 && eq_ext[e.col] >= 0)
          tr.emplace_back(eq_ext[e.row], eq_ext[e.col], e.value);
      SpMat Kr(next, next);
      Kr.setFromTriplets(tr.begin(), tr.end());
      K_rest = disc.bodies.empty() ? Kr : SpMat(P().transpose() * Kr * P());
    }
    if (disc.bodies.empty()) {
      K_total = asmb->matrix() + Kc;
    } else {
      const std::vector<Eigen::Triplet<double>> tb = body_blocks();
      // P^T (K_elements + K_contact) P + K_bodies in one pass (QS-3a)
      K_total = detail::body_map_product(asmb->matrix(), Kc, nfree, neq, map_rows, tb);
    }
  }

  /// R(u) on the equations, and the tangent when asked; false with err when an evaluation fails
  bool residual(const double* uf, double* R, bool tangent) {
    ++n_res;
    detail::ScopedTimer whole(t_res);
    set_free(uf);
    if (!internal_forces(tangent)) return false;
    if (contact) contact_forces(tangent);
    if (!pressures.empty()) pressure_forces(tangent);
    // the bodies' map at this configuration, for the tangent (RB-6, QS-3a)
    const std::vector<detail::BodyMapRow> map_rows =
        tangent && !disc.bodies.empty() ? body_map_rows() : std::vector<detail::BodyMapRow>();
    LazyMap P{*this, map_rows, SpMat()};
    cavity_forces(tangent, P);
    free_residual(R);
    body_residuals(uf, R, tangent);
    if (!finite_residual(R)) return false;
    if (tangent && eta > 0.0) {
      SpMat& K = asmb->matrix();
      for (int k = 0; k < nfree; ++k) K.coeffRef(k, k) += eta * mass[free_dofs[k] / 3];
    }
    if (tangent && extended()) extended_tangent(map_rows, P);
    if (tangent) {
      last_assembled.assign(uf, uf + neq);
      assembled = true;
    }
    return true;
  }

  void ensure_tangent(const double* uf) {
    if (assembled && std::equal(uf, uf + neq, last_assembled.begin())) return;
    std::vector<double> R(neq);
    residual(uf, R.data(), true);
  }

  // ---- KINSOL callbacks ----
  static int func(N_Vector uu, N_Vector fval, void* data) {
    auto* s = static_cast<Impl*>(data);
    if (s->func_limit > 0 && ++s->func_calls > s->func_limit) {
      s->err = "the line search did not end (" + std::to_string(s->func_limit) +
               " residual evaluations)";
      return -1;  // unrecoverable: KINSol returns and the step is cut back
    }
    const double* uf = N_VGetArrayPointer(uu);
    double* R = N_VGetArrayPointer(fval);
    if (s->eta == 0.0 && s->cached.usable(uf, s->n_res)) {  // the same point again
      std::copy(s->cached.R.begin(), s->cached.R.end(), R);
      return 0;
    }
    if (!s->residual(uf, R, false)) return 1;
    s->keep_residual(uf, R);
    return 0;
  }
  static int jtimes(N_Vector v, N_Vector Jv, N_Vector uu, sunbooleantype* new_uu, void* data) {
    auto* s = static_cast<Impl*>(data);
    s->ensure_tangent(N_VGetArrayPointer(uu));
    *new_uu = SUNFALSE;
    Eigen::Map<const Eigen::VectorXd> vv(N_VGetArrayPointer(v), s->neq);
    Eigen::Map<Eigen::VectorXd> out(N_VGetArrayPointer(Jv), s->neq);
    s->apply_tangent(vv, out);
    ++s->linear_its;
    return 0;
  }
  /// J v: the assembled symmetric tangent (QS-3), the cavities' rank-one terms (CV-6), and for
  /// the bodies the arms' skew part and the rotation unknowns' map T(phi) (RB-6).
  template <class In, class Out>
  void apply_tangent(const In& v, Out& out) const {
    auto rot = [&](const auto& vec, std::size_t b) {  // body b's rotation entries of vec
      Vec3 p = Vec3::Zero();
      for (int c = 0; c < 3; ++c)
        if (body_eq[b][3 + c] >= 0) p[c] = vec[body_eq[b][3 + c]];
      return p;
    };
    auto add = [&](auto& vec, std::size_t b, const Vec3& f) {
      for (int r = 0; r < 3; ++r)
        if (body_eq[b][3 + r] >= 0) vec[body_eq[b][3 + r]] += f[r];
    };
    Eigen::VectorXd w = v;  // the bodies' turns: T(phi) dphi
    for (std::size_t b = 0; b < rot_map.size(); ++b) {
      const Vec3 q = rot_map[b] * rot(v, b);
      for (int c = 0; c < 3; ++c)
        if (body_eq[b][3 + c] >= 0) w[body_eq[b][3 + c]] = q[c];
    }
    if (extended()) {
      out = tangent().selfadjointView<Eigen::Lower>() * w;
    } else {
      // the elements' tangent alone is stored whole and exactly symmetric (the element matrices
      // mirrored, EL-9): row j is column j, and each entry of the product a gather, in parallel
      const SpMat& K = tangent();
      const int* po = K.outerIndexPtr();
      const int* pi = K.innerIndexPtr();
      const double* pv = K.valuePtr();
      const long n = K.outerSize();
#pragma omp parallel for schedule(static)
      for (long j = 0; j < n; ++j) {
        double sum = 0.0;
        for (int q = po[j]; q < po[j + 1]; ++q) sum += pv[q] * w[pi[q]];
        out[j] = sum;
      }
    }
    if (K_rest.nonZeros() > 0) out += K_rest * w;  // sliding friction's rest (CT-10)
    for (const auto& [c, g] : cav_rank1) out += c * g.dot(w) * g;
    for (std::size_t b = 0; b < arm_stiffness.size(); ++b) {
      // skew part of the arms' term on the turn; the regularisation acts on phi, not the turn
      const Mat3 Gk = 0.5 * (arm_stiffness[b] - arm_stiffness[b].transpose());
      add(out, b, Gk * rot(w, b) + reg_rot[b] * (rot(v, b) - rot(w, b)));
    }
    for (const auto& jr : joint_rot) {  // dm = A_rest (w2 - w1) - [m]x w1 on body 2, minus on 1
      const Vec3 dm = jr.A_rest * (rot(w, jr.b2) - rot(w, jr.b1)) - jr.M_cross * rot(w, jr.b1);
      add(out, jr.b2, dm);
      add(out, jr.b1, -dm);
    }
  }

  /// J v against the central difference of the residual at uf0 (QuasiStaticSolver::
  /// check_tangent; check_tangent_each_iteration logs it at every Newton iteration).
  TangentCheck fd_check(const double* uf0, double h = 1e-6) {
    std::vector<double> u0(uf0, uf0 + neq), up(u0), um(u0), Rp(neq), Rm(neq), Rz(neq);
    residual(u0.data(), Rz.data(), true);
    Eigen::VectorXd v = Eigen::VectorXd::Random(neq), Kv(neq);
    apply_tangent(v, Kv);
    for (int k = 0; k < neq; ++k) up[k] += h * v[k], um[k] -= h * v[k];
    residual(up.data(), Rp.data(), false);
    residual(um.data(), Rm.data(), false);
    residual(u0.data(), Rz.data(), false);  // the state back at u0 (its tangent is kept)
    std::vector<int> kind(neq, 0);
    for (std::size_t b = 0; b < body_eq.size(); ++b)
      for (int c = 0; c < 6; ++c)
        if (body_eq[b][c] >= 0) kind[body_eq[b][c]] = c < 3 ? 1 : 2;
    double e[3] = {0, 0, 0}, n[3] = {0, 0, 0};
    int worst = -1;  // the free equation with the largest error
    for (int k = 0; k < neq; ++k) {
      const double fd = (Rp[k] - Rm[k]) / (2 * h);
      if (kind[k] == 0 && std::abs(fd - Kv[k]) > e[0]) worst = k;
      e[kind[k]] = std::max(e[kind[k]], std::abs(fd - Kv[k]));
      n[kind[k]] = std::max(n[kind[k]], std::abs(fd));
    }
    TangentCheck c{e[0], n[0], e[1], n[1], e[2], n[2]};
    if (worst >= 0) {
      const int d = free_dofs[worst];
      c.worst_node = model.node_ids[d / 3];
      c.worst_dof = d % 3;
    }
    return c;
  }
  static int psetup(N_Vector uu, N_Vector, N_Vector fval, N_Vector, void* data) {
    auto* s = static_cast<Impl*>(data);
    if (s->live_observer)  // one Newton iteration: its residual (QS-5), for live status
      s->live_observer->progress(Progress{"quasi-static", s->live_time, s->t_end, s->live_step, 0.0,
                                          Energies{}, N_VMaxNorm(fval) / s->live_fref,
                                          ++s->live_iterations});
    if (s->opt.check_tangent_each_iteration) {
      const TangentCheck c = s->fd_check(N_VGetArrayPointer(uu));
      s->log(LogLevel::Info,
             "tangent check: free %g / %g (worst at node %lld dof %d), body force %g / %g, "
             "moment %g / %g",
             c.free_error, c.free_scale, static_cast<long long>(c.worst_node), c.worst_dof,
             c.force_error, c.force_scale, c.moment_error, c.moment_scale);
    }
    // Reuse the factorisation while GMRES on the exact tangent needs few iterations with it;
    // refactor when the last Newton step needed more (QS-3)
    const long its = s->linear_its - s->its_at_setup;
    s->its_at_setup = s->linear_its;
    // in the pseudo-transient continuation eta changes every step and the factor ages fast:
    // refactor once the last Newton step's preconditioner solves cost half a factorisation,
    // by CHOLMOD's operation counts (so the path does not depend on the machine's load) with
    // the substitutions at a third of the factorisation's flop rate, and a factorisation at
    // most 60 substitutions: the dense kernels run faster on larger factors, the memory-bound
    // substitutions do not (measured with this project's substitutions, float values on two
    // threads: full body 62 solves per factorisation against 237 by flops, peer block 77 against
    // 190; with CHOLMOD's solves 20 and 17, the cap 20; QS-6a)
    const double per_factor = std::min(s->prec.solves_per_factor() / 3.0, 60.0);
    if (s->cost_based_reuse && s->factor_valid && per_factor > 0.0) {
      if (double(its) < 0.5 * per_factor) return 0;
    } else if (s->factor_valid && (its <= s->reuse_limit || s->strong_shift_in_step)) {
      // (not refactored for GMRES's count once a factorisation of this step needed a shift of
      // 1e-2 or more: an iterate's tangent with a strongly indefinite local part, QS-3b; the
      // next would need it too and precondition no better; 48 x 48 x 24, ninth step: a
      // shifted refactorisation at every Newton iteration)
      // and while Newton's iterations make progress with it: one that did not halve the
      // residual refactors at its iterate (on the peer block's finer meshes past 35 %
      // compression, where the tangent is indefinite, a factor several steps old left Newton
      // stalled at 3e-6 for 25 iterations; QS-4a), once per step: near the shear mode's onset
      // Newton's own convergence is slow, whatever the factor, and refactoring at every
      // iterate cost the 48 x 48 x 24 mesh a factorisation (25-45 s) per Newton iteration
      const double fn = N_VMaxNorm(fval);
      const double last = s->fnorm_at_setup;
      s->fnorm_at_setup = fn;
      if (last < 0.0 || fn <= 0.5 * last || s->factored_in_step) return 0;
    }
    s->log(LogLevel::Debug,
           "psetup: refactor after %ld GMRES iterations (factor valid %d, of this step %d, "
           "strongly shifted %d)",
           its, int(s->factor_valid), int(s->factored_in_step), int(s->strong_shift_in_step));
    s->fnorm_at_setup = -1.0;
    s->ensure_tangent(N_VGetArrayPointer(uu));
    // shifted too where an earlier tangent of the run was positive definite (the model is
    // supported): an iterate's tangent that is not (measured on the peer block at 40 %
    // compression) is preconditioned by K + s |diag K|, not by an LDL^T 25 times slower (QS-3b)
    const bool shiftable = s->eta > 0.0 || s->prec.had_definite();
    // an iterate whose tangent needs a shift of 1e-2 or more (strongly indefinite in a local
    // part) is preconditioned by the factor of the step's converged start instead (QS-3b):
    // there the tangent is definite or nearly so, and GMRES on the exact tangent copes with the
    // iterate's few negative eigenvalues; in runs without the regularisation (QS-6), whose
    // start is an equilibrium (peer block 48 x 48 x 24: the extrapolated start's volume error
    // of 0.6 % put a pressure of 3 mu on the nearly incompressible block; with the shifted
    // factor GMRES stalled, Newton took 13-16 iterations a step; 556 s against 108 s)
    const bool from_start = s->eta0 == 0.0 && s->eta == 0.0 && !s->uf_step.empty();
    s->factor_valid = s->prec.factor(s->tangent(), shiftable, from_start ? 1e-4 : 100.0);
    if (!s->factor_valid && s->prec.gave_up()) {
      const std::vector<double> u_iterate = s->u;
      const double t_iterate = s->t_contact;
      s->u = s->u_conv;  // the prescribed dofs too
      s->t_contact = s->t_conv;
      std::vector<double> Rs(s->neq);
      s->factor_valid = s->residual(s->uf_step.data(), Rs.data(), true) &&
                        s->prec.factor(s->tangent(), shiftable);
      s->log(LogLevel::Debug, "psetup: the step start's tangent instead (shift %g)",
             s->prec.shift());
      s->u = u_iterate;
      s->t_contact = t_iterate;
      s->err.clear();
      s->ensure_tangent(N_VGetArrayPointer(uu));  // GMRES's tangent: the iterate's
    }
    s->factored_in_step = true;
    s->strong_shift_in_step = s->strong_shift_in_step || s->prec.shift() > 1e-3;  // 1e-2 and up
    return s->factor_valid ? 0 : 1;
  }
  static int psolve(N_Vector, N_Vector, N_Vector, N_Vector, N_Vector v, void* data) {
    auto* s = static_cast<Impl*>(data);
    s->prec.solve(Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(v), s->neq));
    return 0;
  }

  double strain_energy() const {
    double W = 0.0;
    for (const auto& cv : cavities) W += cv.energy(cv.volume(x.data()));  // (CV-5)
    W += disc.membranes.energy(x.data());                                 // (EL-M2, EL-M3)
    for (const auto& j : disc.joints)                                     // joint springs (RB-5)
      W += rigid::joint_energy(j, disc.bodies[j.body1], disc.bodies[j.body2],
                               Vec3(x[3 * j.n1], x[3 * j.n1 + 1], x[3 * j.n1 + 2]),
                               Vec3(x[3 * j.n2], x[3 * j.n2 + 1], x[3 * j.n2 + 2]));
    for (std::size_t k = 0; k < blocks.size(); ++k)
      for (std::size_t e = 0; e < blocks[k].size(); ++e)
        W += element::element_energy(blocks[k], e, X.data(), x.data(), hist[k].data());
    for (const auto& np : disc.nodal_pressure)  // ELFORM 13 (EL-17)
      if (!np.empty()) W += np.energy_at(x.data());
    return W;
  }
};

}  // namespace seatfe::solve
