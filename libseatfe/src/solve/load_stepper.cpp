// The quasi-static solver's load path (docs/theory/quasi_static.md): load steps over the static
// problem of static_problem.hpp, each with its predictor (QS-4), reference force (QS-5), the
// pseudo-transient continuation (QS-6a) or the regularisation passes (QS-6), cut-back (QS-7) and
// the augmented Lagrangian's rounds (CT-11), on one KINSOL solve (kinsol_handles.hpp).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <utility>

#include "kinsol_handles.hpp"
#include "static_problem.hpp"

namespace seatfe::solve {

class QuasiStaticSolver::Impl::Stepper {
 public:
  Stepper(Impl& problem, Observer* obs);
  RunResult run();

 private:
  /// The values of one load step, from its start to its acceptance or cut-back.
  struct Step {
    bool was_repeat = false;     // an augmented-Lagrangian round or a start at the end (QS-9)
    double dts = 0.0, tn = 0.0;  // the step's increment and the time it reaches
    double wall0 = 0.0;
    bool extrapolated = false;
    double r_extra = 0.0, r_pred = 0.0;  // r_pred: the linearised out-of-balance of the step
    std::vector<double> dload;           // the increments of loads and prescribed displacements
    double fref = 0.0;
    long nit = 0, lin0 = 0;
    double rnorm = 0.0;
    int passes = 0;
    double eta_cut = 0.3, eta_ok = 0.0;  // the regularisation passes' continuation (QS-6)
    std::vector<double> uf_ok;           // the last accepted iterate
  };
  enum class Outcome { Converged, NotConverged, Stop };

  double wall() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
  }
  double* uf() { return N_VGetArrayPointer(kin_.u); }
  void set_scales();
  void configure();
  std::pair<int, long> kinsol(int strategy, long& iterations);
  bool unregularised(const double* ufv, double f_ref, double& rmax, double& r2);
  std::string largest_equation(std::size_t& body) const;
  bool stop_requested();
  Outcome solve_step(Step& st);
  void start_step(Step& st);
  void load_increments(Step& st);
  bool proportional(const Step& st, double a) const;
  void extrapolate(Step& st);
  void linear_predictor(Step& st);
  bool reference_force(Step& st);
  bool iterate(Step& st);
  bool pseudo_transient(Step& st);
  bool newton_from_iterate(Step& st, int k, int& newton_next);
  bool regularisation_passes(Step& st);
  bool cut_back(const Step& st);
  bool drop_round(const Step& st);
  double* back_to_converged();
  std::string failure_message(const Step& st) const;
  void accept(const Step& st);
  void update_history();
  void reactions();
  void energies();
  void augment();
  RunResult finish();

  Impl& s;
  Observer* obs_;
  std::chrono::steady_clock::time_point wall0_ = std::chrono::steady_clock::now();
  RunResult res_;
  std::size_t ndof_;
  // flexible GMRES (Saad, SIAM J. Sci. Comput. 14 (1993) 461; QS-3c): the update is the
  // combination of the preconditioned vectors it kept, so a preconditioner that is not exactly
  // linear would still give the step GMRES measured; plain right-preconditioned GMRES applies
  // it once more to the combination, and took 149 solves against flexible GMRES's 127 on the
  // peer block in double. Freed on every way out of the solve (kinsol_handles.hpp).
  detail::KinsolHandles kin_;
  std::vector<double> eq_scale_;
  std::vector<double> R_, fext_old_, fpress_old_, react_, react_old_;
  double dt_max_, dt_, dt_prev_ = 0.0;
  std::vector<double> du_prev_;  // the last step's increment and its length (QS-4a)
  double dts_prev_ = 0.0;
  std::vector<double> dload_prev_;  // its increments of loads and prescribed displacements
  double r_pred_last_ = 0.0, dts_pred_last_ = 0.0;  // the last linear predictor's, and its step
  Energies E_;
  double W_loads_ = 0.0;  // work of loads and supports
  int step_ = 0, cut_ = 0;
  std::string failure_;
  bool repeat_ = false;
  int aug_round_ = 0;
  double aug_pen_ = 0.0;  // the largest penetration the last round started from (CT-11)
  RunProfile profile0_;   // the problem's costs before this run
};

namespace {
/// The Newton costs between two of the problem's profiles.
RunProfile since(const RunProfile& a, const RunProfile& b) {
  RunProfile r;
  r.residuals = b.residuals - a.residuals;
  r.tangents = b.tangents - a.tangents;
  r.residual_s = b.residual_s - a.residual_s;
  r.tangent_s = b.tangent_s - a.tangent_s;
  r.tangent_map_s = b.tangent_map_s - a.tangent_map_s;
  r.newton_contact_s = b.newton_contact_s - a.newton_contact_s;
  r.factorisations = b.factorisations - a.factorisations;
  r.factor_s = b.factor_s - a.factor_s;
  r.solves = b.solves - a.solves;
  r.solve_s = b.solve_s - a.solve_s;
  return r;
}
}  // namespace

QuasiStaticSolver::Impl::Stepper::Stepper(Impl& problem, Observer* obs)
    : s(problem),
      obs_(obs),
      ndof_(problem.u.size()),
      kin_(problem.neq, problem.prec.kind() == LinearSolverKind::Iterative ? 300 : 30),
      eq_scale_(problem.neq, 1.0),
      R_(problem.neq),
      fext_old_(ndof_, 0.0),
      fpress_old_(ndof_, 0.0),
      react_(ndof_, 0.0),
      react_old_(ndof_, 0.0),
      dt_max_(problem.t_end / std::max(1, problem.opt.initial_steps)),
      dt_(dt_max_) {
  // the run's diagnostics go to its observer, at the level it asks for
  s.log = obs ? Log(obs->log_level(), [obs](LogLevel l, const std::string& m) { obs->log(l, m); })
              : Log();
  s.prec.set_log(&s.log);
  set_scales();
  configure();
  s.u_conv = s.u;
  s.t_conv = s.t_start;
  profile0_ = s.profile();
  // an augmented-Lagrangian round: the same load again (CT-11); from a given state at the end
  // of the load path, one step at that load (QS-9)
  repeat_ = s.t_start >= s.t_end * (1 - 1e-12);
}

/// A body's moment equations count as forces at its radius of gyration L = sqrt(tr I / 2m), its
/// rotations as displacements at that radius (QS-5): N mm against N would make a moment of a
/// few N mm on a 400 mm femur hold the whole model's convergence and line search.
void QuasiStaticSolver::Impl::Stepper::set_scales() {
  N_VConst(1.0, kin_.uscale);
  N_VConst(1.0, kin_.fscale);
  for (std::size_t b = 0; b < s.disc.bodies.size(); ++b) {
    const auto& body = s.disc.bodies[b];
    double L = body.mass > 0.0 ? std::sqrt(body.inertia.sum() / (2.0 * body.mass)) : 0.0;
    if (!(L > 0.0) || !std::isfinite(L)) L = s.size;
    for (int c = 3; c < 6; ++c)
      if (s.body_eq[b][c] >= 0) {
        eq_scale_[s.body_eq[b][c]] = 1.0 / L;
        NV_Ith_S(kin_.fscale, s.body_eq[b][c]) = 1.0 / L;
        NV_Ith_S(kin_.uscale, s.body_eq[b][c]) = L;
      }
  }
}

void QuasiStaticSolver::Impl::Stepper::configure() {
  void* kmem = kin_.kmem;
  KINInit(kmem, Impl::func, kin_.u);
  KINSetUserData(kmem, &s);
  KINSetLinearSolver(kmem, kin_.ls, nullptr);
  KINSetJacTimesVecFn(kmem, Impl::jtimes);
  KINSetPreconditioner(kmem, Impl::psetup, Impl::psolve);
  KINSetNumMaxIters(kmem, s.opt.max_iterations);
  KINSetMaxSetupCalls(kmem, 1);  // psetup every Newton iteration; it decides to refactor
  // the factor or the multigrid hierarchy kept while a Newton iteration needs at most 25 GMRES
  // iterations with it (peer block 24 x 24 x 12, multigrid: rebuilt at every iteration 29
  // set-ups and 21.9 s, kept so 4 and 12.3 s; QS-3, QS-3g)
  s.reuse_limit = 25;
  // KINSOL's own per-iteration lines (on stdout, where KINSOL prints) at the trace level
  KINSetPrintLevel(kmem, s.log.on(LogLevel::Trace) ? 2 : 0);
  KINSetErrHandlerFn(
      kmem, [](int, const char*, const char*, char*, void*) {}, nullptr);
  KINSetScaledStepTol(kmem, 1e-14);
  KINSetMaxNewtonStep(
      kmem, 1e6 * (1.0 + std::abs(s.X.empty() ? 1.0 : *std::max_element(s.X.begin(), s.X.end()))));
  // inexact Newton: GMRES on the exact tangent to a fixed relative tolerance, so a stale
  // preconditioner still gives a step close to Newton's (QS-3); with rigid bodies the steps
  // stay (nearly) exact: their rotation updates stall the line search on inexact steps
  KINSetEtaForm(kmem, KIN_ETACONSTANT);
  KINSetEtaConstValue(kmem, s.disc.bodies.empty() ? s.opt.linear_tolerance
                                                  : std::min(s.opt.linear_tolerance, 1e-6));
}

/// One KINSol call, its residual evaluations limited (QS-8 (c)); its Newton iterations are added
/// to `iterations` and returned beside its flag.
std::pair<int, long> QuasiStaticSolver::Impl::Stepper::kinsol(int strategy, long& iterations) {
  s.func_calls = 0;
  s.fnorm_at_setup = -1.0;  // Newton's progress is measured within one KINSol call
  s.func_limit = 20L * (s.opt.max_iterations + 1);
  const int flag = KINSol(kin_.kmem, kin_.u, strategy, kin_.uscale, kin_.fscale);
  long it = 0;
  KINGetNumNonlinSolvIters(kin_.kmem, &it);
  iterations += it;
  return {flag, it};
}

/// The unregularised residual at ufv into R (it decides convergence, QS-6), its entries scaled
/// (QS-5) over the reference force: the largest and the 2-norm; false where it cannot be
/// evaluated.
bool QuasiStaticSolver::Impl::Stepper::unregularised(const double* ufv, double f_ref, double& rmax,
                                                     double& r2) {
  const double eta = s.eta;
  bool good = true;
  if (eta == 0.0 && s.cached.usable(ufv, s.n_res)) {  // KINSOL's last evaluation
    std::copy(s.cached.R.begin(), s.cached.R.end(), R_.begin());
  } else {
    s.eta = 0.0;
    good = s.residual(ufv, R_.data(), false);
    s.eta = eta;
  }
  rmax = r2 = 0.0;
  for (int q = 0; q < s.neq && good; ++q) {
    const double rq = std::abs(R_[q]) * eq_scale_[q];
    rmax = std::max(rmax, rq);
    r2 += rq * rq;
  }
  rmax /= f_ref;
  r2 = std::sqrt(r2) / f_ref;
  return good;
}

/// For the debug log: the equation of R's largest scaled entry, named by its node and axis or
/// its body's force or moment component, and that body's index (-1 for a node).
std::string QuasiStaticSolver::Impl::Stepper::largest_equation(std::size_t& body) const {
  int wk = 0;
  for (int q = 0; q < s.neq; ++q)
    if (std::abs(R_[q]) * eq_scale_[q] > std::abs(R_[wk]) * eq_scale_[wk]) wk = q;
  body = std::size_t(-1);
  std::string where = "a rigid body";
  if (wk < s.nfree)
    where = "node " + std::to_string(s.model.node_ids[s.free_dofs[wk] / 3]) + " " +
            "xyz"[s.free_dofs[wk] % 3];
  for (std::size_t b = 0; b < s.body_eq.size(); ++b)
    for (int c = 0; c < 6; ++c)
      if (s.body_eq[b][c] == wk) {
        where = "part " + std::to_string(s.disc.bodies[b].part_id) +
                (c < 3 ? " force " : " moment ") + "xyz"[c % 3];
        body = b;
      }
  return where;
}

RunResult QuasiStaticSolver::Impl::Stepper::run() {
  if (obs_) obs_->output(StateView{0.0, 0, &s.u, nullptr});
  while (s.t_conv < s.t_end * (1 - 1e-12) || repeat_) {
    if (stop_requested()) break;
    Step st;
    const Outcome o = solve_step(st);
    if (o == Outcome::Stop) break;
    if (o == Outcome::NotConverged) {
      if (drop_round(st) || !cut_back(st)) break;
      continue;
    }
    accept(st);
  }
  return finish();
}

/// Too many steps, or the caller's stop (the converged state of the time reached is kept).
bool QuasiStaticSolver::Impl::Stepper::stop_requested() {
  if (step_ + cut_ >= s.opt.max_steps) {
    failure_ = "too many steps";
    return true;
  }
  if (obs_ && obs_->stop_requested()) {
    failure_ = "cancelled by the caller at time " + std::to_string(s.t_conv) + " (after step " +
               std::to_string(step_) + ")";
    res_.cancelled = true;
    return true;
  }
  return false;
}

QuasiStaticSolver::Impl::Stepper::Outcome QuasiStaticSolver::Impl::Stepper::solve_step(Step& st) {
  start_step(st);
  // this step's increments of the loads and the prescribed displacements, for the
  // extrapolation's condition and the next step's; only for models it may apply to
  const bool extrapolable =
      s.opt.extrapolate && s.disc.bodies.empty() && !s.contact && s.pressures.empty();
  if (extrapolable) load_increments(st);
  if (extrapolable && s.eta0 == 0.0 && cut_ == 0 && !st.was_repeat && st.dts > 0.0 &&
      dts_prev_ > 0.0 && s.factor_valid && du_prev_.size() == ndof_ &&
      dload_prev_.size() == ndof_ && proportional(st, st.dts / dts_prev_))
    extrapolate(st);
  if (!st.extrapolated) linear_predictor(st);
  const bool ok = reference_force(st);
  s.live_observer = obs_;
  s.live_step = step_ + 1;
  s.live_time = st.tn;
  s.live_fref = st.fref;
  st.lin0 = s.linear_its;
  if (!ok || !iterate(st)) return Outcome::NotConverged;
  // a displacement far beyond the model's size is a free rigid-body mode, not an answer
  double umax = 0.0;
  for (int k = 0; k < s.neq; ++k) umax = std::max(umax, std::abs(uf()[k]));
  if (umax > 100.0 * s.size) {
    failure_ = "step " + std::to_string(step_ + 1) +
               ": the model is not supported (a rigid-body mode moved it " + std::to_string(umax) +
               " mm); add supports or use the viscous regularisation (QS-6)";
    return Outcome::Stop;
  }
  return Outcome::Converged;
}

/// The step's loads at its end and its start state: the converged one.
void QuasiStaticSolver::Impl::Stepper::start_step(Step& st) {
  st.wall0 = wall();
  dt_ = std::min(dt_, s.t_end - s.t_conv);
  st.was_repeat = repeat_;
  st.dts = repeat_ ? 0.0 : dt_;  // this step's increment
  st.tn = s.t_conv + st.dts;
  s.external_forces(st.tn);
  double* u = back_to_converged();
  s.uf_step.assign(u, u + s.neq);
  // each slave node keeps its master facet through the step unless it leaves it (CT-2b)
  if (s.contact) s.contact->hold_pairs(s.opt.hold_contact_pairs);
  s.eta = 0.0;
  s.assembled = false;
  s.t_contact = s.t_conv;
  s.dt_contact = st.dts;
  s.factored_in_step = s.strong_shift_in_step = false;
}

void QuasiStaticSolver::Impl::Stepper::load_increments(Step& st) {
  st.dload.assign(ndof_, 0.0);
  const std::vector<double> u_keep = s.u;
  s.prescribed(st.tn);
  for (std::size_t d = 0; d < ndof_; ++d)
    st.dload[d] = s.dof_kind[d] == kFree ? s.fext[d] - fext_old_[d] : s.u[d] - s.u_conv[d];
  s.u = u_keep;
}

/// The extrapolation holds where this step loads the model as the last did, scaled: the
/// increments proportional (a ramp that stops, or a second load after a first, would be
/// extrapolated past its end; a thin-walled cavity buckled so); forces and displacements apart.
bool QuasiStaticSolver::Impl::Stepper::proportional(const Step& st, double a) const {
  double n[2] = {0.0, 0.0}, e[2] = {0.0, 0.0};
  for (std::size_t d = 0; d < ndof_; ++d) {
    const int k = s.dof_kind[d] == kFree ? 0 : 1;
    n[k] = std::max(n[k], std::abs(st.dload[d]));
    e[k] = std::max(e[k], std::abs(st.dload[d] - a * dload_prev_[d]));
  }
  return n[0] + n[1] > 0.0 && e[0] <= 1e-6 * n[0] && e[1] <= 1e-6 * n[1];
}

/// The extrapolating predictor (QS-4a): the last step's increment, scaled to this one, from the
/// converged state; the factorisation kept (psetup refactors when GMRES needs it). Without a
/// regularisation, rigid bodies or a cut-back; the linear predictor instead where the
/// extrapolated state inverts an element.
void QuasiStaticSolver::Impl::Stepper::extrapolate(Step& st) {
  double* u = uf();
  const double a = st.dts / dts_prev_;
  for (std::size_t d = 0; d < ndof_; ++d) s.u[d] = s.u_conv[d] + a * du_prev_[d];
  s.prescribed(st.tn);
  s.t_contact = st.tn;
  for (int k = 0; k < s.nfree; ++k) u[k] = s.u[s.free_dofs[k]];
  // with the tangent: Newton's first iteration starts here
  st.extrapolated = s.residual(u, R_.data(), true);
  for (int k = 0; k < s.neq && st.extrapolated; ++k)
    st.r_extra = std::max(st.r_extra, std::abs(R_[k]));
  if (!st.extrapolated) {  // back to the converged state for the linear predictor
    s.err.clear();
    s.u = s.u_conv;
    s.t_contact = s.t_conv;
    for (int k = 0; k < s.nfree; ++k) u[k] = s.u_conv[s.free_dofs[k]];
    s.assembled = false;
  }
}

/// The predictor (QS-4): the linear response to the step's increments from the converged state,
/// u_f = u_conv - K^-1 [R(u_conv) + dR/du_p du_p], with dR/du_p du_p by a directional difference
/// (the nonlinear residual at the full prescribed increment would over-distort thin layers next
/// to the prescribed nodes).
void QuasiStaticSolver::Impl::Stepper::linear_predictor(Step& st) {
  double* u = uf();
  if (s.eta0 < 0.0) {  // the automatic regularisation needs the first tangent (QS-6)
    s.set_body_reg_scale();
    s.residual(u, R_.data(), true);
    s.eta0 = s.automatic_regularization();
    s.assembled = false;
  }
  // an unsupported body makes the predictor's tangent singular: regularise it too (QS-6)
  s.eta = s.eta0;
  s.u_reg = s.u_conv;
  s.reg_xc = s.conv_xc;
  s.reg_phi.assign(s.disc.bodies.size(), Vec3::Zero());
  // the step's factorisation: the tangent at the converged state; Newton iterations of the
  // step reuse it as GMRES preconditioner while it works (QS-3)
  bool pred_ok = s.residual(u, R_.data(), true);
  // shifted where indefinite once the run had a definite tangent (QS-3b): a cut-back of the
  // peer block's 38 x 38 x 19 mesh at 40 % compression spent minutes in an LDL^T
  if (pred_ok) {
    s.factor_valid = s.prec.factor(s.tangent(), s.eta > 0.0 || s.prec.had_definite());
    s.factored_in_step = true;
  }
  s.its_at_setup = s.linear_its;
  pred_ok = pred_ok && s.factor_valid;
  s.prescribed(st.tn);
  std::vector<double> u_target = s.u;
  if (pred_ok) {
    const double h = 1e-4;
    for (std::size_t d = 0; d < ndof_; ++d) s.u[d] = s.u_conv[d] + h * (u_target[d] - s.u_conv[d]);
    s.t_contact = s.t_conv + h * st.dts;  // rigid walls move with the prescribed motions
    std::vector<double> Rb(s.neq);
    pred_ok = s.residual(u, Rb.data(), false);
    for (int k = 0; k < s.neq && pred_ok; ++k) {
      R_[k] += (Rb[k] - R_[k]) / h;
      st.r_pred = std::max(st.r_pred, std::abs(R_[k]));
    }
  }
  s.u = u_target;
  s.t_contact = st.tn;
  if (pred_ok) {
    Eigen::Map<Eigen::VectorXd> Rv(R_.data(), s.neq);
    // in double: the predictor's response to a prescribed motion cancels large nodal forces,
    // and the float substitution's error reached 24 % of it on the peer block
    s.prec.solve(Rv, true);
    for (int k = 0; k < s.neq; ++k) u[k] -= R_[k];
  }
  s.err.clear();
  s.set_free(u);
}

/// The reference force (QS-5): loads, the out-of-balance of the predictor, the last reactions;
/// false where the start's residual cannot be evaluated.
bool QuasiStaticSolver::Impl::Stepper::reference_force(Step& st) {
  double* u = uf();
  s.eta = 0.0;
  if (!st.extrapolated) s.assembled = false;
  // an extrapolated step takes the out-of-balance of the last linear predictor, scaled to this
  // step (QS-4a): its own residual is the extrapolation's error, far smaller
  if (!st.extrapolated) {
    r_pred_last_ = st.r_pred;
    dts_pred_last_ = st.dts;
  }
  double fref = st.extrapolated && dts_pred_last_ > 0.0
                    ? std::max(st.r_extra, r_pred_last_ * st.dts / dts_pred_last_)
                    : st.r_pred;
  for (int k = 0; k < s.nfree; ++k) fref = std::max(fref, std::abs(s.fext[s.free_dofs[k]]));
  for (const auto& b : s.disc.bodies)  // loads on rigid bodies (RB-6)
    for (int n : b.nodes)
      for (int k = 0; k < 3; ++k) fref = std::max(fref, std::abs(s.fext[3 * n + k]));
  bool ok = st.extrapolated || s.residual(u, R_.data(), false);
  if (!ok && s.opt.pseudo_transient && s.eta0 > 0.0) {
    // the linear predictor inverted an element (a wall moved into the soles): the
    // pseudo-transient continuation starts from the converged state instead (QS-6a)
    for (int k = 0; k < s.nfree; ++k) u[k] = s.u_conv[s.free_dofs[k]];
    s.start_bodies(u);
    s.err.clear();
    ok = s.residual(u, R_.data(), false);
  }
  for (double r : react_) fref = std::max(fref, std::abs(r));
  // a load carried by contact alone (a moving rigid wall) sets the scale too (QS-5)
  for (double f : s.fcontact) fref = std::max(fref, std::abs(f));
  st.fref = std::max(fref, 1e-30);
  return ok;
}

/// The step's nonlinear solve from the predicted state: true when the unregularised residual is
/// within the tolerance.
bool QuasiStaticSolver::Impl::Stepper::iterate(Step& st) {
  // continuation across steps: start from the regularisation the last step ended with, from the
  // initial one after a cut-back (QS-6)
  s.eta = s.eta_start < 0.0 ? s.eta0 : s.eta_start;
  // a pseudo-transient step with an increment (a wall moved into the soles) starts held as
  // firmly as the first: from the last step's small eta its first iterates inverted the soles'
  // elements and the step was cut back (QS-6a)
  if (s.opt.pseudo_transient && st.dts > 0.0 && s.eta0 > 0.0) s.eta = s.eta0;
  s.u_reg = s.u;
  s.keep_body_centres();
  st.eta_ok = s.eta;
  st.uf_ok.assign(uf(), uf() + s.neq);
  const bool ok =
      s.opt.pseudo_transient && s.eta > 0.0 ? pseudo_transient(st) : regularisation_passes(st);
  return ok && st.rnorm <= s.opt.tolerance;
}

/// Pseudo-transient continuation (QS-6a; Kelley & Keyes, SIAM J. Numer. Anal. 35 (1998) 508): a
/// few Newton iterations of the regularised problem per pseudo-time step, without line search
/// (QS-6a: the bodies' rotations about stiff joints curve away from Newton's line); the
/// reference and friction's slip move to each accepted iterate; eta by the residual's ratio
/// (switched evolution relaxation), bounded, kept while the residual grows on accepted steps (an
/// instability or a slide playing out).
bool QuasiStaticSolver::Impl::Stepper::pseudo_transient(Step& st) {
  double* u = uf();
  void* kmem = kin_.kmem;
  const double eta_limit = 1e4 * s.eta, eta_floor = 1e-10 * s.eta;
  double r_prev = -1.0;
  int newton_next = 0;  // the first pseudo-time step that may try Newton's method
  s.cost_based_reuse = true;
  bool ok = false;
  KINSetNumMaxIters(kmem, std::max(1, s.opt.pseudo_iterations));
  for (int k = 0; k < s.opt.max_pseudo_steps; ++k) {
    st.passes = k + 1;
    // each pseudo-time step's regularised problem a decade tighter than the acceptance: with
    // the same tolerance its Newton iterations stop after one once the residual nears it, and
    // the continuation crawls (full body, SPA0, tolerance 1e-4)
    KINSetFuncNormTol(kmem, 0.1 * s.opt.tolerance * st.fref);
    const auto [flag, it] = kinsol(KIN_NONE, st.nit);
    double fnorm_reg = 0.0;  // the regularised residual's scaled 2-norm at the iterate
    KINGetFuncNorm(kmem, &fnorm_reg);
    const double eta = s.eta;
    double r2 = 0.0;
    bool fine = unregularised(u, st.fref, st.rnorm, r2);
    // accepted: the regularised problem solved, or its residual below the start's (where it
    // equals the unregularised one, u_reg being the start)
    fine = fine && std::isfinite(r2) &&
           (flag >= 0 || st.rnorm <= s.opt.tolerance ||
            (flag == KIN_MAXITER_REACHED && (r_prev < 0.0 || fnorm_reg / st.fref < r_prev)));
    if (s.log.on(LogLevel::Debug)) {  // with the equation of the largest residual
      std::size_t body = 0;
      const std::string where = largest_equation(body);
      s.log(LogLevel::Debug,
            "step %d pseudo-step %d eta %g flag %d its %ld rnorm %g r2 %g (fref %g N) at %s%s%s "
            "(%.1f s)",
            step_ + 1, k, eta, flag, it, st.rnorm, r2, st.fref, where.c_str(),
            fine ? "" : " retried: ", fine ? "" : s.err.c_str(), wall());
      if (s.log.on(LogLevel::Stats)) s.print_costs();
    }
    if (!fine) {  // back to the last iterate with a shorter pseudo-time step
      std::copy(st.uf_ok.begin(), st.uf_ok.end(), u);
      s.err.clear();
      s.factor_valid = false;  // refactor at the restored state with the new eta
      s.eta = std::max(4.0 * s.eta, eta_floor);
      if (s.eta > eta_limit) break;
      continue;
    }
    if (st.rnorm <= s.opt.tolerance) {
      ok = true;
      break;
    }
    std::copy(u, u + s.neq, st.uf_ok.begin());
    s.u_reg = s.u;
    s.keep_body_centres();
    // (within a decade of the tolerance: the seating study's tolerance is itself 1e-4)
    if (st.rnorm < 10.0 * s.opt.tolerance && k >= newton_next &&
        newton_from_iterate(st, k, newton_next)) {
      ok = true;
      break;
    }
    // each pseudo-time step is an increment of the settling path: friction's slip and stick
    // force are measured from it (CT-5), not from the load step's start; near the equilibrium
    // the anchor stays put, so the stuck nodes' springs are one smooth problem for Newton's
    // last iterations, not a slip direction redrawn every step
    if (s.contact && st.rnorm > 1e-3) s.contact->commit(s.x.data());
    if (r_prev > 0.0) {
      const double ratio = r2 / r_prev;
      s.eta *= ratio < 1.0           ? std::clamp(ratio, 0.1, 0.5)
               : ratio > 2.0         ? std::min(ratio, 4.0)
               : s.prec.indefinite() ? 2.0  // K + eta M must stay positive definite
                                     : 0.7;
    }
    r_prev = r2;
  }
  KINSetNumMaxIters(kmem, s.opt.max_iterations);
  s.cost_based_reuse = false;
  if (!ok) std::copy(st.uf_ok.begin(), st.uf_ok.end(), u);
  return ok;
}

/// Near the equilibrium, Newton's method on the unregularised problem with line search (QS-3;
/// GMRES on the exact tangent takes an indefinite one too, so a symmetric state that is a saddle
/// of a sideways mode is reached as well): true when it converged; a failure goes back to the
/// iterate and the continuation, tried again 10 pseudo-time steps on.
bool QuasiStaticSolver::Impl::Stepper::newton_from_iterate(Step& st, int k, int& newton_next) {
  double* u = uf();
  void* kmem = kin_.kmem;
  const double eta_keep = s.eta;
  s.eta = 0.0;
  // at most 8 iterations, in rounds of two: from inside its basin Newton's method converges in a
  // few (the seated body: 1 to 6), the residual at least halved by each round; a round that does
  // not halve it is outside the basin and the attempt ends there, since each iteration costs a
  // pseudo-time step's factorisation (full body, SPA0: a failed tail of 25 iterations took as
  // long as ten pseudo-time steps; coarse body, SPA0: two failed attempts of 8 iterations, 27 %
  // of the phase; QS-6a)
  const int max_its = std::min(8, s.opt.max_iterations);
  int nflag = 0;
  long nits = 0;
  double rn = st.rnorm, rn2 = 0.0;
  bool nok = true;
  while (nits < max_its) {
    KINSetNumMaxIters(kmem, std::min(2L, max_its - nits));
    const double before = rn;
    const auto [flag, its] = kinsol(KIN_LINESEARCH, st.nit);
    nflag = flag;
    nits += std::max(1L, its);
    nok = unregularised(u, st.fref, rn, rn2);
    if (!nok || rn <= s.opt.tolerance || (flag < 0 && flag != KIN_MAXITER_REACHED) ||
        !(rn <= 0.5 * before))
      break;
  }
  s.log(LogLevel::Debug, "step %d Newton from pseudo-step %d: flag %d its %ld rnorm %g", step_ + 1,
        k, nflag, nits, rn);
  KINSetNumMaxIters(kmem, std::max(1, s.opt.pseudo_iterations));
  if (nok && rn <= s.opt.tolerance) {
    st.rnorm = rn;
    return true;
  }
  std::copy(st.uf_ok.begin(), st.uf_ok.end(), u);
  s.err.clear();
  s.factor_valid = false;
  s.eta = eta_keep;
  s.residual(u, R_.data(), false);  // the state back at the iterate
  newton_next = k + 10;
  return false;
}

/// Adaptive continuation (QS-6): eta shrinks by `eta_cut` after each converged pass; a pass that
/// fails goes back to the last converged one with a milder cut, an easy pass restores the
/// faster one. Without a regularisation, one Newton solve.
bool QuasiStaticSolver::Impl::Stepper::regularisation_passes(Step& st) {
  double* u = uf();
  void* kmem = kin_.kmem;
  // the residual at the start is known: KINSol's first evaluation takes it
  if (s.eta == 0.0) s.keep_residual(u, R_.data());
  bool ok = true;
  for (int pass = 0; pass < (s.eta > 0.0 ? 60 : 1); ++pass) {
    st.passes = pass + 1;
    KINSetFuncNormTol(kmem, s.opt.tolerance * st.fref);
    const auto [flag, it] = kinsol(KIN_LINESEARCH, st.nit);
    double r2 = 0.0;
    ok = unregularised(u, st.fref, st.rnorm, r2);  // it decides convergence (QS-6)
    if (s.log.on(LogLevel::Debug)) {
      long lfails = 0, lits = 0;
      KINGetNumLinConvFails(kmem, &lfails);
      KINGetNumLinIters(kmem, &lits);
      std::size_t body = 0;
      std::string where = largest_equation(body);
      if (body < s.disc.bodies.size())
        where += ", its centre moved " +
                 std::to_string((s.disc.bodies[body].xc - s.xc0[body]).norm()) + " mm";
      s.log(LogLevel::Debug,
            "step %d dt %g pass %d eta %g flag %d its %ld rnorm %g fref %g; GMRES %ld "
            "iterations, %ld failures (this run); largest at %s",
            step_ + 1, dt_, pass, s.eta, flag, it, st.rnorm, st.fref, lits, lfails, where.c_str());
    }
    const bool pass_ok = ok && (flag >= 0 || st.rnorm <= s.opt.tolerance);
    if (!pass_ok && s.eta > 0.0 && pass > 0 && st.eta_cut < 0.9) {
      std::copy(st.uf_ok.begin(), st.uf_ok.end(), u);  // u_reg is still that pass's state
      s.err.clear();
      st.eta_cut = std::sqrt(st.eta_cut);
      s.eta = st.eta_ok * st.eta_cut;
      ok = true;
      continue;
    }
    ok = pass_ok;
    if (!ok || s.eta == 0.0 || st.rnorm <= s.opt.tolerance) break;
    std::copy(u, u + s.neq, st.uf_ok.begin());
    st.eta_ok = s.eta;
    s.u_reg = s.u;  // continuation: move the regularisation reference to the new state
    s.keep_body_centres();
    if (it <= s.opt.easy_iterations) st.eta_cut = std::max(0.3, st.eta_cut * st.eta_cut);
    s.eta *= st.eta_cut;
  }
  return ok;
}

/// A step that did not converge is tried again with half the increment (QS-7); false (the run
/// ends) once the cut-backs are spent or the step had no increment to cut (QS-9, CT-11).
bool QuasiStaticSolver::Impl::Stepper::cut_back(const Step& st) {
  if (st.dts == 0.0) cut_ = s.opt.max_cutbacks;
  if (++cut_ > s.opt.max_cutbacks) {
    failure_ = failure_message(st);
    return false;
  }
  s.err.clear();
  s.factor_valid = false;  // refactor at the restored state
  s.eta_start = s.eta0;
  dt_ *= 0.5;
  return true;
}

/// Every dof and the rigid bodies at the last converged state; the free unknowns, set to it.
double* QuasiStaticSolver::Impl::Stepper::back_to_converged() {
  double* u = uf();
  s.u = s.u_conv;
  for (int k = 0; k < s.nfree; ++k) u[k] = s.u_conv[s.free_dofs[k]];
  s.start_bodies(u);
  return u;
}

/// An augmented-Lagrangian round that did not converge is dropped (CT-11): the equilibrium is
/// the converged solve at the same load before it, with the penalty's penetration; the run ends
/// there with a note instead of a failure. False for any other step.
bool QuasiStaticSolver::Impl::Stepper::drop_round(const Step& st) {
  if (!st.was_repeat || aug_round_ == 0 || step_ == 0 || !s.contact) return false;
  std::ostringstream o;
  o << "augmented-Lagrangian round " << aug_round_ << " dropped (" << failure_message(st)
    << "); the equilibrium is the converged solve before it, penetration up to " << aug_pen_
    << " mm";
  res_.note = o.str();
  s.contact->undo_augment();
  double* u = back_to_converged();
  s.err.clear();
  s.eta = 0.0;
  s.residual(u, R_.data(), false);  // the contact's results at that state
  aug_round_ = 0;
  repeat_ = false;
  return true;
}

/// The failed step, its time, the element or interface that stopped it, and the node or rigid
/// part with the largest residual at the failed iterate.
std::string QuasiStaticSolver::Impl::Stepper::failure_message(const Step& st) const {
  std::size_t worst = 0;
  double rmax = -1.0;
  int worst_eq = 0;
  for (int k = 0; k < s.neq; ++k)
    if (std::abs(R_[k]) > rmax) {
      rmax = std::abs(R_[k]);
      worst_eq = k;
    }
  if (worst_eq < s.nfree) worst = static_cast<std::size_t>(s.free_dofs[worst_eq]);
  std::ostringstream o;
  o << "step " << step_ + 1 << " (time " << st.tn << ") did not converge";
  if (st.dts > 0.0) o << " after " << cut_ - 1 << " cut-backs";  // none without an increment
  if (!s.err.empty()) o << "; " << s.err;
  if (s.contact && !s.contact->sliding_summary().empty())
    o << "; " << s.contact->sliding_summary()
      << ": friction may not hold the load (no static equilibrium)";
  if (worst_eq < s.nfree) {
    o << "; largest residual " << rmax << " N at node " << s.model.node_ids[worst / 3] << " ("
      << "xyz"[worst % 3] << ")";
  } else {
    for (std::size_t b = 0; b < s.body_eq.size(); ++b)
      for (int k = 0; k < 6; ++k)
        if (s.body_eq[b][k] == worst_eq)
          o << "; largest residual " << rmax << (k < 3 ? " N" : " N mm") << " on rigid part "
            << s.disc.bodies[b].part_id << " (" << (k < 3 ? "force " : "moment ") << "xyz"[k % 3]
            << ")";
  }
  return o.str();
}

/// The converged step: history, friction, the bodies' state, reactions and energies, its report,
/// the next step's length (QS-7) and the augmented Lagrangian's next round.
void QuasiStaticSolver::Impl::Stepper::accept(const Step& st) {
  update_history();
  if (s.contact) s.contact->commit(s.x.data());             // friction slip is measured from here
  for (std::size_t b = 0; b < s.disc.bodies.size(); ++b) {  // the bodies' converged state
    s.conv_xc[b] = s.disc.bodies[b].xc;
    s.conv_R[b] = s.disc.bodies[b].R;
  }
  react_old_ = react_;
  reactions();
  energies();
  if (st.dts > 0.0) {  // for the next step's extrapolation (QS-4a)
    du_prev_.resize(ndof_);
    for (std::size_t d = 0; d < ndof_; ++d) du_prev_[d] = s.u[d] - s.u_conv[d];
    dts_prev_ = st.dts;
    dload_prev_ = st.dload;
  }
  s.u_conv = s.u;
  s.t_conv = st.tn;
  dt_prev_ = dt_;
  ++step_;
  StepReport rep{step_,
                 s.t_conv,
                 dt_,
                 static_cast<int>(st.nit),
                 static_cast<int>(s.linear_its - st.lin0),
                 st.rnorm,
                 E_.internal,
                 cut_,
                 wall() - st.wall0};
  s.reports.push_back(rep);
  if (obs_) {
    obs_->progress(
        Progress{"quasi-static", s.t_conv, s.t_end, step_, dt_, E_, st.rnorm, s.live_iterations});
    obs_->output(StateView{s.t_conv, step_, &s.u, nullptr});
  }
  cut_ = 0;
  s.eta_start = s.eta;
  if (!st.was_repeat && st.nit <= s.opt.easy_iterations * st.passes)
    dt_ = std::min(dt_max_, dt_ * s.opt.growth);  // growth (QS-7)
  augment();
}

void QuasiStaticSolver::Impl::Stepper::update_history() {
  for (std::size_t k = 0; k < s.blocks.size(); ++k) {
    auto& b = s.blocks[k];
    std::visit(
        [&](const auto& law) {
          for (std::size_t e = 0; e < b.size(); ++e)
            for (int g = 0; g < b.ngp; ++g) {
              const Mat3 F = element::deformation_gradient(b, e, g, s.x.data());
              double& h = s.hist[k][e * b.ngp + g];
              h = material::update_history(law, F, h);
            }
        },
        b.law);
  }
}

void QuasiStaticSolver::Impl::Stepper::reactions() {
  for (std::size_t d = 0; d < ndof_; ++d)
    react_[d] = s.dof_kind[d] == kFree ? 0.0 : s.fint[d] - s.fext[d];  // (EX-7)
}

/// The step's work of loads, supports and moving walls (the trapezoidal rule over the step,
/// follower pressures too: LD-1) against the strain energy.
void QuasiStaticSolver::Impl::Stepper::energies() {
  double dW = 0.0;
  for (std::size_t d = 0; d < ndof_; ++d)
    dW += 0.5 *
          (fext_old_[d] + s.fext[d] + react_old_[d] + react_[d] + fpress_old_[d] + s.fpress[d]) *
          (s.u[d] - s.u_conv[d]);
  fext_old_ = s.fext;
  fpress_old_ = s.fpress;
  W_loads_ += dW;
  // and the work of moving rigid walls (committed with the contact state)
  E_.external_work = W_loads_ + (s.contact ? s.contact->wall_work() : 0.0);
  E_.internal = s.strain_energy();
  E_.kinetic = 0.0;
  E_.balance_error = std::abs(E_.internal - E_.external_work) /
                     std::max({E_.internal, std::abs(E_.external_work), 1e-300});
}

/// Augmented Lagrangian (CT-11): the penalty shifted by the penetration and the same load solved
/// again until the penetration is within the tolerance.
void QuasiStaticSolver::Impl::Stepper::augment() {
  repeat_ = false;
  if (!s.contact || s.opt.augmentations <= 0) return;
  const double tol =
      s.opt.gap_tolerance > 0.0 ? s.opt.gap_tolerance : 0.01 * s.contact->length_scale();
  aug_pen_ = s.contact->augment();
  if (aug_pen_ > tol && aug_round_ < s.opt.augmentations) {
    ++aug_round_;
    repeat_ = true;
  } else {
    aug_round_ = 0;
  }
}

/// The run's result; after a failure the model is back at the last converged state.
RunResult QuasiStaticSolver::Impl::Stepper::finish() {
  res_.cycles = step_;
  res_.time = s.t_conv;
  res_.dt = dt_prev_;
  res_.energy = E_;
  if (!failure_.empty()) {
    res_.ok = false;
    res_.error = failure_;
    s.u = s.u_conv;
    for (std::size_t d = 0; d < ndof_; ++d) s.x[d] = s.X[d] + s.u[d];
    for (std::size_t b = 0; b < s.disc.bodies.size(); ++b) {
      s.disc.bodies[b].xc = s.conv_xc[b];
      s.disc.bodies[b].R = s.conv_R[b];
    }
  }
  res_.reactions = detail::set_reactions(s.model, react_);
  if (s.contact) res_.contacts = s.contact->results();
  if (s.log.on(LogLevel::Stats)) s.print_costs();
  res_.wall_s = wall();
  res_.profile = since(profile0_, s.profile());
  return res_;
}

RunResult QuasiStaticSolver::run(Observer* obs) {
  Impl::Stepper stepper(*impl_, obs);
  return stepper.run();
}

}  // namespace seatfe::solve
