#pragma once
// The body's shape in its posture (docs/theory/body.md, BD-4): flesh and bone solids, the
// key points the assembly needs (joints, ITs, knee hollows, soles) and the size field.
#include <string>
#include <vector>

#include "implicit_shapes.hpp"
#include "seatfe/generate/body.hpp"

namespace seatfe::generate::detail {

struct Solid {
  enum class Kind { Capsule, Ellipsoid, RoundBox } kind = Kind::Capsule;
  Capsule capsule;
  Ellipsoid ellipsoid;
  RoundBox box;
  Segment segment = Segment::Pelvis;
  /// A point inside the solid (its centre or axis midpoint).
  Vec3 inside_point() const {
    switch (kind) {
      case Kind::Capsule:
        return 0.5 * (capsule.a + capsule.b);
      case Kind::Ellipsoid:
        return ellipsoid.centre;
      default:
        return box.centre;
    }
  }
  double eval(const Vec3& p) const {
    switch (kind) {
      case Kind::Capsule:
        return capsule.eval(p);
      case Kind::Ellipsoid:
        return ellipsoid.eval(p);
      default:
        return box.eval(p);
    }
  }
};

struct JointPoint {
  std::string name;
  Segment a, b;
  Vec3 position;
  const JointSpec* spec;
};

struct BodyShape {
  std::vector<Solid> flesh, bones;
  /// the abdominal cavity (BD-12): a hole in the flesh; none when its radii are zero
  Ellipsoid cavity{Vec3::Zero(), Mat3::Identity(), Vec3::Zero()};
  bool has_cavity() const { return cavity.radii.minCoeff() > 0.0; }
  double blend = 25.0;        ///< smooth-union width of the flesh solids, mm
  double cleft_blend = 25.0;  ///< the two cheeks' (flesh[0] and flesh[1]) between them, mm
  std::vector<JointPoint> joints;
  std::array<Vec3, 2> it_apex{};
  double tissue_under_it = 0.0;
  double knee_hollow_x = 0.0;       ///< along the seat pan from O
  Vec3 sole_centre = Vec3::Zero();  ///< on the foot support plane (release gap below the soles)
  Vec3 foot_normal = Vec3::UnitZ();
  Vec3 lo, hi;  ///< bounding box
  // size field data (seat-pan frame: x along the pan, z its normal; backrest s, t)
  Mat3 pan_to_global = Mat3::Identity();
  double fine_z = 0.0, fine_x = 0.0, fine_t = 0.0, fine_s = 0.0;
  double fine = 10.0, coarse = 24.0, limb = 32.0;
  Vec3 u_back = Vec3::UnitZ(), n_back = Vec3::UnitX();  ///< pan frame

  double flesh_value(const Vec3& p) const;
  /// 0 outside (and in the cavity), 1 flesh, 2 + segment inside a bone.
  int label(const Vec3& p) const;
  /// The flesh solid nearest inside: the segment a flesh point belongs to.
  Segment flesh_segment(const Vec3& p) const;
  double size(const Vec3& p) const;
};

BodyShape body_shape(const BodySpec& spec, const BodyPosture& posture);

}  // namespace seatfe::generate::detail
