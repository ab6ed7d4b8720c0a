// RangeDetectionModel: P_D * 2^-(r / r_half)^2 against hand values, its
// batch form at_ranges element by element, and the inputs it refuses.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "infosched/errors.hpp"
#include "infosched/sensing/detection_model.hpp"

namespace infosched {
namespace {

TEST(RangeDetectionModel, HalvesAtTheHalfRangeAndIsConstantWithoutOne) {
  const RangeDetectionModel fading(0.8, 1000.0);
  EXPECT_DOUBLE_EQ(fading.at_range(0.0), 0.8);
  EXPECT_DOUBLE_EQ(fading.at_range(1000.0), 0.4);
  EXPECT_DOUBLE_EQ(fading.at_range(2000.0), 0.8 / 16.0);  // 2^-(2^2)
  const RangeDetectionModel constant(0.7, 0.0);
  EXPECT_DOUBLE_EQ(constant.at_range(1e6), 0.7);
}

TEST(RangeDetectionModel, AtRangesIsAtRangeOfEachRange) {
  const std::vector<double> ranges{0.0, 1e-3, 250.0, 1000.0, 4321.5, 1e5, std::numeric_limits<double>::quiet_NaN()};
  for (const double half_range : {0.0, 1000.0}) {
    const RangeDetectionModel model(0.9, half_range);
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

TEST(RangeDetectionModel, RefusesMismatchedArraysAndValuesOutOfRange) {
  const RangeDetectionModel model(0.9, 1000.0);
  const std::vector<double> ranges(3, 10.0);
  std::vector<double> out(2);
  EXPECT_THROW(model.at_ranges(ranges, out), ParameterError);
  EXPECT_THROW(RangeDetectionModel(1.5, 0.0), ParameterError);
  EXPECT_THROW(RangeDetectionModel(0.9, -1.0), ParameterError);
}

}  // namespace
}  // namespace infosched
