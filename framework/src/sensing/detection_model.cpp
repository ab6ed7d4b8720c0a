#include "infosched/sensing/detection_model.hpp"

#include <algorithm>
#include <cmath>

#include "infosched/errors.hpp"

namespace infosched {

namespace {
const Parameter<double> kDetectionProbability =
    Parameter<double>("detection_probability", "", "P_D of a pulse at close range").defaults_to(1.0).at_least(0.0).at_most(1.0);
const Parameter<double> kHalfRangeM =
    Parameter<double>("detection_half_range_m", "m", "range at which P_D has halved (P_D * 2^-(r/r_half)^2); 0: constant")
        .defaults_to(0.0)
        .at_least(0.0);

// A value given directly (not through a ParameterSet) meets its declaration.
void require_allowed(const Parameter<double>& parameter, double value) {
  const std::string problem = parameter.spec().check(value);
  if (!problem.empty()) throw ParameterError(parameter.name() + " " + problem);
}
}  // namespace

RangeDetectionModel::RangeDetectionModel(double detection_probability, double half_range_m)
    : detection_probability_(detection_probability), half_range_m_(half_range_m) {
  require_allowed(kDetectionProbability, detection_probability_);
  require_allowed(kHalfRangeM, half_range_m_);
}

RangeDetectionModel::RangeDetectionModel(const ParameterSet& p)
    : RangeDetectionModel(p[kDetectionProbability], p[kHalfRangeM]) {}

ParameterSchema RangeDetectionModel::parameters() { return {kDetectionProbability, kHalfRangeM}; }

ParameterSchema RangeDetectionModel::parameters(ParameterSchema own) {
  for (auto& p : parameters()) own.push_back(std::move(p));
  return own;
}

double RangeDetectionModel::at_range(double range_m) const {
  if (half_range_m_ <= 0.0) return detection_probability_;
  const double ratio = range_m / half_range_m_;
  return detection_probability_ * std::exp2(-ratio * ratio);
}

void RangeDetectionModel::at_ranges(std::span<const double> ranges_m, std::span<double> out) const {
  if (ranges_m.size() != out.size()) throw ParameterError("at_ranges: ranges and output differ in size");
  if (half_range_m_ <= 0.0) {
    std::fill(out.begin(), out.end(), detection_probability_);
    return;
  }
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = at_range(ranges_m[i]);
}

double RangeDetectionModel::derivative_at_range(double range_m) const {
  if (half_range_m_ <= 0.0) return 0.0;
  const double ratio = range_m / half_range_m_;
  return -2.0 * std::log(2.0) * ratio / half_range_m_ * at_range(range_m);
}

}  // namespace infosched
