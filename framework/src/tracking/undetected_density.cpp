#include "infosched/tracking/undetected_density.hpp"

#include <cmath>
#include <numeric>

#include "infosched/errors.hpp"

namespace infosched {

namespace {
// A grid beyond this many cells costs every reward evaluation more than the
// tracked belief does.
constexpr double kMaxCells = 10000.0;
}  // namespace

std::string UndetectedOptions::validate() const {
  if (!enabled()) {
    if (x_max_m != x_min_m || y_max_m != y_min_m) return "undetected.x_max_m must be greater than undetected.x_min_m";
    if (expected_targets > 0.0 || appearance_rate_hz > 0.0 || births) {
      return "undetected: expected_targets, appearance_rate_hz and births need a region (x_min_m < x_max_m, y_min_m < "
             "y_max_m)";
    }
    return {};
  }
  if (!(y_max_m > y_min_m)) return "undetected.y_max_m must be greater than undetected.y_min_m";
  if (!(cell_m > 0.0) || !std::isfinite(cell_m)) return "undetected.cell_m must be > 0";
  const double cells = std::ceil((x_max_m - x_min_m) / cell_m) * std::ceil((y_max_m - y_min_m) / cell_m);
  if (!(cells <= kMaxCells)) {
    return "undetected: the region holds " + std::to_string(static_cast<long long>(cells)) +
           " cells of cell_m; at most " + std::to_string(static_cast<int>(kMaxCells)) + " (a larger cell_m)";
  }
  if (!(expected_targets >= 0.0) || !std::isfinite(expected_targets)) {
    return "undetected.expected_targets must be finite and >= 0";
  }
  if (!(appearance_rate_hz >= 0.0) || !std::isfinite(appearance_rate_hz)) {
    return "undetected.appearance_rate_hz must be finite and >= 0";
  }
  return {};
}

UndetectedDensity::UndetectedDensity(const UndetectedOptions& options, double target_lifetime_s) {
  if (auto problem = options.validate(); !problem.empty()) throw ParameterError(problem);
  if (!(target_lifetime_s > 0.0)) throw ParameterError("undetected density: the target lifetime must be > 0");
  death_rate_hz_ = 1.0 / target_lifetime_s;
  if (!options.enabled()) return;
  const double area = (options.x_max_m - options.x_min_m) * (options.y_max_m - options.y_min_m);
  for (double y = options.y_min_m; y < options.y_max_m; y += options.cell_m) {
    const double height = std::min(options.cell_m, options.y_max_m - y);
    for (double x = options.x_min_m; x < options.x_max_m; x += options.cell_m) {
      const double width = std::min(options.cell_m, options.x_max_m - x);
      const double share = width * height / area;
      centres_.emplace_back(x + 0.5 * width, y + 0.5 * height);
      sizes_.emplace_back(width, height);
      expected_.push_back(options.expected_targets * share);
      appearance_hz_.push_back(options.appearance_rate_hz * share);
    }
  }
}

double UndetectedDensity::total() const { return std::accumulate(expected_.begin(), expected_.end(), 0.0); }

StateVector UndetectedDensity::cell_mean(std::size_t c) const {
  StateVector x = StateVector::Zero();
  x[kX] = centres_.at(c).x();
  x[kY] = centres_.at(c).y();
  return x;
}

StateMatrix UndetectedDensity::cell_covariance(std::size_t c, double velocity_std_mps) const {
  const Vector2 size = sizes_.at(c);
  StateMatrix p = StateMatrix::Zero();
  p(kX, kX) = size.x() * size.x() / 12.0;
  p(kY, kY) = size.y() * size.y() / 12.0;
  p(kVx, kVx) = velocity_std_mps * velocity_std_mps;
  p(kVy, kVy) = velocity_std_mps * velocity_std_mps;
  return p;
}

void UndetectedDensity::predicted(double tau_s, std::span<const double> detection_rates_hz,
                                  std::span<double> out) const {
  if (detection_rates_hz.size() != expected_.size() || out.size() != expected_.size()) {
    throw ParameterError("undetected density: one detection rate and one output per cell");
  }
  if (!(tau_s >= 0.0)) throw ParameterError("undetected density: the interval must be >= 0");
  // Every rate checked before any is used: advance() writes in place, and a
  // refused interval must leave the density as it was.
  for (const double rate : detection_rates_hz) {
    if (!(rate >= 0.0)) throw NumericalError("undetected density: a detection rate is not >= 0");
  }
  for (std::size_t c = 0; c < expected_.size(); ++c) {
    // lambda e^{-h tau} + b / h (1 - e^{-h tau}), h = mu + Lambda > 0.
    const double hazard = death_rate_hz_ + detection_rates_hz[c];
    const double gone = -std::expm1(-hazard * tau_s);
    out[c] = expected_[c] * (1.0 - gone) + appearance_hz_[c] / hazard * gone;
  }
}

void UndetectedDensity::advance(double tau_s, std::span<const double> detection_rates_hz) {
  predicted(tau_s, detection_rates_hz, expected_);
}

}  // namespace infosched
