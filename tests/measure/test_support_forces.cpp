// Support resultants and sums (measures.md, MS-1 and MS-6) against the measured table's own
// columns (experiment_forces.csv: SPA0 and SPA10 rows), and the interface bookkeeping.
#include <gtest/gtest.h>

#include <stdexcept>

#include "seatfe/measure/support_forces.hpp"

using namespace seatfe;

namespace {

struct Row {
  double spa, sp2ba, fx_sb, fz_sb, fx_sp, fz_sp, fx_fs, fz_fs, fxl_sb, fzl_sb, fxl_sp, fzl_sp,
      sum_fx, sum_fz;
};
// experiment_forces.csv (Liu et al. 2023), copied here so the test states its numbers
constexpr Row kRows[] = {
    {0, 100, -73.5, -32.0, 59.2, -697.0, 7.6, -66.0, -78.0, -18.7, 59.2, -697.0, -6.7, -10.2},
    {10, 100, -126.2, -72.8, 113.9, -643.0, 9.8, -73.5, -143.5, -25.2, 0.5, -653.0, -2.5, -4.3},
};

TEST(SupportForces, MeasuredRowsObeyTheTransformsAndSums) {
  for (const Row& r : kRows) {
    const measure::SupportTilts t{measure::backrest_tilt(r.spa, r.sp2ba),
                                  measure::seat_pan_tilt(r.spa), 0.0};
    const auto f = measure::seat_forces(Vec3(r.fx_sb, 0, r.fz_sb), Vec3(r.fx_sp, 0, r.fz_sp),
                                        Vec3(r.fx_fs, 0, r.fz_fs), t, 784.8);
    // the table rounds to 0.1 N: a transformed column within 0.1 N, a sum of three rounded
    // columns within 0.2 N (SPA10: the columns give Sum_Fz -4.5 N, the table -4.3 N)
    EXPECT_NEAR(f.sb.l.fx, r.fxl_sb, 0.1);
    EXPECT_NEAR(f.sb.l.fz, r.fzl_sb, 0.1);
    EXPECT_NEAR(f.sp.l.fx, r.fxl_sp, 0.1);
    EXPECT_NEAR(f.sp.l.fz, r.fzl_sp, 0.1);
    EXPECT_NEAR(f.sum_fx, r.sum_fx, 0.2 + 1e-9);
    EXPECT_NEAR(f.sum_fz, r.sum_fz, 0.2 + 1e-9);
    EXPECT_EQ(f[measure::Support::SeatBack].g.fx, r.fx_sb);
  }
}

TEST(SupportForces, InterfacesAreSummedPerSupportOnTheSupportSide) {
  std::vector<contact::InterfaceResult> res(3);
  res[0].kind = "contact", res[0].id = 1;
  res[0].force_on_master = Vec3(10, 0, -300), res[0].force_on_slave = -res[0].force_on_master;
  res[1].kind = "contact", res[1].id = 2;  // the support is the slave side here
  res[1].force_on_slave = Vec3(5, 1, -100), res[1].force_on_master = -res[1].force_on_slave;
  res[2].kind = "rigid_wall", res[2].id = 1;
  res[2].force_on_master = Vec3(2, 0, -50);
  const std::vector<measure::SupportLink> links{
      {measure::Support::SeatPan, "contact", 1, true},
      {measure::Support::SeatPan, "contact", 2, false},
      {measure::Support::FootSupport, "rigid_wall", 1, true}};
  const auto f = measure::seat_forces(res, links, {20, 10, 0}, 450.0);
  EXPECT_EQ(f.sp.global, Vec3(15, 1, -400));
  EXPECT_EQ(f.fs.global, Vec3(2, 0, -50));
  EXPECT_EQ(f.sb.global, Vec3::Zero());
  EXPECT_DOUBLE_EQ(f.sum_fx, 17.0);
  EXPECT_DOUBLE_EQ(f.sum_fz, 0.0);
  const std::vector<measure::SupportLink> bad{{measure::Support::SeatBack, "contact", 7, true}};
  try {
    measure::seat_forces(res, bad, {}, 0.0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("support SB: contact 7"), std::string::npos);
  }
}

}  // namespace
