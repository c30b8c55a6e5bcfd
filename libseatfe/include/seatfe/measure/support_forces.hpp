#pragma once
// The forces the body exerts on the seat back (SB), seat pan (SP) and foot support (FS), in the
// global frame and each support's local frame, and their sums with the body weight
// (docs/theory/measures.md, MS-1 and MS-6).
#include <string>
#include <vector>

#include "seatfe/contact/contact_system.hpp"
#include "seatfe/measure/support_frame.hpp"

namespace seatfe::measure {

enum class Support { SeatBack, SeatPan, FootSupport };
const char* support_code(Support s);  ///< "SB", "SP", "FS"

/// One contact interface or rigid wall that carries load into a support.
struct SupportLink {
  Support support = Support::SeatPan;
  std::string kind = "contact";  ///< "contact" or "rigid_wall" (InterfaceResult::kind)
  Id id = 0;
  bool support_is_master = true;  ///< for "contact": which side is the support
};

struct SupportForce {
  Vec3 global = Vec3::Zero();  ///< N, the force the body exerts on the support (x, y, z)
  SagittalForce g, l;          ///< sagittal components in the global and the local frame
  double tilt_deg = 0.0;
};

struct SeatForces {
  SupportForce sb, sp, fs;
  double body_weight_n = 0.0;
  double sum_fx = 0.0;  ///< Fx_SB_G + Fx_SP_G + Fx_FS_G (MS-6)
  double sum_fz = 0.0;  ///< Fz_SB_G + Fz_SP_G + Fz_FS_G + body weight (MS-6)
  const SupportForce& operator[](Support s) const;
};

/// Tilts of the three supports, degrees (MS-1).
struct SupportTilts {
  double sb = 0.0, sp = 0.0, fs = 0.0;
};

/// Sums the linked interfaces' forces per support and forms the sums (MS-6). Throws
/// std::invalid_argument naming a link whose interface is not among `results`.
SeatForces seat_forces(const std::vector<contact::InterfaceResult>& results,
                       const std::vector<SupportLink>& links, const SupportTilts& tilts,
                       double body_weight_n);

/// The same sums from forces given per support (a recorded trial's global forces) (MS-6).
SeatForces seat_forces(const Vec3& sb, const Vec3& sp, const Vec3& fs, const SupportTilts& tilts,
                       double body_weight_n);

}  // namespace seatfe::measure
