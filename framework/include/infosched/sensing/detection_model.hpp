#pragma once
// The detection probability model shared by the built-in receivers: P_D at
// close range, optionally falling off with range r and halved at r_half:
//   gaussian:     P_D * 2^-(r / r_half)^2   (a receiver's sensitivity limit)
//   exponential:  P_D * 2^-(r / r_half)     (a path loss with a soft edge)
//   none:         P_D
// r_half = 0 is a constant P_D whatever the fall-off. Declares its own plugin
// parameters so every sensor that uses it spells them the same way.

#include <span>
#include <string_view>

#include "infosched/parameters/parameter.hpp"

namespace infosched {

enum class DetectionFalloff { kGaussian, kExponential, kNone };

class RangeDetectionModel {
 public:
  // `detection_probability` in [0, 1]; `half_range_m` >= 0 (0: constant).
  // Throws ParameterError outside those, and for a half range with no
  // fall-off (it would say nothing).
  RangeDetectionModel(double detection_probability, double half_range_m,
                      DetectionFalloff falloff = DetectionFalloff::kGaussian);
  // From the parameters declared by parameters().
  explicit RangeDetectionModel(const ParameterSet& p);

  // detection_probability, detection_half_range_m and detection_falloff.
  static ParameterSchema parameters();
  // A sensor's own parameters followed by those three: its whole schema.
  static ParameterSchema parameters(ParameterSchema own);
  // "gaussian", "exponential" or "none" (the parameter's values); throws
  // ParameterError for another name.
  static DetectionFalloff falloff_named(std::string_view name);

  double at_range(double range_m) const;
  // at_range of every range (the arrays are of one size), without a call
  // per range where P_D is constant.
  void at_ranges(std::span<const double> ranges_m, std::span<double> out) const;
  // d at_range / d range_m.
  double derivative_at_range(double range_m) const;

 private:
  double detection_probability_;
  double half_range_m_;  // 0: constant
  DetectionFalloff falloff_;
};

}  // namespace infosched
