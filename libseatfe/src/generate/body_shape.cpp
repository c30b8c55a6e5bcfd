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
  double f = flesh.front().eval(p);
  for (std::size_t i = 1; i < flesh.size(); ++i) f = smooth_min(f, flesh[i].eval(p), blend);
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

BodyShape body_shape(const BodySpec& spec, const BodyPosture& posture) {
  const Anthropometry& A = spec.dims;
  const Anthropometry ref;
  const double sl = A.stature_mm / ref.stature_mm;                    // lengths
  const double gl = A.hip_breadth_sitting / ref.hip_breadth_sitting;  // breadths and girths
  const double g = spec.release_gap;
  BodyShape b;
  b.fine = spec.fine_size;
  b.coarse = spec.coarse_size;
  b.limb = spec.limb_size;
  b.blend = 25.0 * gl;
  const double beta = posture.sp2ba_deg * kDeg;
  // backrest direction up its surface and its forward normal, pan frame (seat.md, SE-1)
  const Vec3 ub(std::cos(beta), 0.0, std::sin(beta));
  const Vec3 nb(std::sin(beta), 0.0, -std::cos(beta));
  b.u_back = ub;
  b.n_back = nb;
  auto st = [&](double s, double t, double y) { return Vec3(s * ub + t * nb + y * Vec3::UnitY()); };
  Mat3 back_axes;  // columns: t (forward normal), y, s (up the backrest)
  back_axes.col(0) = nb;
  back_axes.col(1) = Vec3::UnitY();
  back_axes.col(2) = ub;
  std::vector<Solid> fl, bn;

  // --- pelvis and buttocks (BD-4: buttock depth, hip breadth, IT distance)
  const double hipw = 0.5 * A.hip_breadth_sitting;
  const double ity = 0.5 * A.it_distance;
  // two cheeks, each lowest under its IT, reaching the hip breadth outside; between them the
  // skin rises (the gluteal cleft), so the ITs, not the midline, meet the seat first
  const Vec3 br(0.55 * A.buttock_depth, hipw - ity, 0.6 * A.thigh_clearance);
  const double bz = g + br.z();
  // rear point g in front of the backrest plane: (x - a) sin(beta) - z cos(beta) = g
  const double bx = br.x() + (g + bz * std::cos(beta)) / std::sin(beta);
  for (double sy : {1.0, -1.0})
    fl.push_back(ellipsoid(Segment::Pelvis, Vec3(bx, sy * ity, bz), Mat3::Identity(), br));
  const double x_rear = bx - br.x();
  const double x_it = bx;

  // --- thighs: elliptic sections, the underside along the pan (thigh clearance, girth)
  const double rz_h = 0.5 * A.thigh_clearance;
  // perimeter ~ pi (a + b) (BD-4), the circumference times the calibrated girth scale
  const double ry_h = spec.thigh_girth_scale * A.thigh_circumference / std::numbers::pi - rz_h;
  const double rk = 0.5 * A.calf_circumference / std::numbers::pi * 0.95;  // knee radius
  const double x_hjc = x_it + 25.0 * sl;
  const double x_knee = x_hjc + A.thigh_length;
  const double yk = 100.0 * gl;
  const Vec3 d_shank(std::sin(spec.knee_angle_deg * kDeg), 0,
                     -std::cos(spec.knee_angle_deg * kDeg));
  std::array<Vec3, 2> knee, ankle;
  for (int side = 0; side < 2; ++side) {
    const double sy = side == 0 ? 1.0 : -1.0;
    const Segment femur = side == 0 ? Segment::FemurL : Segment::FemurR;
    const Segment shank = side == 0 ? Segment::ShankL : Segment::ShankR;
    knee[side] = Vec3(x_knee, sy * yk, g + rk);
    fl.push_back(capsule(femur, Vec3(x_it + 10.0 * sl, sy * 0.5 * hipw, g + rz_h), knee[side], rz_h,
                         rk, ry_h, rk));
    ankle[side] = knee[side] + A.shank_length * d_shank;
    fl.push_back(capsule(shank, knee[side], ankle[side],
                         0.5 * A.calf_circumference / std::numbers::pi, 35.0 * gl));
  }
  b.knee_hollow_x = x_rear + A.buttock_popliteal_length;

  // --- trunk, neck, head along the backrest (trunk length, sitting height; BD-4)
  const double T = A.trunk_length;
  fl.push_back(ellipsoid(Segment::Lumbar, st(0.43 * T, g + spec.lumbar_setback + 115 * gl, 0),
                         back_axes, Vec3(115 * gl, 160 * gl, 160 * sl)));
  fl.push_back(ellipsoid(Segment::Thorax, st(0.85 * T, g + 125 * gl, 0), back_axes,
                         Vec3(125 * gl, 172 * gl, 195 * sl)));
  fl.push_back(capsule(Segment::HeadNeck, st(1.12 * T, g + 100 * gl, 0),
                       st(1.30 * T, g + 105 * gl, 0), 55 * gl, 52 * gl));
  // the abdominal cavity (BD-12): inside the abdomen's flesh, ahead of the lumbar spine (its
  // bone ends 70 mm in front of the back), under the ribcage and over the pelvis, the flesh
  // around it 25-50 mm thick
  if (spec.abdominal_cavity)
    b.cavity =
        Ellipsoid{st(0.45 * T, g + 140 * gl, 0), back_axes, Vec3(65 * gl, 110 * gl, 65 * sl)};
  const Vec3 head = st(1.30 * T + 95 * sl, g + 115 * gl, 0);
  fl.push_back(ellipsoid(Segment::HeadNeck, head, back_axes, Vec3(100 * sl, 78 * sl, 115 * sl)));

  // --- arms: upper arms down the trunk's sides, forearms forward over the thighs
  const Vec3 d_arm = -std::cos(10 * kDeg) * ub + std::sin(10 * kDeg) * nb;
  std::array<Vec3, 2> shoulder, elbow, wrist;
  for (int side = 0; side < 2; ++side) {
    const double sy = side == 0 ? 1.0 : -1.0;
    shoulder[side] = st(1.12 * T, g + 120 * gl, sy * 0.5 * A.biacromial_breadth);
    // the upper arm rests against the chest: the two flesh solids overlap and blend, so no
    // narrow gap between them is left to mesh (BD-4)
    elbow[side] = shoulder[side] + (A.shoulder_elbow_length - 20 * sl) * d_arm;
    wrist[side] = elbow[side] + 360.0 * sl * Vec3::UnitX();
    fl.push_back(capsule(side == 0 ? Segment::UpperArmL : Segment::UpperArmR, shoulder[side],
                         elbow[side], 50 * gl, 40 * gl));
    fl.push_back(capsule(side == 0 ? Segment::ForearmL : Segment::ForearmR, elbow[side],
                         wrist[side], 40 * gl, 30 * gl));
  }

  // --- bones (BD-4): rigid, at least about 10 mm inside the skin
  const Vec3 pelvis_c(x_it + 10 * sl, 0, 0);  // z set with the ITs below
  // the IT apex: `tissue_under_it` above the skin found straight below it (bisection)
  auto flesh_only = [&fl, &b](const Vec3& p) {
    double f = fl.front().eval(p);
    for (std::size_t i = 1; i < fl.size(); ++i) f = smooth_min(f, fl[i].eval(p), b.blend);
    return f;
  };
  double lo = -100.0, hi = bz;  // outside below, inside at the buttock centre
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (flesh_only(Vec3(x_it, ity, mid)) < 0 ? hi : lo) = mid;
  }
  const double z_skin = hi;
  const double z_it = z_skin + A.tissue_under_it;
  b.tissue_under_it = A.tissue_under_it;
  const Vec3 pc(pelvis_c.x(), 0, z_it + 75 * sl);
  bn.push_back(
      ellipsoid(Segment::Pelvis, pc, Mat3::Identity(), Vec3(48 * sl, 0.62 * hipw, 48 * sl)));
  const double r_it = 11.0 * gl;
  for (double sy : {1.0, -1.0})
    bn.push_back(capsule(Segment::Pelvis, Vec3(x_it + 8 * sl, sy * ity, z_it + 55 * sl),
                         Vec3(x_it, sy * ity, z_it + r_it), 12 * gl, r_it));
  const std::array<Vec3, 2> hjc{Vec3(x_hjc, 0.48 * hipw, z_it + 55 * sl),
                                Vec3(x_hjc, -0.48 * hipw, z_it + 55 * sl)};
  for (int side = 0; side < 2; ++side) {
    const Segment femur = side == 0 ? Segment::FemurL : Segment::FemurR;
    const Segment shank = side == 0 ? Segment::ShankL : Segment::ShankR;
    const Vec3 e = (knee[side] - hjc[side]).normalized();
    bn.push_back(
        capsule(femur, hjc[side] + 45 * sl * e, knee[side] - 30 * sl * e, 15 * gl, 15 * gl));
    bn.push_back(capsule(shank, knee[side] + 30 * sl * d_shank, ankle[side], 14 * gl, 14 * gl));
  }
  bn.push_back(capsule(Segment::Lumbar, st(0.36 * T, g + spec.lumbar_setback + 50 * gl, 0),
                       st(0.52 * T, g + spec.lumbar_setback + 50 * gl, 0), 20 * gl, 20 * gl));
  bn.push_back(ellipsoid(Segment::Thorax, st(0.84 * T, g + 130 * gl, 0), back_axes,
                         Vec3(100 * gl, 140 * gl, 145 * sl)));
  bn.push_back(ellipsoid(Segment::HeadNeck, head, back_axes, Vec3(80 * sl, 62 * sl, 95 * sl)));
  bn.push_back(capsule(Segment::HeadNeck, st(1.15 * T, g + 85 * gl, 0),
                       st(1.30 * T, g + 85 * gl, 0), 14 * gl, 14 * gl));
  for (int side = 0; side < 2; ++side) {
    const Vec3 ea = (elbow[side] - shoulder[side]).normalized();
    const Vec3 ef = (wrist[side] - elbow[side]).normalized();
    bn.push_back(capsule(side == 0 ? Segment::UpperArmL : Segment::UpperArmR,
                         shoulder[side] + 30 * sl * ea, elbow[side] - 25 * sl * ea, 14 * gl,
                         14 * gl));
    bn.push_back(capsule(side == 0 ? Segment::ForearmL : Segment::ForearmR,
                         elbow[side] + 25 * sl * ef, wrist[side] - 40 * sl * ef, 13 * gl, 13 * gl));
  }

  // --- joints (BD-6)
  auto J = [&](const std::string& n, Segment a, Segment c, const Vec3& p, const JointSpec& js) {
    b.joints.push_back({n, a, c, p, &js});
  };
  J("L5-S1", Segment::Pelvis, Segment::Lumbar, st(0.31 * T, g + 65 * gl, 0), spec.spine);
  J("T12-L1", Segment::Lumbar, Segment::Thorax, st(0.58 * T, g + 60 * gl, 0), spec.spine);
  J("C7-T1", Segment::Thorax, Segment::HeadNeck, st(1.12 * T, g + 85 * gl, 0), spec.neck);
  for (int side = 0; side < 2; ++side) {
    const bool L = side == 0;
    const std::string sn = L ? "left " : "right ";
    J(sn + "hip", Segment::Pelvis, L ? Segment::FemurL : Segment::FemurR, hjc[side], spec.hip);
    J(sn + "knee", L ? Segment::FemurL : Segment::FemurR, L ? Segment::ShankL : Segment::ShankR,
      knee[side], spec.knee);
    J(sn + "shoulder", Segment::Thorax, L ? Segment::UpperArmL : Segment::UpperArmR, shoulder[side],
      spec.shoulder);
    J(sn + "elbow", L ? Segment::UpperArmL : Segment::UpperArmR,
      L ? Segment::ForearmL : Segment::ForearmR, elbow[side], spec.elbow);
  }

  // --- the posture: turn by the seat pan angle about y through O (front edge up)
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
  for (auto& s : fl) turn(s);
  for (auto& s : bn) turn(s);
  for (auto& j : b.joints) j.position = R * j.position;
  b.cavity.centre = R * b.cavity.centre;
  b.cavity.axes = R * b.cavity.axes;
  b.it_apex = {R * Vec3(x_it, ity, z_it), R * Vec3(x_it, -ity, z_it)};

  // --- feet, in the global frame: soles parallel to the foot support (BD-4)
  const double fa = posture.foot_angle_deg * kDeg;
  const Vec3 f(std::cos(fa), 0, std::sin(fa)), n(-std::sin(fa), 0, std::cos(fa));
  Mat3 foot_axes;
  foot_axes.col(0) = f;
  foot_axes.col(1) = Vec3::UnitY();
  foot_axes.col(2) = n;
  const double Lf = A.foot_length, h_ankle = 75.0 * sl;
  for (int side = 0; side < 2; ++side) {
    const Segment shank = side == 0 ? Segment::ShankL : Segment::ShankR;
    const Vec3 ag = R * ankle[side];
    const Vec3 c = ag + 0.3 * Lf * f - (h_ankle - 40.0 * sl) * n;  // the sole h_ankle below
    fl.push_back(round_box(shank, c, foot_axes, Vec3(0.5 * Lf, 50 * gl, 40 * sl), 25 * sl));
    bn.push_back(round_box(shank, c + 10 * sl * n, foot_axes,
                           Vec3(0.5 * Lf - 35 * sl, 30 * gl, 22 * sl), 10 * sl));
    if (side == 0) {
      b.sole_centre = ag + 0.3 * Lf * f - (h_ankle + g) * n;
      b.sole_centre.y() = 0.0;
    }
  }
  b.foot_normal = n;
  b.flesh = std::move(fl);
  b.bones = std::move(bn);

  // --- size field regions (pan frame) and bounding box
  b.fine_z = z_it + 30.0 * sl;
  b.fine_x = b.knee_hollow_x + 30.0 * sl;
  b.fine_t = g + 45.0 * gl;
  b.fine_s = 1.15 * T;
  Vec3 lo3 = Vec3::Constant(1e300), hi3 = Vec3::Constant(-1e300);
  // a generous box from the key points
  const std::array<Vec3, 9> key{R * Vec3(x_rear, 0, 0), R * head,     R * knee[0],  R * knee[1],
                                b.sole_centre,          R * wrist[0], R * wrist[1], R * shoulder[0],
                                R * shoulder[1]};
  for (const Vec3& p : key) {
    lo3 = lo3.cwiseMin(p);
    hi3 = hi3.cwiseMax(p);
  }
  const Vec3 pad = Vec3::Constant(260.0 * std::max(sl, gl));
  b.lo = lo3 - pad;
  b.hi = hi3 + pad;
  return b;
}

}  // namespace seatfe::generate::detail
