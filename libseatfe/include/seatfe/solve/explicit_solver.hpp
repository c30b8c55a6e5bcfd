#pragma once
// Explicit central-difference integrator with lumped mass, mass-proportional damping,
// dynamic relaxation and energy bookkeeping. Theory: docs/theory/explicit.md.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "seatfe/contact/contact_system.hpp"
#include "seatfe/element/membrane.hpp"
#include "seatfe/element/solid_block.hpp"
#include "seatfe/mesh/model.hpp"
#include "seatfe/rigid/rigid_body.hpp"
#include "seatfe/solve/observer.hpp"

namespace seatfe::solve {

struct ExplicitOptions {
  int threads = 0;                   ///< 0: OpenMP default
  double progress_interval_s = 0.5;  ///< wall seconds between progress reports
  int dt_update_cycles = 10;         ///< stable step re-estimated every N cycles
  long max_cycles = 0;               ///< 0: unlimited (ENDCYC)
  /// Dynamic relaxation that has not converged stops after this many cycles (explicit.md,
  /// EX-8): DRTERM defaults to 1e28, so without a bound it would run without end.
  long max_dr_cycles = 1000000;
  /// Mass damping D x sqrt(m / (m + added)), m the model's mass: with selective mass scaling
  /// a mode's damping ratio stays what D was chosen for (explicit.md, EX-12)
  bool damping_follows_added_mass = false;
};

/// Force on the model from the supports of one set (global frame), N.
struct SetReaction {
  std::string kind;  ///< "spc" or "prescribed_motion"
  Id set_id = 0;     ///< 0 for per-node SPCs
  Vec3 force = Vec3::Zero();
};

/// Where a run's wall time went, for the benchmarks (bench/study_cost.cpp; explicit.md EX-14,
/// quasi_static.md QS-10): seconds and counts, each the run's total.
struct RunProfile {
  // the explicit solver's cycles
  double elements_s = 0.0;       ///< internal forces: element blocks, membranes, bodies and joints
  double contact_s = 0.0;        ///< contact and rigid walls (RunResult::contact_wall_s)
  double contact_refit_s = 0.0;  ///< of contact_s: the search structures' updates
  double contact_assembly_s = 0.0;  ///< of contact_s: the pairs' forces into the vector (serial)
  double step_s = 0.0;              ///< stable-step estimates and mass scaling (EX-12)
  double report_s = 0.0;  ///< the feedback curves (EX-13) and the observer's progress and output
  // the quasi-static solver's Newton iterations
  long residuals = 0;             ///< residual evaluations (line-search trials included)
  long tangents = 0;              ///< of them, those that assembled the tangent
  double residual_s = 0.0;        ///< all residual evaluations, their tangents and contact included
  double tangent_s = 0.0;         ///< of residual_s: the element tangents
  double tangent_map_s = 0.0;     ///< of residual_s: the tangent's map onto the equations
  double newton_contact_s = 0.0;  ///< of residual_s: contact forces and stiffness
  long factorisations = 0;
  double factor_s = 0.0;  ///< numeric factorisations with their symbolic analyses
  long solves = 0;        ///< preconditioner solves (one or more per Newton step)
  double solve_s = 0.0;
};

struct RunResult {
  bool ok = true;
  bool cancelled = false;  ///< stopped because the observer asked (ok is false)
  std::string error;       ///< solver failure message (element, part, time)
  std::string note;        ///< ok, with a caveat (e.g. an augmented-Lagrangian round dropped)
  double time = 0.0;       ///< final simulation time
  long cycles = 0;
  double dt = 0.0;  ///< last time step
  Energies energy;
  std::vector<SetReaction> reactions;
  std::vector<contact::InterfaceResult> contacts;  ///< per interface and rigid wall, at the end
  bool dr_converged = false;
  long dr_cycles = 0;
  double wall_s = 0.0;
  double contact_wall_s = 0.0;  ///< of wall_s: contact search and forces (rigid walls included)
  RunProfile profile;           ///< of wall_s: the phases' shares
};

class ExplicitSolver {
 public:
  /// Validates the model and builds the element blocks; throws InputError.
  ExplicitSolver(const Model& model, ExplicitOptions options = {});
  ~ExplicitSolver();
  ExplicitSolver(const ExplicitSolver&) = delete;
  ExplicitSolver& operator=(const ExplicitSolver&) = delete;

  /// Runs dynamic relaxation (if the model asks for it) and the transient to END_TIME.
  /// A solver failure returns ok = false with the last good state kept in state().
  RunResult run(Observer* observer = nullptr);

  /// Starts the run from displacements u (3 per node) at rest instead of the reference state:
  /// a state mapped from another model (study.md ST-13). The rigid bodies take the rigid motion
  /// that fits their nodes best (rigid.md RB-11), and their nodes follow it exactly. Call it
  /// before run(); throws InputError when u's size is not the model's.
  void start_from(const std::vector<double>& u);

  /// A curve set by feedback from the state (a servo, e.g. a support that a subject adjusts;
  /// explicit.md EX-13): `value` is called after every cycle with the time reached, and the
  /// curve takes the value it returns from the next cycle on, in place of its points; before
  /// the first call, the curve's points at t = 0. Throws std::invalid_argument for a curve the
  /// model does not have.
  using CurveFeedback = std::function<double(double t, const ExplicitSolver&)>;
  void add_curve_feedback(Id curve, CurveFeedback value);

  /// Stable time step of the current configuration.
  double stable_dt() const;
  /// Mass added by selective mass scaling (Controls::dt2ms), tonne; 0 without it.
  double added_mass() const;

  const std::vector<double>& displacement() const;
  const std::vector<double>& velocity() const;
  const std::vector<double>& lumped_mass() const;  ///< one per node
  const std::vector<element::SolidBlock>& blocks() const;
  /// The membrane triangles of the model's shells, in shell order (elements.md, EL-M1).
  const element::Membranes& membranes() const;
  /// Integration-point history of block k (foam Wmax).
  const std::vector<double>& history(std::size_t k) const;
  /// Every block's history, in block order (QuasiStaticSolver::start_from takes it).
  const std::vector<std::vector<double>>& histories() const;
  const Model& model() const;
  /// The model's contacts (nullptr when it has none): surface loads, initial penetrations.
  const contact::ContactSystem* contact() const;
  /// The rigid bodies (one per *MAT_RIGID part), in their current state.
  const std::vector<rigid::RigidBody>& rigid_bodies() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace seatfe::solve
