#pragma once
// Model: the plain data every builder and reader produces and every solver consumes.
// Units: mm, tonne, s, N, MPa. Nothing here knows about a solver or a file.
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "seatfe/core/types.hpp"
#include "seatfe/mesh/contact_definition.hpp"
#include "seatfe/mesh/curve.hpp"

namespace seatfe {

enum class ElementType { Tet4, Hex8 };
inline constexpr int nodes_per_element(ElementType t) { return t == ElementType::Tet4 ? 4 : 8; }
const char* to_string(ElementType t);

/// Solid formulation (from *SECTION_SOLID ELFORM).
enum class SolidFormulation {
  Reduced,  ///< hex8 one-point with hourglass control (ELFORM 1); tet4 one-point (ELFORM 10)
  Full,     ///< hex8 2x2x2 Gauss (ELFORM 2)
  /// tet4 one-point with the volumetric energy at the nodes (ELFORM 13; elements.md, EL-17)
  NodalPressure,
};

/// One element type and one part per block; connectivity holds node indices (not ids).
struct ElementBlock {
  ElementType type = ElementType::Hex8;
  Id part_id = 0;
  std::vector<Id> element_ids;
  std::vector<int> connectivity;  ///< nodes_per_element(type) indices per element
  std::size_t size() const { return element_ids.size(); }
  bool operator==(const ElementBlock&) const = default;
};

/// *ELEMENT_SHELL: a membrane triangle (nn 3) or quadrilateral (nn 4, two triangles 1-2-3 and
/// 1-3-4) of a part with a *SECTION_SHELL; node indices (docs/theory/elements.md, EL-M1).
struct ShellElement {
  Id id = 0;
  Id part_id = 0;
  std::array<int, 4> nodes{};
  int nn = 3;
  bool operator==(const ShellElement&) const = default;
};

/// *LOAD_SEGMENT_SET: a pressure p = sf * curve(t) on every segment of a set, following the
/// surface as it moves; a positive pressure pushes against the segment normal (right-hand rule
/// of N1 N2 N3: into a solid whose faces are numbered outward) (loads.md, LD-1).
struct PressureLoad {
  Id segment_set = 0;
  Id curve_id = 0;
  double sf = 1.0;
  bool operator==(const PressureLoad&) const = default;
};

/// *PART_INERTIA: a rigid part's mass, centre of mass and inertia tensor (global axes, about
/// the centre) given instead of computed from its elements (rigid.md, RB-9).
struct GivenInertia {
  Vec3 xc = Vec3::Zero();
  double mass = 0.0;
  Mat3 inertia = Mat3::Zero();
  bool operator==(const GivenInertia&) const = default;
};

struct Part {
  Id id = 0;
  std::string title;
  Id section_id = 0;
  Id material_id = 0;
  std::optional<GivenInertia> inertia;  ///< *PART_INERTIA
  Id hourglass_id = 0;                  ///< HGID: a *HOURGLASS (0: the section's control)
  Part() = default;
  Part(Id pid, std::string name, Id section, Id material,
       std::optional<GivenInertia> given = std::nullopt)
      : id(pid),
        title(std::move(name)),
        section_id(section),
        material_id(material),
        inertia(std::move(given)) {}
  bool operator==(const Part&) const = default;
};

/// *HOURGLASS: the stiffness-form hourglass control of one-point hexahedra (elements.md, EL-8)
/// with its own coefficient QM for the parts that name it.
struct Hourglass {
  Id id = 0;
  int ihq = 0;      ///< 0 (default), 4, 5 or 6: the stiffness forms
  double qm = 0.1;  ///< the coefficient
  bool operator==(const Hourglass&) const = default;
};

struct Section {
  Id id = 0;
  int elform = 1;
  double hourglass_coefficient = 0.1;  ///< QM, stiffness-form hourglass (docs/theory/elements.md)
  bool beam = false;                   ///< *SECTION_BEAM (ELFORM 6: discrete beam, a 6-DOF joint)
  bool shell = false;                  ///< *SECTION_SHELL: membrane elements (no bending)
  double thickness = 0.0;              ///< shells: T1, mm
  SolidFormulation formulation() const;
  bool operator==(const Section&) const = default;
};

/// Hooke's law in small strain; St. Venant-Kirchhoff in large deformation (*MAT_ELASTIC).
struct LinearElastic {
  double E = 0.0, nu = 0.0;
  bool operator==(const LinearElastic&) const = default;
};

/// Compressible Neo-Hookean (*MAT_HYPERELASTIC_RUBBER with C10 and PR, N = 0).
/// Stored as the deck writes it; mu = 2 C10 and K = 2 mu (1 + PR) / (3 (1 - 2 PR)).
struct NeoHookean {
  enum class Form {
    Decoupled,   ///< W = mu/2 (I1bar - 3) + K/2 (J - 1)^2 (LS-DYNA, CalculiX)
    Logarithmic  ///< W = mu/2 (I1 - 3) - mu ln J + lambda/2 (ln J)^2 (FEBio)
  };
  double c10 = 0.0;
  double pr = 0.0;
  Form form = Form::Decoupled;
  double mu() const { return 2.0 * c10; }
  double bulk() const { return 2.0 * mu() * (1.0 + pr) / (3.0 * (1.0 - 2.0 * pr)); }
  /// From shear and bulk moduli (materials.md, NH-0).
  static NeoHookean from_moduli(double mu, double K, Form form = Form::Decoupled) {
    return {0.5 * mu, (3.0 * K - 2.0 * mu) / (2.0 * (3.0 * K + mu)), form};
  }
  bool operator==(const NeoHookean&) const = default;
};

/// Low-density foam after LS-DYNA MAT_57 (*MAT_LOW_DENSITY_FOAM).
struct LowDensityFoam {
  double E = 0.0;      ///< tension modulus
  Id curve_id = 0;     ///< nominal stress vs nominal strain in compression (both positive)
  double tc = 1e20;    ///< tension cut-off
  double hu = 1.0;     ///< hysteretic unloading factor, 1 = none
  double beta = 0.0;   ///< decay constant (rate effects; only 0 supported)
  double damp = 0.0;   ///< viscous coefficient
  double shape = 1.0;  ///< shape factor for unloading (stress scale: the curve's SFO)
  bool operator==(const LowDensityFoam&) const = default;
};

/// *MAT_RIGID: the part is one rigid body (docs/theory/rigid.md). E and PR only matter for
/// contact stiffness. CON1 / CON2 (with CMO = 1): fixed translations / rotations in global axes.
struct RigidMaterial {
  double E = 0.0, nu = 0.0;
  int cmo = 0, con1 = 0, con2 = 0;
  bool operator==(const RigidMaterial&) const = default;
};

/// *MAT_LINEAR_ELASTIC_DISCRETE_BEAM (MAT_066): stiffness and damping per local axis r, s, t,
/// translational (N/mm, N s/mm) and rotational (N mm/rad, N mm s/rad). A joint (rigid.md, RB-5).
struct LinearDiscreteBeam {
  Vec3 tk = Vec3::Zero(), rk = Vec3::Zero();
  Vec3 td = Vec3::Zero(), rd = Vec3::Zero();
  /// *MAT_NONLINEAR_ELASTIC_DISCRETE_BEAM (MAT_067): per local axis (translations r s t, then
  /// rotations r s t) a curve of force (N) against displacement (mm) or moment (N mm) against
  /// rotation (rad) that replaces that axis's linear stiffness; 0: linear. A curve that
  /// steepens is a joint stop (rigid.md, RB-8).
  std::array<Id, 6> curve{};
  bool operator==(const LinearDiscreteBeam&) const = default;
};

struct Material {
  Id id = 0;
  std::string title;
  double density = 0.0;  ///< t/mm^3
  std::variant<LinearElastic, NeoHookean, LowDensityFoam, RigidMaterial, LinearDiscreteBeam> law;
  bool rigid() const { return std::holds_alternative<RigidMaterial>(law); }
  bool operator==(const Material&) const = default;
};

struct NodeSet {
  Id id = 0;
  std::string title;
  std::vector<int> nodes;  ///< node indices
  bool operator==(const NodeSet&) const = default;
};

/// Fixed translations on a node set or on single nodes (*BOUNDARY_SPC_SET / _NODE).
struct Spc {
  Id set_id = 0;              ///< 0 when given per node
  std::vector<int> nodes;     ///< node indices
  std::array<bool, 3> dof{};  ///< x, y, z fixed
  bool operator==(const Spc&) const = default;
};

/// *BOUNDARY_PRESCRIBED_MOTION_SET.
struct PrescribedMotion {
  enum class Kind { Velocity = 0, Acceleration = 1, Displacement = 2 };
  Id set_id = 0;
  std::vector<int> nodes;
  int dof = 3;  ///< 1, 2, 3 = x, y, z
  Kind kind = Kind::Displacement;
  Id curve_id = 0;
  double sf = 1.0;
  double death = 1e28, birth = 0.0;
  bool operator==(const PrescribedMotion&) const = default;
};

/// *LOAD_BODY_X/Y/Z: a base acceleration a(t) = sf * curve(t); the body force is -m a.
struct BodyLoad {
  int direction = 2;  ///< 0, 1, 2 = x, y, z
  Id curve_id = 0;
  double sf = 1.0;
  bool operator==(const BodyLoad&) const = default;
};

/// *LOAD_NODE_SET / *LOAD_NODE_POINT: a force sf * curve(t) on each node, along dof 1, 2, 3.
struct NodalLoad {
  Id set_id = 0;  ///< 0 when given per node
  std::vector<int> nodes;
  int dof = 3;
  Id curve_id = 0;
  double sf = 1.0;
  bool operator==(const NodalLoad&) const = default;
};

/// *ELEMENT_BEAM of a discrete-beam part: a joint between two nodes, each carried by a rigid
/// body (as an element node or an extra node).
struct BeamElement {
  Id id = 0;
  Id part_id = 0;
  int n1 = 0, n2 = 0;  ///< node indices
  bool operator==(const BeamElement&) const = default;
};

/// *CONSTRAINED_EXTRA_NODES_NODE / _SET: nodes carried by the rigid body of a part.
struct ExtraNodes {
  Id part_id = 0;
  Id set_id = 0;  ///< 0 when given per node
  std::vector<int> nodes;
  bool operator==(const ExtraNodes&) const = default;
};

/// *AIRBAG_LINEAR_FLUID without mass flow: a closed surface (a segment set, normals out of the
/// cavity) filled with a nearly incompressible fluid, p = K ln(V0 / V) (docs/theory/cavity.md).
struct Cavity {
  Id id = 0;
  Id segment_set = 0;
  double bulk = 0.0;  ///< K, MPa
  bool operator==(const Cavity&) const = default;
};

/// *BOUNDARY_PRESCRIBED_MOTION_RIGID: one dof of a rigid body follows sf * curve(t): DOF 1-3
/// translations of its centre, 5-7 rotations about the global axes through it; VAD 0 velocity,
/// 2 displacement (angle in rad) (docs/theory/rigid.md, RB-7).
struct RigidMotion {
  Id part_id = 0;
  int dof = 1;
  int vad = 2;
  Id curve_id = 0;
  double sf = 1.0;
  bool operator==(const RigidMotion&) const = default;
};

/// *CONSTRAINED_RIGID_BODIES: rigid part `slave` becomes part of the body of rigid part `master`.
struct MergedRigidBodies {
  Id master = 0, slave = 0;
  bool operator==(const MergedRigidBodies&) const = default;
};

/// *INITIAL_VELOCITY_GENERATION on a part (STYP 2): v = v0 + omega n x (x - xc).
struct InitialVelocity {
  Id part_id = 0;
  double omega = 0.0;  ///< rad/s about the axis through `centre` along `axis`
  Vec3 v = Vec3::Zero();
  Vec3 centre = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();
  bool operator==(const InitialVelocity&) const = default;
};

struct Controls {
  double end_time = 0.0;  ///< *CONTROL_TERMINATION ENDTIM
  long end_cycles = 0;    ///< *CONTROL_TERMINATION ENDCYC (0: none)
  double dt_init = 0.0;   ///< *CONTROL_TIMESTEP DTINIT (0: computed)
  double tssfac = 0.9;    ///< time-step scale factor
  double dt_max = 0.0;    ///< 0: no limit (from LCTM curve not supported)
  /// DT2MS < 0: explicit mass scaling of only the elements whose step is below |DT2MS|, the
  /// added mass without weight (explicit.md, EX-12); 0: none (DT2MS > 0 is not supported)
  double dt2ms = 0.0;
  double damping = 0.0;             ///< *DAMPING_GLOBAL VALDMP (1/s)
  Id damping_curve = 0;             ///< *DAMPING_GLOBAL LCID (0: constant)
  bool dynamic_relaxation = false;  ///< *CONTROL_DYNAMIC_RELAXATION IDRFLG != 0
  int dr_check_cycles = 250;        ///< NRCYCK
  double dr_tolerance = 1e-3;       ///< DRTOL, distortional kinetic energy ratio
  double dr_factor = 0.995;         ///< DRFCTR, velocity scale per cycle
  double dr_end_time = 1e28;        ///< DRTERM
  double dr_tssfac = 0.0;           ///< TSSFDR (0: use tssfac)
  double output_interval = 0.0;     ///< *DATABASE_BINARY_D3PLOT DT (0: start and end only)
  bool implicit = false;            ///< *CONTROL_IMPLICIT_GENERAL IMFLAG = 1: quasi-static
  double implicit_dt0 = 0.0;        ///< *CONTROL_IMPLICIT_GENERAL DT0, the first step
  double contact_slsfac = 0.1;      ///< *CONTROL_CONTACT SLSFAC, penalty scale (contact.md)
  /// *CONTROL_CONTACT RWPNAL, explicit rigid walls (contact.md, CT-12): >= 0 deformable nodes
  /// by the constraint method, rigid-body and prescribed nodes by penalty (scaled by RWPNAL
  /// when > 0); < 0 every node by penalty scaled by |RWPNAL|. Implicit: always penalty.
  double contact_rwpnal = 0.0;
  bool operator==(const Controls&) const = default;
};

/// A keyword that was read but not supported, kept so the user sees it listed.
struct SkippedKeyword {
  std::string keyword, where;
  bool operator==(const SkippedKeyword&) const = default;
};

/// LS-DYNA's constraint codes (NODE TC, MAT_RIGID CON1 / CON2): 0 none, 1 x, 2 y, 3 z, 4 x and
/// y, 5 y and z, 6 z and x, 7 all; the fixed global axes. Codes outside 0..7 give none.
std::array<bool, 3> constraint_code(int code);

struct Model {
  std::string title;
  std::vector<Id> node_ids;
  std::vector<Vec3> coords;  ///< reference coordinates, same order as node_ids
  std::vector<ElementBlock> blocks;
  std::vector<Part> parts;
  std::vector<Section> sections;
  std::vector<Material> materials;
  std::vector<Curve> curves;
  std::vector<NodeSet> node_sets;
  std::vector<Spc> spcs;
  std::vector<PrescribedMotion> motions;
  std::vector<BodyLoad> body_loads;
  std::vector<NodalLoad> nodal_loads;
  std::vector<PressureLoad> pressure_loads;
  std::vector<SegmentSet> segment_sets;
  std::vector<PartSet> part_sets;
  std::vector<ContactInterface> contacts;
  std::vector<RigidWall> rigid_walls;
  std::vector<InitialVelocity> initial_velocities;
  std::vector<BeamElement> beams;
  std::vector<ShellElement> shells;
  std::vector<ExtraNodes> extra_nodes;
  std::vector<MergedRigidBodies> merged_rigid_bodies;
  std::vector<Cavity> cavities;
  std::vector<RigidMotion> rigid_motions;
  std::vector<Hourglass> hourglasses;
  Controls controls;
  std::vector<SkippedKeyword> skipped;

  std::size_t num_nodes() const { return coords.size(); }
  std::size_t num_elements() const;
  const Part* find_part(Id id) const;
  const Section* find_section(Id id) const;
  const Material* find_material(Id id) const;
  const Curve* find_curve(Id id) const;
  const NodeSet* find_node_set(Id id) const;
  const SegmentSet* find_segment_set(Id id) const;
  const PartSet* find_part_set(Id id) const;
  const Hourglass* find_hourglass(Id id) const;
  /// True when the part's material is *MAT_RIGID.
  bool is_rigid_part(Id id) const;

  /// Checks every reference (parts, sections, materials, curves, node indices) and throws
  /// InputError naming the entity when one is broken.
  void validate() const;
  bool operator==(const Model&) const = default;

 private:
  void validate_elements() const;
  void validate_bodies() const;
  void validate_materials_and_curves() const;
  void validate_loads() const;
  void validate_sets_and_interfaces() const;
  /// Throws when an index of `v` is not a node's; `what` names the list.
  void check_node_list(const std::vector<int>& v, const std::string& what) const;
};

}  // namespace seatfe
