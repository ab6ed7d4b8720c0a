#pragma once
// The detection probability model shared by the built-in receivers: a
// constant P_D, optionally falling off with range as P_D * 2^-(r / r_half)^2
// (halved at r_half). Declares its own plugin parameters so every sensor that
// uses it spells them the same way.

#include <span>

#include "infosched/parameters/parameter.hpp"

namespace infosched {

class RangeDetectionModel {
 public:
  // `detection_probability` in [0, 1]; `half_range_m` >= 0 (0: constant).
  RangeDetectionModel(double detection_probability, double half_range_m);
  // From the parameters declared by parameters().
  explicit RangeDetectionModel(const ParameterSet& p);

  // detection_probability and detection_half_range_m.
  static ParameterSchema parameters();
  // A sensor's own parameters followed by those two: its whole schema.
  static ParameterSchema parameters(ParameterSchema own);

  double at_range(double range_m) const;
  // at_range of every range (the arrays are of one size), without a call
  // per range where P_D is constant.
  void at_ranges(std::span<const double> ranges_m, std::span<double> out) const;
  // d at_range / d range_m.
  double derivative_at_range(double range_m) const;

 private:
  double detection_probability_;
  double half_range_m_;
};

}  // namespace infosched
