#pragma once
// Every contact of a model: the two-way penalty interfaces (with Coulomb friction and the
// tiebreak-like sliding interface) and the rigid walls, evaluated at the current configuration
// for either solver. Theory: docs/theory/contact.md. Embree stays behind this header.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "seatfe/contact/surface.hpp"
#include "seatfe/mesh/model.hpp"

namespace seatfe::contact {

enum class Scheme { Explicit, Implicit };

struct ContactOptions {
  Scheme scheme = Scheme::Explicit;
  double dt0 = 0.0;  ///< explicit: the initial time step, for SOFT = 1 and rigid walls (CT-4)
  /// implicit: multiplies the SOFT = 0 stiffness (CT-4); the penetration is about
  /// p h / (SLSFAC scale K). Stiffer penalties (10, 100) did not converge reliably with the
  /// approximate contact tangent on the verification problems (contact.md, CT-4).
  double implicit_scale = 1.0;
  /// implicit: width of the quadratic start of the penalty law over the segment size (CT-6)
  double smoothing = 0.01;
  bool embree = true;  ///< false: brute-force search (the test oracle)
  /// the gap and the force along the master normal interpolated from its nodes' normals
  /// (continuous across facet edges, CT-2a; the quasi-static solver's choice); false: each
  /// facet's own normal (the explicit solver's: with the interpolated normal the default seated
  /// body inverted a flesh element at 0.67 s)
  bool smooth_normals = false;
  /// augment() also on deformable pairs (off: their faceted surfaces stall Newton, CT-11)
  bool augment_deformable = false;
  /// friction's stick stiffness k_t over the normal penalty k (CT-5): 1 in the explicit scheme;
  /// the quasi-static path softens it so small tangential motions stick elastically (CT-5a)
  double tangential_scale = 1.0;
};

/// One stiffness entry d f_contact / d x, negated (a stiffness), on dofs 3 node + k.
struct StiffnessEntry {
  int row, col;
  double value;
};

/// Resultants of one interface or rigid wall after the last evaluation (global frame).
struct InterfaceResult {
  std::string kind;  ///< "contact" or "rigid_wall"
  Id id = 0;
  Vec3 force_on_slave = Vec3::Zero();   ///< N, sum of contact forces on the slave side
  Vec3 force_on_master = Vec3::Zero();  ///< N, on the master side (the wall for rigid walls)
  int active_nodes = 0;                 ///< node-surface pairs carrying force
  int sliding_nodes = 0;                ///< of those, at the friction limit
  double max_penetration = 0.0;         ///< mm, beyond the baseline
  long searched_nodes = 0;              ///< slave nodes searched (far nodes skip the search, CT-3)
  long near_nodes = 0;  ///< slave nodes over a facing master segment within the radius
};

/// Energy terms of one cycle of the rigid-wall constraint (CT-12), N mm: the walls' work on
/// the nodes (their forces at t^n over the half intervals beside it) and the change the
/// velocity corrections make to the kinetic energy at t^n and to sum m |v^{n+1/2}|^2 (what
/// mass damping dissipates is proportional to it).
struct WallConstraintWork {
  double work = 0.0;
  double kinetic_change = 0.0;
  double mv2_change = 0.0;
};

/// Nodal contact forces and pressures on one surface (CT-8).
struct SurfaceLoad {
  Id interface_id = 0;
  std::string side;  ///< "slave" or "master"
  const Surface* surface = nullptr;
  std::vector<double> node_force;     ///< 3 per surface node, N
  std::vector<double> node_pressure;  ///< MPa, compression positive
  std::vector<double> segment_pressure;
};

/// The nodes a rigid wall pushes at its last evaluation (penalty) or cycle (constraint, CT-12)
/// with the wall's force on each and the normal pressure: the force along the wall normal
/// over the node's facing area (CT-8).
struct WallLoad {
  Id wall_id = 0;
  std::vector<int> nodes;             ///< model node indices
  std::vector<double> node_force;     ///< 3 per node, N, on the node
  std::vector<double> node_pressure;  ///< MPa, compression positive
};

/// A penetration found in the reference configuration.
struct InitialPenetration {
  std::string where;  ///< "contact 1 (slave on master)" or "rigid wall 2"
  Id node_id = 0;
  double depth = 0.0;  ///< mm
};

class ContactSystem {
 public:
  /// mass: lumped nodal masses (explicit stiffness rules). Throws InputError.
  ContactSystem(const Model& model, const std::vector<double>& mass, ContactOptions options);
  ~ContactSystem();
  ContactSystem(const ContactSystem&) = delete;
  ContactSystem& operator=(const ContactSystem&) = delete;

  bool empty() const;

  /// Wall seconds spent since construction in two parts of evaluate(), for the benchmarks:
  /// updating the search structures to the coordinates, and adding the pairs' forces and
  /// stiffness to the caller's arrays (serial, CT-3).
  struct Costs {
    double refit_s = 0.0;
    double assembly_s = 0.0;
  };
  Costs costs() const;
  /// The friction forces of `other` (a contact system of the same model, e.g. an explicit
  /// solver's) as this one's committed ones, so a quasi-static solve started from that state
  /// keeps the tangential loads it carried (QS-9). Call after commit(). Throws InputError when
  /// the two do not belong to the same model.
  void take_friction_from(const ContactSystem& other);

  /// Moves the rigid walls to time t; `curve(id, t)` gives a curve's value on the solver's
  /// time axis (velocity walls are integrated in time).
  void set_time(double t, const std::function<double(Id, double)>& curve);

  /// Adds the contact forces at coordinates x (3 per node) to f. dt: the time (or load) step
  /// since the last commit, for the friction's slip rate. With K, appends the stiffness's
  /// symmetric part; with K_rest, the non-symmetric rest (sliding friction, CT-10), to be
  /// applied as it is.
  void evaluate(const double* x, double dt, std::vector<double>& f,
                std::vector<StiffnessEntry>* K = nullptr,
                std::vector<StiffnessEntry>* K_rest = nullptr);

  /// Explicit rigid walls by the constraint method (*CONTROL_CONTACT RWPNAL >= 0, contact.md
  /// CT-12): the nodes flagged here (one flag per model node) are kept on the walls'
  /// surfaces kinematically instead of by penalty springs. Others (rigid-body and prescribed
  /// nodes) stay penalty nodes.
  void set_wall_constraint(const std::vector<char>& node_ok);
  /// One explicit cycle of the constraint method at the walls' positions of the last
  /// set_time (t^{n+1}): x holds the coordinates at t^n, v the predicted velocities
  /// v^{n+1/2}, v_old v^{n-1/2}. Every flagged node whose predicted position x + dt v lies
  /// behind a wall gets the velocity change that puts it back on the wall along the wall
  /// normal (on the free dofs: those with inv_mass[d] > 0, the solver's inverse masses), and
  /// Coulomb friction limits the tangential change to mu times the normal one (stick below
  /// it); v is corrected in place. dtavg: what
  /// a force f at t^n adds to v^{n+1/2} per unit f / m (the mean of dt and dt_prev, times the
  /// damping and relaxation factors); the wall's force is m dv / dtavg. The walls' forces
  /// join results() at the next evaluate().
  WallConstraintWork constrain_walls(double dt, double dt_prev, double dtavg, const double* x,
                                     const double* v_old, double* v,
                                     const std::vector<double>& inv_mass);
  /// Accepts the friction state of the last evaluation (explicit: every cycle; implicit: a
  /// converged step) with x as the new reference for slip.
  void commit(const double* x);

  /// on: a slave node keeps the master facet its last search found in later evaluations, as
  /// long as it stays within the search radius and over that facet (past its edge by at most
  /// 1e-3 of its size), so the residual does not switch between facets that tie at an edge
  /// within a Newton solve (CT-2b; the quasi-static solver holds them through each load step).
  /// Every call forgets what was held: the next evaluation searches every node again.
  void hold_pairs(bool on);

  /// Augmented-Lagrangian (Uzawa) update for the implicit scheme: every pair's penetration
  /// offset grows by its penetration, o <- max(0, o + delta), so the next solve carries the
  /// same force at a smaller penetration (CT-11). Returns the largest penetration before it.
  double augment();
  /// The offsets back to what they were before the last augment() (a round that did not
  /// converge is dropped, CT-11).
  void undo_augment();
  /// Work done on the model by the moving rigid walls up to the last commit, N mm (EX-10).
  double wall_work() const;
  /// Mean penalty stiffness of a slave node with its full area, N/mm (a scale, QS-6).
  double typical_stiffness() const;
  /// The smallest segment size of any contact surface, mm (a scale for gap tolerances).
  double length_scale() const;

  /// Bound on the squared frequency of the penalty springs of the last evaluation (EX-2).
  double max_frequency_sq() const;
  /// Per node, the Gershgorin row sum of the penalty springs of the last evaluation, N/mm.
  std::vector<std::pair<int, double>> spring_rows() const;
  /// New nodal masses for the frequency bound (explicit mass scaling, explicit.md EX-12).
  void set_masses(const std::vector<double>& mass);
  /// Nodes (flag per model node) whose springs the caller bounds itself and
  /// max_frequency_sq() leaves out: rigid-body nodes, which move with their body's mass and
  /// inertia, not with their own lumped mass (CT-4).
  void exclude_from_frequency(std::vector<char> nodes);

  /// Per interface and rigid wall, at the last evaluation (valid until the next one).
  const std::vector<InterfaceResult>& results() const;
  /// Nodal forces and pressures per surface for the last evaluation (deformable interfaces).
  std::vector<SurfaceLoad> surface_loads() const;
  /// Nodal forces and pressures of every rigid wall (one entry per wall, model order).
  std::vector<WallLoad> wall_loads() const;
  const std::vector<InitialPenetration>& initial_penetrations() const;
  /// "contact 2: 14 of 30 nodes sliding" for every interface with sliding nodes (messages).
  std::string sliding_summary() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Moves penetrating slave nodes onto the master surface for every interface that asks for it
/// (IGNORE = 0), before any solver is built. Returns what was moved.
std::vector<InitialPenetration> push_out_initial_penetrations(Model& model);

}  // namespace seatfe::contact
