#pragma once
// Contact definitions as plain model data: segment and part sets, contact interfaces
// (*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE and its _TIEBREAK form) and rigid walls (*RIGIDWALL_*).
// Semantics: docs/theory/contact.md.
#include <array>
#include <string>
#include <vector>

#include "seatfe/core/types.hpp"

namespace seatfe {

/// *SET_SEGMENT: element faces given by 3 or 4 node indices (a triangle repeats its third node).
struct SegmentSet {
  Id id = 0;
  std::string title;
  std::vector<std::array<int, 4>> segments;
  bool operator==(const SegmentSet&) const = default;
};

/// *SET_PART_LIST.
struct PartSet {
  Id id = 0;
  std::string title;
  std::vector<Id> parts;
  bool operator==(const PartSet&) const = default;
};

/// Which surface a contact side is (SSTYP / MSTYP): its exterior element faces.
struct SurfaceRef {
  enum class Kind { SegmentSet = 0, PartSet = 2, Part = 3 };
  Kind kind = Kind::Part;
  Id id = 0;
  bool operator==(const SurfaceRef&) const = default;
};

/// How penetrations found before the first step are treated (IGNORE on optional card C).
enum class InitialPenetration {
  PushOut,   ///< IGNORE = 0: the harness moves the slave nodes onto the surface before solving
  Baseline,  ///< IGNORE = 1: the initial penetration is the zero of the penalty law
};

/// *CONTACT_AUTOMATIC_SURFACE_TO_SURFACE(_TIEBREAK): two-way penalty contact.
struct ContactInterface {
  Id id = 0;  ///< CID (_ID option) or its position in the deck
  std::string title;
  SurfaceRef slave, master;
  double fs = 0.0, fd = 0.0;  ///< static and dynamic friction coefficients
  double dc = 0.0;            ///< exponential decay coefficient, s/mm
  double sfs = 1.0, sfm = 1.0;
  int soft = 0;                ///< 0: segment-stiffness penalty; 1: also the time-step based one
  double sofscl = 0.1;         ///< scale of the SOFT = 1 stiffness
  bool tiebreak = false;       ///< _TIEBREAK with OPTION 4: normal gap held, sliding allowed
  double tie_tolerance = 0.0;  ///< nodes within this distance at t = 0 are tied (0: automatic)
  InitialPenetration initial = InitialPenetration::PushOut;
  bool operator==(const ContactInterface&) const = default;
};

/// *RIGIDWALL_PLANAR and *RIGIDWALL_GEOMETRIC_FLAT/_SPHERE(_MOTION): a rigid surface the slave
/// nodes cannot enter, moved along a direction by a curve.
struct RigidWall {
  enum class Shape { Plane, FlatFinite, Sphere };
  Id id = 0;  ///< position in the deck (1-based)
  Shape shape = Shape::Plane;
  Id node_set = 0;  ///< slave nodes; 0: every node
  Vec3 tail = Vec3::Zero();
  Vec3 head = Vec3::UnitZ();  ///< plane: outward normal from tail to head
  double friction = 0.0;      ///< FRIC: 0 frictionless, < 1 Coulomb
  Vec3 edge = Vec3::UnitX();  ///< FlatFinite: direction of the L edge
  double len_l = 0.0, len_m = 0.0;
  double radius = 0.0;  ///< Sphere
  Id motion_curve = 0;  ///< 0: fixed wall
  int motion_kind = 1;  ///< OPT: 0 velocity, 1 displacement along motion_dir
  Vec3 motion_dir = Vec3::UnitZ();
  double stiffness_scale = 1.0;  ///< RWKSF
  bool operator==(const RigidWall&) const = default;
};

}  // namespace seatfe
