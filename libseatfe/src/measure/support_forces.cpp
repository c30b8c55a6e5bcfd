// Support resultants and their sums (docs/theory/measures.md, MS-1 and MS-6).
#include "seatfe/measure/support_forces.hpp"

#include <stdexcept>

namespace seatfe::measure {

const char* support_code(Support s) {
  switch (s) {
    case Support::SeatBack:
      return "SB";
    case Support::SeatPan:
      return "SP";
    case Support::FootSupport:
      return "FS";
  }
  return "?";
}

const SupportForce& SeatForces::operator[](Support s) const {
  return s == Support::SeatBack ? sb : s == Support::SeatPan ? sp : fs;
}

namespace {

SupportForce make(const Vec3& f, double tilt) {
  SupportForce s;
  s.global = f;
  s.g = {f.x(), f.z()};
  s.l = to_local(s.g, tilt);  // MS-1
  s.tilt_deg = tilt;
  return s;
}

}  // namespace

SeatForces seat_forces(const Vec3& sb, const Vec3& sp, const Vec3& fs, const SupportTilts& t,
                       double body_weight_n) {
  SeatForces out;
  out.sb = make(sb, t.sb);
  out.sp = make(sp, t.sp);
  out.fs = make(fs, t.fs);
  out.body_weight_n = body_weight_n;
  out.sum_fx = sb.x() + sp.x() + fs.x();                  // Sum_Fx (MS-6)
  out.sum_fz = sb.z() + sp.z() + fs.z() + body_weight_n;  // Sum_Fz with the weight (MS-6)
  return out;
}

SeatForces seat_forces(const std::vector<contact::InterfaceResult>& results,
                       const std::vector<SupportLink>& links, const SupportTilts& tilts,
                       double body_weight_n) {
  Vec3 f[3] = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  for (const auto& link : links) {
    const contact::InterfaceResult* hit = nullptr;
    for (const auto& r : results)
      if (r.kind == link.kind && r.id == link.id) hit = &r;
    if (!hit)
      throw std::invalid_argument(std::string("support ") + support_code(link.support) + ": " +
                                  link.kind + " " + std::to_string(link.id) +
                                  " is not among the model's interfaces");
    // the body is the other side: the force on the support is the one on its own side
    const bool master = link.kind == "rigid_wall" || link.support_is_master;
    f[static_cast<int>(link.support)] += master ? hit->force_on_master : hit->force_on_slave;
  }
  return seat_forces(f[0], f[1], f[2], tilts, body_weight_n);
}

}  // namespace seatfe::measure
