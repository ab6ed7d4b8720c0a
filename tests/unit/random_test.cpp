#include "infosched/math/random.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace infosched {
namespace {

TEST(KeyedGenerator, SameKeySameStreamRegardlessOfOrder) {
  auto a1 = make_keyed_generator(5, 1, 2);
  auto b = make_keyed_generator(5, 2, 1);
  auto a2 = make_keyed_generator(5, 1, 2);
  EXPECT_EQ(a1(), a2());
  EXPECT_NE(make_keyed_generator(5, 1, 2)(), b());
  EXPECT_NE(make_keyed_generator(5, 1, 2)(), make_keyed_generator(6, 1, 2)());
}

TEST(StandardNormal, HasUnitMomentsAndNormalTails) {
  auto rng = make_keyed_generator(11);
  const int n = 400000;
  double sum = 0, sq = 0;
  int beyond2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = standard_normal(rng);
    sum += x;
    sq += x * x;
    beyond2 += std::abs(x) > 2.0;
  }
  EXPECT_NEAR(sum / n, 0.0, 5 * std::sqrt(1.0 / n));
  EXPECT_NEAR(sq / n, 1.0, 5 * std::sqrt(2.0 / n));
  EXPECT_NEAR(static_cast<double>(beyond2) / n, 0.0455, 0.002);
}

TEST(Uniform01, StaysInHalfOpenUnitInterval) {
  auto rng = make_keyed_generator(1);
  for (int i = 0; i < 100000; ++i) {
    const double u = uniform01(rng);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

}  // namespace
}  // namespace infosched
