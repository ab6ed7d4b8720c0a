#include "infosched/sensing/detection_model.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "infosched/errors.hpp"

namespace infosched {

namespace {
const Parameter<double> kDetectionProbability =
    Parameter<double>("detection_probability", "", "P_D of a pulse at close range").defaults_to(1.0).at_least(0.0).at_most(1.0);
const Parameter<double> kHalfRangeM =
    Parameter<double>("detection_half_range_m", "m", "range at which P_D has halved (detection_falloff); 0: constant")
        .defaults_to(0.0)
        .at_least(0.0);
const Parameter<std::string> kFalloff =
    Parameter<std::string>("detection_falloff",
                           "how P_D falls with range r: gaussian P_D * 2^-(r/r_half)^2, exponential P_D * "
                           "2^-(r/r_half), none (constant; detection_half_range_m must then be 0)")
        .defaults_to("gaussian")
        .one_of({"gaussian", "exponential", "none"});

// A value given directly (not through a ParameterSet) meets its declaration.
void require_allowed(const Parameter<double>& parameter, double value) {
  const std::string problem = parameter.spec().check(value);
  if (!problem.empty()) throw ParameterError(parameter.name() + " " + problem);
}
}  // namespace

RangeDetectionModel::RangeDetectionModel(double detection_probability, double half_range_m, DetectionFalloff falloff)
    : detection_probability_(detection_probability), half_range_m_(half_range_m), falloff_(falloff) {
  require_allowed(kDetectionProbability, detection_probability_);
  require_allowed(kHalfRangeM, half_range_m_);
  if (falloff_ == DetectionFalloff::kNone && half_range_m_ > 0.0) {
    throw ParameterError("detection_half_range_m is " + std::to_string(half_range_m_) +
                         " but detection_falloff is none: give a fall-off (gaussian or exponential), or a half "
                         "range of 0");
  }
  if (falloff_ == DetectionFalloff::kNone) half_range_m_ = 0.0;
}

RangeDetectionModel::RangeDetectionModel(const ParameterSet& p)
    : RangeDetectionModel(p[kDetectionProbability], p[kHalfRangeM], falloff_named(p[kFalloff])) {}

ParameterSchema RangeDetectionModel::parameters() { return {kDetectionProbability, kHalfRangeM, kFalloff}; }

DetectionFalloff RangeDetectionModel::falloff_named(std::string_view name) {
  if (name == "gaussian") return DetectionFalloff::kGaussian;
  if (name == "exponential") return DetectionFalloff::kExponential;
  if (name == "none") return DetectionFalloff::kNone;
  throw ParameterError("detection_falloff '" + std::string(name) + "': expected gaussian, exponential or none");
}

ParameterSchema RangeDetectionModel::parameters(ParameterSchema own) {
  for (auto& p : parameters()) own.push_back(std::move(p));
  return own;
}

double RangeDetectionModel::at_range(double range_m) const {
  if (half_range_m_ <= 0.0) return detection_probability_;
  const double ratio = range_m / half_range_m_;
  return detection_probability_ * std::exp2(falloff_ == DetectionFalloff::kExponential ? -ratio : -ratio * ratio);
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
  const double log_slope = falloff_ == DetectionFalloff::kExponential ? 1.0 : 2.0 * ratio;  // of -log2 P_D, per ratio
  return -std::log(2.0) * log_slope / half_range_m_ * at_range(range_m);
}

}  // namespace infosched
