#include "seatfe/solve/quasi_static_solver.hpp"

#include <omp.h>

#include <cmath>
#include <cstdlib>

#include "seatfe/core/error.hpp"
#include "seatfe/rigid/rigid_fit.hpp"
#include "static_problem.hpp"

namespace seatfe::solve {

int initial_steps_of(const Model& model, int fallback) {
  const Controls& c = model.controls;
  if (c.implicit_dt0 > 0.0 && c.end_time > 0.0)
    return static_cast<int>(std::ceil(c.end_time / c.implicit_dt0 - 1e-9));
  return fallback;
}

QuasiStaticSolver::QuasiStaticSolver(const Model& model, QuasiStaticOptions options)
    : impl_(std::make_unique<Impl>(model, options)) {
  if (options.threads > 0) omp_set_num_threads(options.threads);
}
QuasiStaticSolver::~QuasiStaticSolver() = default;
const std::vector<StepReport>& QuasiStaticSolver::steps() const { return impl_->reports; }
const char* linear_solver_name(LinearSolverKind kind) {
  switch (kind) {
    case LinearSolverKind::Direct:
      return "direct";
    case LinearSolverKind::Iterative:
      return "multigrid";
    case LinearSolverKind::Automatic:
      break;
  }
  return "automatic";
}
LinearSolverKind QuasiStaticSolver::linear_solver() const { return impl_->prec.kind(); }
const std::string& QuasiStaticSolver::linear_solver_choice() const { return impl_->linear_choice; }
const std::vector<double>& QuasiStaticSolver::displacement() const { return impl_->u; }
const std::vector<element::SolidBlock>& QuasiStaticSolver::blocks() const { return impl_->blocks; }
const element::Membranes& QuasiStaticSolver::membranes() const { return impl_->disc.membranes; }
const std::vector<double>& QuasiStaticSolver::history(std::size_t k) const {
  return impl_->hist[k];
}
const Model& QuasiStaticSolver::model() const { return impl_->model; }
const contact::ContactSystem* QuasiStaticSolver::contact() const { return impl_->contact.get(); }
const std::vector<rigid::RigidBody>& QuasiStaticSolver::rigid_bodies() const {
  return impl_->disc.bodies;
}

TangentCheck QuasiStaticSolver::check_tangent(double displacement, double rotation, double h,
                                              unsigned seed) {
  Impl& s = *impl_;
  const std::vector<double> u_keep = s.u;
  const double eta_keep = s.eta;
  std::vector<double> uf(s.neq);
  for (int k = 0; k < s.nfree; ++k) uf[k] = s.u[s.free_dofs[k]];
  s.start_bodies(uf.data());  // rotations measured from the converged orientation (RB-6)
  std::srand(seed);
  const Eigen::VectorXd r = Eigen::VectorXd::Random(s.neq);
  std::vector<char> is_rot(s.neq, 0);
  for (const auto& eq : s.body_eq)
    for (int c = 3; c < 6; ++c)
      if (eq[c] >= 0) is_rot[eq[c]] = 1;
  for (int k = 0; k < s.neq; ++k) uf[k] += (is_rot[k] ? rotation : displacement) * r[k];
  s.eta = 0.0;
  const TangentCheck c = s.fd_check(uf.data(), h);
  // back to the converged state
  s.eta = eta_keep;
  for (int k = 0; k < s.nfree; ++k) uf[k] = u_keep[s.free_dofs[k]];
  s.start_bodies(uf.data());
  std::vector<double> R(s.neq);
  s.residual(uf.data(), R.data(), false);
  s.u = u_keep;
  s.assembled = false;
  return c;
}

void QuasiStaticSolver::start_from(const std::vector<double>& u,
                                   const std::vector<std::vector<double>>& history, double time,
                                   const contact::ContactSystem* friction) {
  Impl& s = *impl_;
  if (u.size() != s.u.size() || history.size() != s.hist.size())
    throw InputError("", "quasi-static start state: " + std::to_string(u.size()) +
                             " displacements and " + std::to_string(history.size()) +
                             " history blocks given, the model has " + std::to_string(s.u.size()) +
                             " and " + std::to_string(s.hist.size()));
  for (std::size_t k = 0; k < history.size(); ++k)
    if (history[k].size() != s.hist[k].size())
      throw InputError("", "quasi-static start state: history block " + std::to_string(k) +
                               " has " + std::to_string(history[k].size()) + " values, " +
                               std::to_string(s.hist[k].size()) + " expected");
  s.u = u;
  for (std::size_t d = 0; d < s.u.size(); ++d) s.x[d] = s.X[d] + s.u[d];
  s.hist = history;
  // each rigid body's motion from its nodes (they move rigidly): Kabsch's fit (RB-11, QS-9),
  // then centre and frame
  for (std::size_t b = 0; b < s.disc.bodies.size(); ++b) {
    const rigid::RigidFit fit = rigid::fit_rigid_motion(s.disc.bodies[b].nodes, s.X, s.x);
    const Mat3& Rr = fit.R;
    s.conv_xc[b] = fit.apply(s.xc0[b]);
    s.conv_R[b] = Rr * s.R0[b];
    s.R_step[b] = s.conv_R[b];
    s.disc.bodies[b].xc = s.conv_xc[b];
    s.disc.bodies[b].R = s.conv_R[b];
  }
  s.t_start = std::min(time, s.t_end);
  if (s.contact) {
    s.contact->set_time(s.t_start, [&](Id id, double tt) { return s.load_value(id, tt); });
    s.contact->commit(s.x.data());  // friction's slip measured from this state
    if (friction) s.contact->take_friction_from(*friction);  // and the forces it carried
  }
  s.assembled = false;
  s.factor_valid = false;
}

}  // namespace seatfe::solve
