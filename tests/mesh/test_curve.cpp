// Load curves: interpolation, constant extension, scale and offset (LS-DYNA *DEFINE_CURVE).
#include <gtest/gtest.h>

#include "seatfe/mesh/curve.hpp"

using seatfe::Curve;

TEST(Curve, InterpolatesAndExtendsConstant) {
  Curve c;
  c.a = {0.0, 1.0, 3.0};
  c.o = {0.0, 2.0, 6.0};
  EXPECT_DOUBLE_EQ(c(0.5), 1.0);
  EXPECT_DOUBLE_EQ(c(2.0), 4.0);
  EXPECT_DOUBLE_EQ(c(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(c(10.0), 6.0);
  EXPECT_DOUBLE_EQ(c.slope(2.0), 2.0);
  EXPECT_DOUBLE_EQ(c.slope(5.0), 0.0);
}

TEST(Curve, ScaleAndOffset) {
  Curve c;
  c.a = {0.0, 1.0};
  c.o = {0.0, 1.0};
  c.sfa = 2.0;   // abscissa 2 (a + offa)
  c.offa = 0.5;  // points at 1 and 3
  c.sfo = 10.0;  // ordinate 10 (o + offo)
  c.offo = 1.0;  // values 10 and 20
  EXPECT_DOUBLE_EQ(c(1.0), 10.0);
  EXPECT_DOUBLE_EQ(c(3.0), 20.0);
  EXPECT_DOUBLE_EQ(c(2.0), 15.0);
  EXPECT_DOUBLE_EQ(c.slope(2.0), 5.0);
}
