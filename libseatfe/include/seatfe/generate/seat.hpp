#pragma once
// The reconfigurable seat of the experiment (docs/theory/seat.md): seat pan and backrest foam
// cushions on fixed rigid plates, a rigid foot support, each with its local frame, friction and
// pressure mat. Built from parameters into a Model; the body comes later (attach_body).
#include <optional>
#include <vector>

#include "seatfe/measure/pressure_map.hpp"
#include "seatfe/measure/support_forces.hpp"
#include "seatfe/mesh/model.hpp"

namespace seatfe::generate {

/// MAT_57 foam of one cushion (docs/reference/experiment.md: HU 0.65, SHAPE 8 seat pan / 5
/// backrest).
struct FoamSpec {
  Curve curve;  ///< nominal stress (MPa) vs strain, e.g. io::read_foam_curve of data/foam
  double stress_scale = 1.15;  ///< on the curve's stress (the reference study's factor)
  double hu = 0.65;
  double shape = 8.0;
  double density = 5e-11;  ///< t/mm^3 (50 kg/m^3, docs/reference/physics.md)
  /// Tension modulus E, MPa; 0: the scaled curve's initial slope (SE-2).
  double tension_modulus = 0.0;
  double damp = 0.0;
};

/// A cushion block: length along the support's local in-plane axis (seat pan: x forward;
/// backrest: up the backrest), width laterally, thickness along its normal.
struct CushionSpec {
  double length = 609.6, width = 609.6, thickness = 50.0;  ///< mm (the pressure-mat size)
  double element_size = 12.7;                              ///< in plane, mm
  int thickness_divisions = 4;                             ///< 12.5 mm through 50 mm
  int elform = 1;  ///< 1: one-point hexahedra with hourglass control; 2: fully integrated
  FoamSpec foam;
  double friction = 0.1;  ///< body-cushion Coulomb coefficient (docs/reference/experiment.md)
};

/// The rigid, fixed foot support: a finite plane.
struct FootSupportSpec {
  double x = 800.0;                      ///< centre, forward of the seat reference point O, mm
  double z = -450.0;                     ///< centre, height above O (negative: below), mm
  double angle_deg = 0.0;                ///< tilt: front edge raised by this angle
  double length = 400.0, width = 600.0;  ///< mm
  double friction = 0.4;                 ///< foot-foot support (docs/reference/experiment.md)
};

/// Seat reference point O = (0, 0, 0): the rear edge of the seat pan's top surface, where the
/// backrest's front surface meets it. Global x forward, y left, z up.
struct SeatSpec {
  double spa_deg = 0.0;      ///< seat pan angle, front edge raised
  double sp2ba_deg = 100.0;  ///< seat pan to backrest angle
  std::optional<CushionSpec> seat_pan = CushionSpec{};
  std::optional<CushionSpec> backrest = CushionSpec{};
  std::optional<FootSupportSpec> foot_support = FootSupportSpec{};
  Id first_id = 9000;  ///< parts, materials, sections, sets, curves numbered from here
  Id first_node_id = 9000000, first_element_id = 9000000;
};

/// One built cushion: its part, frame and mat.
struct Cushion {
  measure::Support support = measure::Support::SeatPan;
  Id part_id = 0;
  Id top_segment_set = 0;       ///< the cushion's top (body-side) faces
  double tilt_deg = 0.0;        ///< local frame angle (MS-1)
  Vec3 ex = Vec3::UnitX();      ///< local x (seat pan: forward; backrest: its normal)
  Vec3 ez = Vec3::UnitZ();      ///< local z
  Vec3 normal = Vec3::UnitZ();  ///< outward normal of the top surface
  measure::MatPlacement mat;
  std::vector<int> bottom_nodes;  ///< fixed (the rigid plate)
  double friction = 0.1;
};

struct Seat {
  SeatSpec spec;
  std::vector<Cushion> cushions;  ///< seat pan first when present, then backrest
  std::optional<Id> foot_wall;    ///< rigid wall id of the foot support
  double foot_tilt_deg = 0.0;
  measure::SupportTilts tilts() const;
  const Cushion* find(measure::Support s) const;
};

/// Appends the seat to `model`: cushion parts (hexahedra, foam), their bottom SPCs, top
/// segment sets and the foot support's rigid wall (no slave nodes until attach_body). Throws
/// InputError naming the parameter when a spec is impossible (sizes <= 0, angles out of range,
/// an empty foam curve, ids that collide with the model's).
Seat add_seat(Model& model, const SeatSpec& spec);

/// The seat alone as a model (to write as a keyword deck).
Model build_seat_model(const SeatSpec& spec, Seat* seat = nullptr);

/// What touches the seat: the body's surface, and the nodes the foot support stops.
struct BodyContact {
  SurfaceRef surface;    ///< the body's skin (slave side of the cushion contacts)
  Id foot_node_set = 0;  ///< 0: no foot support contact
  /// SFS = SFM of the cushion contacts: 10 makes SLSFAC x SFS = 1, so the body sinks into
  /// the foam by about p h / K (2 mm under 10 kPa), not ten times that (seat.md, SE-3)
  double slsfac_scale = 10.0;
};

/// Adds a contact per cushion (body slave, cushion master, friction from the cushion spec) and
/// gives the foot wall its slave nodes. Returns the links for measure::seat_forces.
std::vector<measure::SupportLink> attach_body(Model& model, const Seat& seat,
                                              const BodyContact& body);

}  // namespace seatfe::generate
