// The body's shape in the seated posture from its dimensions (docs/theory/body.md, BD-4).
// Built in the seat-pan frame (x forward along the pan from O, z its normal, y left), then
// turned by the seat pan angle about the lateral axis through O; the feet are placed in the
// global frame with their soles parallel to the foot support.
#include "body_shape.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace seatfe::generate::detail {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Solid capsule(Segment s, const Vec3& a, const Vec3& b, double ra, double rb, double ra_lat = 0,
              double rb_lat = 0, const Vec3& lateral = Vec3::UnitY()) {
  Solid o;
  o.kind = Solid::Kind::Capsule;
  o.segment = s;
  o.capsule = {a, b, ra_lat > 0 ? ra_lat : ra, ra, rb_lat > 0 ? rb_lat : rb, rb, lateral};
  return o;
}

Solid ellipsoid(Segment s, const Vec3& c, const Mat3& axes, const Vec3& r) {
  Solid o;
  o.kind = Solid::Kind::Ellipsoid;
  o.segment = s;
  o.ellipsoid = {c, axes, r};
  return o;
}

Solid round_box(Segment s, const Vec3& c, const Mat3& axes, const Vec3& half, double round) {
  Solid o;
  o.kind = Solid::Kind::RoundBox;
  o.segment = s;
  o.box = {c, axes, half, round};
  return o;
}

bool is_limb(Segment s) {
  return s == Segment::HeadNeck || s == Segment::ShankL || s == Segment::ShankR ||
         s == Segment::UpperArmL || s == Segment::UpperArmR || s == Segment::ForearmL ||
         s == Segment::ForearmR;
}

}  // namespace

double BodyShape::flesh_value(const Vec3& p) const {
  // the cheeks first, with the cleft's own width; then the other solids (BD-4)
  double f = flesh.front().eval(p);
  for (std::size_t i = 1; i < flesh.size(); ++i)
    f = smooth_min(f, flesh[i].eval(p), i == 1 ? cleft_blend : blend);
  return f;
}

int BodyShape::label(const Vec3& p) const {
  if (flesh_value(p) >= 0.0) return 0;
  for (const auto& b : bones)
    if (b.eval(p) < 0.0) return 2 + static_cast<int>(b.segment);
  return has_cavity() && cavity.eval(p) < 0.0 ? 0 : 1;
}

Segment BodyShape::flesh_segment(const Vec3& p) const {
  double best = 1e300;
  Segment s = Segment::Pelvis;
  for (const auto& f : flesh) {
    const double v = f.eval(p);
    if (v < best) {
      best = v;
      s = f.segment;
    }
  }
  return s;
}

double BodyShape::size(const Vec3& p) const {
  // fine where the seat meets the body, graded to coarse at half the distance (BD-5)
  const Vec3 q = pan_to_global.transpose() * p;
  const double d_seat = std::max({q.z() - fine_z, q.x() - fine_x, 0.0});
  const double s = q.dot(u_back), t = q.dot(n_back);
  const double d_back = std::max({t - fine_t, s - fine_s, 0.0});
  // the soles against the foot support: 1.5 x fine within 40 mm of it
  const double d_foot = std::max((p - sole_centre).dot(foot_normal) - 40.0, 0.0);
  double cap = is_limb(flesh_segment(p)) ? limb : coarse;
  // within a radius of a capsule bone, cells of at most 2.5 radii: a thin bone (a small
  // person's, or one the posture turns across the cells) always gets cells of its own (BD-5)
  for (const Solid& b : bones)
    if (b.kind == Solid::Kind::Capsule) {
      const Capsule& c = b.capsule;
      const double r = std::min({c.ra, c.rb, c.ra_lat, c.rb_lat});
      if (2.5 * r < cap && c.eval(p) < r) cap = 2.5 * r;
    }
  return std::min({cap, fine + 0.5 * std::min(d_seat, d_back), 1.5 * fine + 0.5 * d_foot});
}

namespace {

/// The measures and key points the body's solids are placed by, in the pan frame (BD-4): the
/// pan along x, the backrest at beta up from it, the skin `g` clear of both.
struct Layout {
  Layout(const BodySpec& body, const BodyPosture& posture)
      : spec(body), A(body.dims), g(body.release_gap), beta(posture.sp2ba_deg * kDeg) {
    const Anthropometry ref;
    sl = A.stature_mm / ref.stature_mm;
    gl = A.hip_breadth_sitting / ref.hip_breadth_sitting;
    // backrest direction up its surface and its forward normal (seat.md, SE-1)
    ub = Vec3(std::cos(beta), 0.0, std::sin(beta));
    nb = Vec3(std::sin(beta), 0.0, -std::cos(beta));
    back_axes.col(0) = nb;  // columns: t (forward normal), y, s (up the backrest)
    back_axes.col(1) = Vec3::UnitY();
    back_axes.col(2) = ub;
    T = A.trunk_length;
  }
  /// the point s up the backrest, t in front of it, y to the left
  Vec3 st(double s, double t, double y) const { return Vec3(s * ub + t * nb + y * Vec3::UnitY()); }

  const BodySpec& spec;
  const Anthropometry& A;
  double sl = 1, gl = 1;  // scales of lengths, and of breadths and girths
  double g, beta, T = 0;
  Vec3 ub, nb;
  Mat3 back_axes;
  double ity = 0, bz = 0, x_rear = 0, x_it = 0, x_hjc = 0, z_it = 0;
  Vec3 d_shank, head;
  std::array<Vec3, 2> knee, ankle, shoulder, elbow, wrist, hjc;
};

/// pelvis and buttocks (BD-4: buttock depth, hip breadth, IT distance), thighs and shanks
void add_lower_flesh(Layout& L, BodyShape& b) {
  const Anthropometry& A = L.A;
  const double g = L.g, sl = L.sl, gl = L.gl, beta = L.beta;
  const double hipw = 0.5 * A.hip_breadth_sitting;
  L.ity = 0.5 * A.it_distance;
  // two cheeks, each lowest under its IT, reaching the hip breadth outside; between them the
  // skin rises (the gluteal cleft), so the ITs, not the midline, meet the seat first
  const Vec3 br(0.55 * A.buttock_depth, hipw - L.ity, 0.6 * A.thigh_clearance);
  L.bz = g + br.z();
  // rear point g in front of the backrest plane: (x - a) sin(beta) - z cos(beta) = g
  const double bx = br.x() + (g + L.bz * std::cos(beta)) / std::sin(beta);
  for (double sy : {1.0, -1.0})
    b.flesh.push_back(ellipsoid(Segment::Pelvis, Vec3(bx, sy * L.ity, L.bz), Mat3::Identity(), br));
  L.x_rear = bx - br.x();
  L.x_it = bx;
  // thighs: elliptic sections, the underside along the pan (thigh clearance, girth)
  const double rz_h = 0.5 * A.thigh_clearance;
  // perimeter ~ pi (a + b) (BD-4), the circumference times the calibrated girth scale
  const double ry_h = L.spec.thigh_girth_scale * A.thigh_circumference / std::numbers::pi - rz_h;
  const double rk = 0.5 * A.calf_circumference / std::numbers::pi * 0.95;  // knee radius
  L.x_hjc = L.x_it + 25.0 * sl;
  const double x_knee = L.x_hjc + A.thigh_length;
  const double yk = 100.0 * gl;
  L.d_shank =
      Vec3(std::sin(L.spec.knee_angle_deg * kDeg), 0, -std::cos(L.spec.knee_angle_deg * kDeg));
  for (int side = 0; side < 2; ++side) {
    const double sy = side == 0 ? 1.0 : -1.0;
    const Segment femur = side == 0 ? Segment::FemurL : Segment::FemurR;
    const Segment shank = side == 0 ? Segment::ShankL : Segment::ShankR;
    L.knee[side] = Vec3(x_knee, sy * yk, g + rk);
    b.flesh.push_back(capsule(femur, Vec3(L.x_it + 10.0 * sl, sy * 0.5 * hipw, g + rz_h),
                              L.knee[side], rz_h, rk, ry_h, rk));
    L.ankle[side] = L.knee[side] + A.shank_length * L.d_shank;
    b.flesh.push_back(capsule(shank, L.knee[side], L.ankle[side],
                              0.5 * A.calf_circumference / std::numbers::pi, 35.0 * gl));
  }
  b.knee_hollow_x = L.x_rear + A.buttock_popliteal_length;
}

/// trunk, neck and head along the backrest (trunk length, sitting height; BD-4), the abdominal
/// cavity, and the arms: upper arms down the trunk's sides, forearms forward over the thighs
void add_upper_flesh(Layout& L, BodyShape& b) {
  const Anthropometry& A = L.A;
  const double g = L.g, sl = L.sl, gl = L.gl, T = L.T;
  b.flesh.push_back(ellipsoid(Segment::Lumbar,
                              L.st(0.43 * T, g + L.spec.lumbar_setback + 115 * gl, 0), L.back_axes,
                              Vec3(115 * gl, 160 * gl, 160 * sl)));
  b.flesh.push_back(ellipsoid(Segment::Thorax, L.st(0.85 * T, g + 125 * gl, 0), L.back_axes,
                              Vec3(125 * gl, 172 * gl, 195 * sl)));
  b.flesh.push_back(capsule(Segment::HeadNeck, L.st(1.12 * T, g + 100 * gl, 0),
                            L.st(1.30 * T, g + 105 * gl, 0), 55 * gl, 52 * gl));
  // the abdominal cavity (BD-12): inside the abdomen's flesh, ahead of the lumbar spine (its
  // bone ends 70 mm in front of the back), under the ribcage and over the pelvis, the flesh
  // around it 25-50 mm thick
  if (L.spec.abdominal_cavity)
    b.cavity =
        Ellipsoid{L.st(0.45 * T, g + 140 * gl, 0), L.back_axes, Vec3(65 * gl, 110 * gl, 65 * sl)};
  L.head = L.st(1.30 * T + 95 * sl, g + 115 * gl, 0);
  b.flesh.push_back(
      ellipsoid(Segment::HeadNeck, L.head, L.back_axes, Vec3(100 * sl, 78 * sl, 115 * sl)));
  const Vec3 d_arm = -std::cos(10 * kDeg) * L.ub + std::sin(10 * kDeg) * L.nb;
  for (int side = 0; side < 2; ++side) {
    const double sy = side == 0 ? 1.0 : -1.0;
    L.shoulder[side] = L.st(1.12 * T, g + 120 * gl, sy * 0.5 * A.biacromial_breadth);
    // the upper arm rests against the chest: the two flesh solids overlap and blend, so no
    // narrow gap between them is left to mesh (BD-4)
    L.elbow[side] = L.shoulder[side] + (A.shoulder_elbow_length - 20 * sl) * d_arm;
    L.wrist[side] = L.elbow[side] + 360.0 * sl * Vec3::UnitX();
    b.flesh.push_back(capsule(side == 0 ? Segment::UpperArmL : Segment::UpperArmR, L.shoulder[side],
                              L.elbow[side], 50 * gl, 40 * gl));
    b.flesh.push_back(capsule(side == 0 ? Segment::ForearmL : Segment::ForearmR, L.elbow[side],
                              L.wrist[side], 40 * gl, 30 * gl));
  }
}

/// the height of the IT apex: `tissue_under_it` above the skin found straight below it by
/// bisection between a point outside below and the buttock's centre (BD-4)
double it_apex_height(const Layout& L, const BodyShape& b) {
  double lo = -100.0, hi = L.bz;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (b.flesh_value(Vec3(L.x_it, L.ity, mid)) < 0 ? hi : lo) = mid;
  }
  return hi + L.A.tissue_under_it;
}

/// the pelvis with its ITs, the femurs and shanks (BD-4): rigid, at least about 10 mm inside
/// the skin
void add_lower_bones(Layout& L, BodyShape& b) {
  const double sl = L.sl, gl = L.gl;
  const double hipw = 0.5 * L.A.hip_breadth_sitting;
  L.z_it = it_apex_height(L, b);
  b.tissue_under_it = L.A.tissue_under_it;
  const Vec3 pc(L.x_it + 10 * sl, 0, L.z_it + 75 * sl);
  b.bones.push_back(
      ellipsoid(Segment::Pelvis, pc, Mat3::Identity(), Vec3(48 * sl, 0.62 * hipw, 48 * sl)));
  const double r_it = 11.0 * gl;
  for (double sy : {1.0, -1.0})
    b.bones.push_back(capsule(Segment::Pelvis, Vec3(L.x_it + 8 * sl, sy * L.ity, L.z_it + 55 * sl),
                              Vec3(L.x_it, sy * L.ity, L.z_it + r_it), 12 * gl, r_it));
  L.hjc = {Vec3(L.x_hjc, 0.48 * hipw, L.z_it + 55 * sl),
           Vec3(L.x_hjc, -0.48 * hipw, L.z_it + 55 * sl)};
  for (int side = 0; side < 2; ++side) {
    const Segment femur = side == 0 ? Segment::FemurL : Segment::FemurR;
    const Segment shank = side == 0 ? Segment::ShankL : Segment::ShankR;
    const Vec3 e = (L.knee[side] - L.hjc[side]).normalized();
    b.bones.push_back(
        capsule(femur, L.hjc[side] + 45 * sl * e, L.knee[side] - 30 * sl * e, 15 * gl, 15 * gl));
    b.bones.push_back(
        capsule(shank, L.knee[side] + 30 * sl * L.d_shank, L.ankle[side], 14 * gl, 14 * gl));
  }
}

/// the lumbar spine, ribcage, skull, cervical spine and arm bones (BD-4)
void add_upper_bones(const Layout& L, BodyShape& b) {
  const double g = L.g, sl = L.sl, gl = L.gl, T = L.T;
  b.bones.push_back(capsule(Segment::Lumbar, L.st(0.36 * T, g + L.spec.lumbar_setback + 50 * gl, 0),
                            L.st(0.52 * T, g + L.spec.lumbar_setback + 50 * gl, 0), 20 * gl,
                            20 * gl));
  b.bones.push_back(ellipsoid(Segment::Thorax, L.st(0.84 * T, g + 130 * gl, 0), L.back_axes,
                              Vec3(100 * gl, 140 * gl, 145 * sl)));
  b.bones.push_back(
      ellipsoid(Segment::HeadNeck, L.head, L.back_axes, Vec3(80 * sl, 62 * sl, 95 * sl)));
  b.bones.push_back(capsule(Segment::HeadNeck, L.st(1.15 * T, g + 85 * gl, 0),
                            L.st(1.30 * T, g + 85 * gl, 0), 14 * gl, 14 * gl));
  for (int side = 0; side < 2; ++side) {
    const Vec3 ea = (L.elbow[side] - L.shoulder[side]).normalized();
    const Vec3 ef = (L.wrist[side] - L.elbow[side]).normalized();
    b.bones.push_back(capsule(side == 0 ? Segment::UpperArmL : Segment::UpperArmR,
                              L.shoulder[side] + 30 * sl * ea, L.elbow[side] - 25 * sl * ea,
                              14 * gl, 14 * gl));
    b.bones.push_back(capsule(side == 0 ? Segment::ForearmL : Segment::ForearmR,
                              L.elbow[side] + 25 * sl * ef, L.wrist[side] - 40 * sl * ef, 13 * gl,
                              13 * gl));
  }
}

/// the joints between the segments (BD-6)
void add_joints(const Layout& L, BodyShape& b) {
  const BodySpec& spec = L.spec;
  const double g = L.g, gl = L.gl, T = L.T;
  auto J = [&](const std::string& n, Segment a, Segment c, const Vec3& p, const JointSpec& js) {
    b.joints.push_back({n, a, c, p, &js});
  };
  J("L5-S1", Segment::Pelvis, Segment::Lumbar, L.st(0.31 * T, g + 65 * gl, 0), spec.spine);
  J("T12-L1", Segment::Lumbar, Segment::Thorax, L.st(0.58 * T, g + 60 * gl, 0), spec.spine);
  J("C7-T1", Segment::Thorax, Segment::HeadNeck, L.st(1.12 * T, g + 85 * gl, 0), spec.neck);
  for (int side = 0; side < 2; ++side) {
    const bool left = side == 0;
    const std::string sn = left ? "left " : "right ";
    const Segment femur = left ? Segment::FemurL : Segment::FemurR;
    const Segment shank = left ? Segment::ShankL : Segment::ShankR;
    const Segment upper = left ? Segment::UpperArmL : Segment::UpperArmR;
    J(sn + "hip", Segment::Pelvis, femur, L.hjc[side], spec.hip);
    J(sn + "knee", femur, shank, L.knee[side], spec.knee);
    J(sn + "shoulder", Segment::Thorax, upper, L.shoulder[side], spec.shoulder);
    J(sn + "elbow", upper, left ? Segment::ForearmL : Segment::ForearmR, L.elbow[side], spec.elbow);
  }
}

/// the posture: everything so far turned by the seat pan angle about y through O (front edge
/// up); the rotation pan -> global
Mat3 turn_to_posture(const Layout& L, const BodyPosture& posture, BodyShape& b) {
  const double a = posture.spa_deg * kDeg;
  Mat3 R;
  R << std::cos(a), 0, -std::sin(a), 0, 1, 0, std::sin(a), 0, std::cos(a);
  b.pan_to_global = R;
  auto turn = [&R](Solid& s) {
    switch (s.kind) {
      case Solid::Kind::Capsule:
        s.capsule.a = R * s.capsule.a;
        s.capsule.b = R * s.capsule.b;
        s.capsule.lateral = R * s.capsule.lateral;
        break;
      case Solid::Kind::Ellipsoid:
        s.ellipsoid.centre = R * s.ellipsoid.centre;
        s.ellipsoid.axes = R * s.ellipsoid.axes;
        break;
      default:
        s.box.centre = R * s.box.centre;
        s.box.axes = R * s.box.axes;
    }
  };
  for (auto& s : b.flesh) turn(s);
  for (auto& s : b.bones) turn(s);
  for (auto& j : b.joints) j.position = R * j.position;
  b.cavity.centre = R * b.cavity.centre;
  b.cavity.axes = R * b.cavity.axes;
  b.it_apex = {R * Vec3(L.x_it, L.ity, L.z_it), R * Vec3(L.x_it, -L.ity, L.z_it)};
  return R;
}

/// the feet, in the global frame: soles parallel to the foot support (BD-4)
void add_feet(const Layout& L, const BodyPosture& posture, const Mat3& R, BodyShape& b) {
  const double sl = L.sl, gl = L.gl;
  const double fa = posture.foot_angle_deg * kDeg;
  const Vec3 f(std::cos(fa), 0, std::sin(fa)), n(-std::sin(fa), 0, std::cos(fa));
  Mat3 foot_axes;
  foot_axes.col(0) = f;
  foot_axes.col(1) = Vec3::UnitY();
  foot_axes.col(2) = n;
  const double Lf = L.A.foot_length, h_ankle = 75.0 * sl;
  for (int side = 0; side < 2; ++side) {
    const Segment shank = side == 0 ? Segment::ShankL : Segment::ShankR;
    const Vec3 ag = R * L.ankle[side];
    const Vec3 c = ag + 0.3 * Lf * f - (h_ankle - 40.0 * sl) * n;  // the sole h_ankle below
    b.flesh.push_back(round_box(shank, c, foot_axes, Vec3(0.5 * Lf, 50 * gl, 40 * sl), 25 * sl));
    b.bones.push_back(round_box(shank, c + 10 * sl * n, foot_axes,
                                Vec3(0.5 * Lf - 35 * sl, 30 * gl, 22 * sl), 10 * sl));
    if (side == 0) {
      b.sole_centre = ag + 0.3 * Lf * f - (h_ankle + L.g) * n;
      b.sole_centre.y() = 0.0;
    }
  }
  b.foot_normal = n;
}

/// the size field's fine regions (pan frame, BD-5) and a generous bounding box from the key
/// points
void size_regions(const Layout& L, const Mat3& R, BodyShape& b) {
  const double sl = L.sl, gl = L.gl;
  b.fine_z = L.z_it + 30.0 * sl;
  b.fine_x = b.knee_hollow_x + 30.0 * sl;
  b.fine_t = L.g + 45.0 * gl;
  b.fine_s = 1.15 * L.T;
  Vec3 lo3 = Vec3::Constant(1e300), hi3 = Vec3::Constant(-1e300);
  const std::array<Vec3, 9> key{
      R * Vec3(L.x_rear, 0, 0), R * L.head,     R * L.knee[0],     R * L.knee[1],    b.sole_centre,
      R * L.wrist[0],           R * L.wrist[1], R * L.shoulder[0], R * L.shoulder[1]};
  for (const Vec3& p : key) {
    lo3 = lo3.cwiseMin(p);
    hi3 = hi3.cwiseMax(p);
  }
  const Vec3 pad = Vec3::Constant(260.0 * std::max(sl, gl));
  b.lo = lo3 - pad;
  b.hi = hi3 + pad;
}

}  // namespace

BodyShape body_shape(const BodySpec& spec, const BodyPosture& posture) {
  Layout L(spec, posture);
  BodyShape b;
  b.fine = spec.fine_size;
  b.coarse = spec.coarse_size;
  b.limb = spec.limb_size;
  b.blend = 25.0 * L.gl;
  b.cleft_blend = spec.cleft_blend < 0.0 ? b.blend : spec.cleft_blend;
  b.u_back = L.ub;
  b.n_back = L.nb;
  add_lower_flesh(L, b);
  add_upper_flesh(L, b);
  add_lower_bones(L, b);
  add_upper_bones(L, b);
  add_joints(L, b);
  const Mat3 R = turn_to_posture(L, posture, b);
  add_feet(L, posture, R, b);
  size_regions(L, R, b);
  return b;
}

}  // namespace seatfe::generate::detail
