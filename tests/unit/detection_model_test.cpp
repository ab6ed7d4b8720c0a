// RangeDetectionModel: each fall-off against hand values, its derivative
// against central differences, its batch form at_ranges element by element,
// and the inputs it refuses.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "infosched/errors.hpp"
#include "infosched/sensing/detection_model.hpp"

namespace infosched {
namespace {

constexpr DetectionFalloff kFalloffs[] = {DetectionFalloff::kGaussian, DetectionFalloff::kExponential};

TEST(RangeDetectionModel, HalvesAtTheHalfRangeAndIsConstantWithoutOne) {
  const RangeDetectionModel fading(0.8, 1000.0);
  EXPECT_DOUBLE_EQ(fading.at_range(0.0), 0.8);
  EXPECT_DOUBLE_EQ(fading.at_range(1000.0), 0.4);
  EXPECT_DOUBLE_EQ(fading.at_range(2000.0), 0.8 / 16.0);  // 2^-(2^2)
  const RangeDetectionModel constant(0.7, 0.0);
  EXPECT_DOUBLE_EQ(constant.at_range(1e6), 0.7);
}

TEST(RangeDetectionModel, ExponentialHalvesAtEachHalfRangeAndNoneIsConstant) {
  const RangeDetectionModel exponential(0.8, 1000.0, DetectionFalloff::kExponential);
  EXPECT_DOUBLE_EQ(exponential.at_range(0.0), 0.8);
  EXPECT_DOUBLE_EQ(exponential.at_range(1000.0), 0.4);
  EXPECT_DOUBLE_EQ(exponential.at_range(2000.0), 0.2);
  EXPECT_DOUBLE_EQ(exponential.at_range(500.0), 0.8 / std::sqrt(2.0));
  const RangeDetectionModel none(0.7, 0.0, DetectionFalloff::kNone);
  EXPECT_DOUBLE_EQ(none.at_range(1e6), 0.7);
  EXPECT_EQ(none.derivative_at_range(1e3), 0.0);
}

TEST(RangeDetectionModel, DerivativeIsCentralDifferencesOfAtRange) {
  // A central difference with step h is off by about h^2/6 of the third
  // derivative plus rounding eps f / h: below 1e-7 of the slope here.
  for (const auto falloff : kFalloffs) {
    const RangeDetectionModel model(0.9, 1500.0, falloff);
    for (const double r : {10.0, 700.0, 1500.0, 3100.0}) {
      const double h = 1e-2;
      const double numeric = (model.at_range(r + h) - model.at_range(r - h)) / (2.0 * h);
      EXPECT_NEAR(model.derivative_at_range(r), numeric, 1e-7 * std::abs(numeric) + 1e-15)
          << "fall-off " << static_cast<int>(falloff) << ", range " << r;
    }
  }
}

TEST(RangeDetectionModel, FalloffsAreNamedAsTheParameterSpellsThem) {
  EXPECT_EQ(RangeDetectionModel::falloff_named("gaussian"), DetectionFalloff::kGaussian);
  EXPECT_EQ(RangeDetectionModel::falloff_named("exponential"), DetectionFalloff::kExponential);
  EXPECT_EQ(RangeDetectionModel::falloff_named("none"), DetectionFalloff::kNone);
  EXPECT_THROW(RangeDetectionModel::falloff_named("linear"), ParameterError);
}

TEST(RangeDetectionModel, AtRangesIsAtRangeOfEachRange) {
  const std::vector<double> ranges{0.0, 1e-3, 250.0, 1000.0, 4321.5, 1e5, std::numeric_limits<double>::quiet_NaN()};
  for (const double half_range : {0.0, 1000.0}) {
    for (const auto falloff : kFalloffs) {
      const RangeDetectionModel model(0.9, half_range, falloff);
      std::vector<double> out(ranges.size(), -1.0);
      model.at_ranges(ranges, out);
      for (std::size_t i = 0; i < ranges.size(); ++i) {
        const double expected = model.at_range(ranges[i]);
        if (std::isnan(expected)) {
          EXPECT_TRUE(std::isnan(out[i])) << "half range " << half_range << ", range " << ranges[i];
        } else {
          EXPECT_EQ(out[i], expected) << "half range " << half_range << ", range " << ranges[i];
        }
      }
    }
  }
}

TEST(RangeDetectionModel, RefusesMismatchedArraysAndValuesOutOfRange) {
  const RangeDetectionModel model(0.9, 1000.0);
  const std::vector<double> ranges(3, 10.0);
  std::vector<double> out(2);
  EXPECT_THROW(model.at_ranges(ranges, out), ParameterError);
  EXPECT_THROW(RangeDetectionModel(1.5, 0.0), ParameterError);
  EXPECT_THROW(RangeDetectionModel(0.9, -1.0), ParameterError);
  // A half range that no fall-off reads is a mistake, not a constant.
  EXPECT_THROW(RangeDetectionModel(0.9, 1000.0, DetectionFalloff::kNone), ParameterError);
}

}  // namespace
}  // namespace infosched
