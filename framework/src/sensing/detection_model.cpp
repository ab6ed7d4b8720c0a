#include "infosched/sensing/detection_model.hpp"

#include <cmath>

#include "infosched/errors.hpp"

namespace infosched {

RangeDetectionModel::RangeDetectionModel(double detection_probability, double half_range_m)
    : detection_probability_(detection_probability), half_range_m_(half_range_m) {
  if (!(detection_probability_ >= 0.0 && detection_probability_ <= 1.0)) {
    throw ParameterError("detection_probability must be in [0, 1]");
  }
  if (!(half_range_m_ >= 0.0)) throw ParameterError("detection_half_range_m must be >= 0");
}

RangeDetectionModel::RangeDetectionModel(const ParameterSet& p)
    : RangeDetectionModel(p.real("detection_probability"), p.real("detection_half_range_m")) {}

ParameterSchema RangeDetectionModel::parameters() {
  return {ParameterSpec::real("detection_probability", "", "P_D of a pulse at close range")
              .defaults_to(1.0)
              .at_least(0.0)
              .at_most(1.0),
          ParameterSpec::real("detection_half_range_m", "m",
                              "range at which P_D has halved (P_D * 2^-(r/r_half)^2); 0: constant")
              .defaults_to(0.0)
              .at_least(0.0)};
}

double RangeDetectionModel::at_range(double range_m) const {
  if (half_range_m_ <= 0.0) return detection_probability_;
  const double ratio = range_m / half_range_m_;
  return detection_probability_ * std::exp2(-ratio * ratio);
}

double RangeDetectionModel::derivative_at_range(double range_m) const {
  if (half_range_m_ <= 0.0) return 0.0;
  const double ratio = range_m / half_range_m_;
  return -2.0 * std::log(2.0) * ratio / half_range_m_ * at_range(range_m);
}

}  // namespace infosched
