#pragma once
// The seated adult body (docs/theory/body.md, BD-4..8): rigid bones (pelvis with the ischial
// tuberosities, femurs, shanks with feet, lumbar spine, ribcage with the scapula region, head
// and neck, upper arms, forearms with hands) inside Neo-Hookean flesh meshed with tetrahedra,
// joined by 6-DOF joints, built from body dimensions in the seated posture of a seat.
#include <array>
#include <string>
#include <vector>

#include "seatfe/generate/anthropometry.hpp"
#include "seatfe/generate/seat.hpp"
#include "seatfe/mesh/model.hpp"

namespace seatfe::generate {

/// One joint's spring and damper (a MAT_066 discrete beam, rigid.md RB-5): translational N/mm
/// and N s/mm, the same on the three axes; rotational N mm/rad and N mm s/rad, k_rot about the
/// lateral axis (global y: flexion and extension) and k_rot_off about the other two (global x
/// and z: lateral bending and axial twist; 0: k_rot as well).
struct JointSpec {
  double k_trans = 5000.0, c_trans = 0.0;
  double k_rot = 6.0e4, c_rot = 0.0;
  double k_rot_off = 0.0;
};

/// Every default is documented with its reason in docs/theory/body.md (BD-6, BD-7); the values
/// calibrated on SPA0 / SPA10 come from data/calibration/seatfe_calibration.toml.
struct BodySpec {
  Anthropometry dims;
  double flesh_c10 = 0.0016;  ///< MPa (mu = 3.2 kPa; the calibrated value, data/calibration)
  double flesh_pr = 0.49;
  /// the flesh tetrahedra's ELFORM: 10 (one-point tet4) or 13 (nodal pressure, elements.md EL-17)
  int flesh_elform = 10;
  NeoHookean::Form flesh_form = NeoHookean::Form::Decoupled;
  /// On the flesh of the head, neck and arms (no seat contact, nothing measured there): the
  /// skin and fascia that hold a limb's shape, lumped (BD-7)
  double limb_flesh_scale = 5.0;
  double fine_size = 10.0;    ///< mm: under the ITs, buttocks, thighs, back against the backrest
  double coarse_size = 24.0;  ///< mm: the rest of the trunk and thighs
  double limb_size = 32.0;    ///< mm: head, arms, shanks and feet
  double facet_distance = 1.0;
  double release_gap = 3.0;      ///< mm: the skin's clearance from cushions and foot support
  double backrest_gap = -1.0;    ///< mm: the back's clearance from the backrest (< 0: release_gap)
  double knee_angle_deg = 20.0;  ///< the shank forward of the seat-pan normal (one posture)
  /// on the thigh circumference that sets the seated thigh section's half-width (BD-4); tuned
  /// on the seat pan's contact area (data/calibration, study.md ST-4), 1: the ellipse of the
  /// circumference and the thigh clearance
  double thigh_girth_scale = 1.0;
  /// mm: the abdomen's back (and the lumbar spine) this far in front of the chest's, so the
  /// lower back clears the backrest by that much more than the upper back at release (BD-4)
  double lumbar_setback = 0.0;
  /// mm: the smooth-union width between the two cheeks (the gluteal cleft's; BD-4), the flesh's
  /// 25 mm elsewhere; < 0: the same 25 mm (times the breadth scale) as the other junctions
  double cleft_blend = -1.0;
  /// The abdominal cavity (BD-12): an ellipsoid of fluid inside the abdomen's flesh, its
  /// surface a *AIRBAG_LINEAR_FLUID of bulk modulus cavity_bulk (MPa); false: solid flesh.
  bool abdominal_cavity = false;
  double cavity_bulk = 20.0;
  /// mm: the flesh on the pelvis within this distance of an IT apex slides on the bone
  /// (frictionless, the normal gap held: the reference model's sliding interface, BD-9);
  /// 0: every flesh node on a bone moves with it
  double it_sliding_radius = 40.0;
  /// on the sliding interface's penalty (SFS, SFM), as the cushions' contacts (SE-3)
  double it_sliding_penalty_scale = 10.0;
  /// mm: Neo-Hookean membrane skin on the body's exterior (the reference model's 1 mm shells,
  /// docs/reference/experiment.md; BD-10); 0: none. Its mass is taken out of each segment's flesh
  /// and bone, so the segment masses stay exact.
  double skin_thickness = 1.0;
  double skin_c10 =
      0.004;  ///< MPa: skin C10 4 kPa (Gefen group's buttock model, docs/reference/physics.md)
  double skin_density = 1.03e-9;  ///< t/mm^3: 1030 kg/m^3 (docs/reference/physics.md)
  JointSpec spine, neck, hip, knee, shoulder, elbow;
  Id first_id = 100;  ///< parts, materials and sets from here
  Id first_node_id = 1, first_element_id = 1;
  unsigned seed = 1;
  BodySpec();
};

/// The body segments: a rigid bone and the flesh around it.
enum class Segment {
  Pelvis,
  Lumbar,
  Thorax,
  HeadNeck,
  FemurL,
  FemurR,
  ShankL,
  ShankR,
  UpperArmL,
  UpperArmR,
  ForearmL,
  ForearmR
};
inline constexpr int kSegments = 12;
const char* to_string(Segment s);

struct BodySegment {
  Segment segment = Segment::Pelvis;
  std::string group;  ///< the mass-share group: "head", "trunk", "left upper limb", ...
  Id bone_part = 0, flesh_part = 0;
  Id skin_part = 0;      ///< its skin's membranes (0: no skin, BD-10)
  double mass_kg = 0.0;  ///< bone, flesh and skin
  double density = 0.0;  ///< t/mm^3, the same for its bone and flesh
  std::size_t bone_elements = 0, flesh_elements = 0, skin_elements = 0;
  double skin_area = 0.0;  ///< mm^2, reference
  double skin_kg = 0.0;    ///< the skin's mass, rho t A (part of mass_kg)
};

struct BodyJoint {
  std::string name;  ///< "L5-S1", "left hip", ...
  Segment a = Segment::Pelvis, b = Segment::Pelvis;
  Vec3 position = Vec3::Zero();
  Id beam_id = 0, beam_part = 0;
};

/// Where the body sits: the seat's angles and the foot support's tilt (the one posture).
struct BodyPosture {
  double spa_deg = 0.0, sp2ba_deg = 100.0;
  double foot_angle_deg = 0.0;
};

struct Body {
  std::vector<BodySegment> segments;  ///< in Segment order
  std::vector<BodyJoint> joints;
  std::vector<Id> flesh_parts, bone_parts;
  Id part_set = 0;                  ///< every body part: the skin is its exterior
  Id foot_node_set = 0;             ///< skin nodes of the soles
  std::array<Vec3, 2> it_apex{};    ///< lowest points of the left and right ITs, global, mm
  double tissue_under_it_mm = 0.0;  ///< vertical, skin to IT apex, before loading
  Id it_sliding_contact = 0;        ///< the tiebreak contact of the sliding interface (0: none)
  std::size_t it_sliding_nodes = 0, it_sliding_faces = 0;  ///< flesh nodes split, its triangles
  double pan_length_mm = 0.0;    ///< the seat pan's front edge 40 mm behind the knee hollow
  FootSupportSpec foot_support;  ///< placed under the soles at the release gap
  /// the posture's turn (the seat pan's frame to global) and the placement's shift after it
  /// (BD-8): a point p of the body's own frame is built at pan_to_global p + placement_shift
  Mat3 pan_to_global = Mat3::Identity();
  Vec3 placement_shift = Vec3::Zero();
  double mass_kg = 0.0;
  std::size_t nodes = 0, elements = 0;
  double min_quality = 0.0;  ///< the worst tetrahedron (tet_quality)
  Id cavity = 0;             ///< the abdominal cavity's id (0: none, BD-12)
  double cavity_volume_mm3 = 0.0;
  std::size_t cavity_faces = 0;
  double mesh_seconds = 0.0;
};

/// Builds the body in the posture, meshes it and appends it to `model` (which must not yet
/// hold the body's ids). Throws InputError for impossible specs (sizes, angles) and
/// std::runtime_error when a bone got no element (a mesh too coarse for it).
Body add_body(Model& model, const BodySpec& spec, const BodyPosture& posture);

/// The seat that goes with the body: the spec's angles, seat pan length and foot support set
/// from the body (front edge 40 mm behind the knee hollow, the soles at the release gap).
SeatSpec seat_for_body(const SeatSpec& base, const Body& body);

}  // namespace seatfe::generate
