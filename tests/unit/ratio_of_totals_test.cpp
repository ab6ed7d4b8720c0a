// The ratio of totals over realisations and its delta-method interval: a
// case on paper, and the interval's coverage by simulation.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "infosched/metrics/ratio_of_totals.hpp"

namespace infosched {
namespace {

TEST(RatioOfTotals, MatchesAHandComputedCase) {
  // a = 1, 2, 3; b = 1, 1, 2: R = 6 / 4 = 1.5; d = a - R b = -0.5, 0.5, 0;
  // s^2 = 0.5 / 2; var(R) = s^2 / (n mean(b)^2) = 0.25 / (3 * 16 / 9).
  RatioOfTotals r;
  r.add(1, 1);
  r.add(2, 1);
  r.add(3, 2);
  EXPECT_DOUBLE_EQ(r.ratio(), 1.5);
  EXPECT_NEAR(r.ci95(), 1.959963984540054 * std::sqrt(0.25 * 9.0 / 48.0), 1e-14);
  const auto [low, high] = r.sqrt_ci95();
  EXPECT_NEAR(low, std::sqrt(1.5 - r.ci95()), 1e-14);
  EXPECT_NEAR(high, std::sqrt(1.5 + r.ci95()), 1e-14);
}

TEST(RatioOfTotals, IsUndefinedWithoutEnoughData) {
  RatioOfTotals r;
  EXPECT_TRUE(std::isnan(r.ratio()));
  r.add(1, 0);
  EXPECT_TRUE(std::isnan(r.ratio()));
  r.add(1, 2);
  EXPECT_DOUBLE_EQ(r.ratio(), 1.0);
  RatioOfTotals one;
  one.add(2, 1);
  EXPECT_TRUE(std::isnan(one.ci95()));
  EXPECT_TRUE(std::isnan(one.sqrt_ci95().first));
}

TEST(RatioOfTotals, TheIntervalCoversTheTrueRatioNineteenTimesInTwenty) {
  // Realisations a_i = b_i x_i with b_i uniform on [0.5, 1.5] and x_i
  // normal(2, 1), so E[a] / E[b] = 2. Over 4000 studies of 100 realisations
  // the share of intervals that cover 2 has a binomial standard error of
  // 0.0034; the delta method's own error at n = 100 is well under 1%.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> b_dist(0.5, 1.5);
  std::normal_distribution<double> x_dist(2.0, 1.0);
  const int studies = 4000;
  int covered = 0;
  for (int s = 0; s < studies; ++s) {
    RatioOfTotals r;
    for (int i = 0; i < 100; ++i) {
      const double b = b_dist(rng);
      r.add(b * x_dist(rng), b);
    }
    covered += std::abs(r.ratio() - 2.0) <= r.ci95();
  }
  const double share = static_cast<double>(covered) / studies;
  EXPECT_GT(share, 0.935);
  EXPECT_LT(share, 0.965);
}

}  // namespace
}  // namespace infosched
