#include "infosched/math/angles.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace infosched {
namespace {

TEST(WrapAngle, MapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrap_angle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(-kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(0.0), 0.0);
  EXPECT_NEAR(wrap_angle(3 * kPi / 2), -kPi / 2, 1e-15);
  EXPECT_NEAR(wrap_angle(-3 * kPi / 2), kPi / 2, 1e-15);
  EXPECT_NEAR(wrap_angle(7 * 2 * kPi + 0.25), 0.25, 1e-12);
}

TEST(WrapAngle, AgreesWithAtan2OfSinCos) {
  for (double a = -50.0; a < 50.0; a += 0.173) {
    const double expected = std::atan2(std::sin(a), std::cos(a));
    const double wrapped = wrap_angle(a);
    EXPECT_GT(wrapped, -kPi);
    EXPECT_LE(wrapped, kPi);
    EXPECT_NEAR(std::cos(wrapped - expected), 1.0, 1e-12) << a;
    if (std::abs(std::abs(expected) - kPi) > 1e-9) {
      EXPECT_NEAR(wrapped, expected, 1e-12) << a;
    }
  }
}

TEST(Angles, DegreeConversionRoundTrips) {
  EXPECT_DOUBLE_EQ(deg_to_rad(180.0), kPi);
  EXPECT_NEAR(rad_to_deg(deg_to_rad(33.3)), 33.3, 1e-12);
}

}  // namespace
}  // namespace infosched
