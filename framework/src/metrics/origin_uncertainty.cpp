#include "infosched/metrics/origin_uncertainty.hpp"

#include <array>
#include <cmath>
#include <numbers>

#include "infosched/errors.hpp"

namespace infosched {

namespace {

// Radial grid on [0, 16]: phi(16) ~ e^-128, far below any term that matters.
constexpr int kIntervals = 1600;  // even, for Simpson's rule
constexpr double kRadius = 16.0;
constexpr double kStep = kRadius / kIntervals;

// exp(-r^2 / 2) on the grid, computed once.
const std::array<double, kIntervals + 1>& gaussian_kernel() {
  static const std::array<double, kIntervals + 1> table = [] {
    std::array<double, kIntervals + 1> t{};
    for (int i = 0; i <= kIntervals; ++i) {
      const double r = i * kStep;
      t[static_cast<std::size_t>(i)] = std::exp(-0.5 * r * r);
    }
    return t;
  }();
  return table;
}

}  // namespace

double detection_information_fraction(double clutter_ratio, int dimension) {
  if (!(clutter_ratio >= 0.0) || !std::isfinite(clutter_ratio)) {
    throw ParameterError("detection_information_fraction: the clutter ratio must be finite and >= 0");
  }
  if (dimension < 1) throw ParameterError("detection_information_fraction: the dimension must be >= 1");
  if (clutter_ratio == 0.0) return 1.0;  // exactly: no false alarm to confuse
  const double d = dimension;
  // In polar form, integral f(|u|) du = S_d * integral r^(d-1) f(r) dr with
  // S_d = 2 pi^(d/2) / Gamma(d/2); phi(r) = (2 pi)^(-d/2) exp(-r^2/2).
  const double norm = std::pow(2.0 * std::numbers::pi, -0.5 * d);
  const double surface = 2.0 * std::pow(std::numbers::pi, 0.5 * d) / std::tgamma(0.5 * d);
  const auto& kernel = gaussian_kernel();
  double sum = 0.0;
  for (int i = 0; i <= kIntervals; ++i) {
    const double r = i * kStep;
    const double phi = norm * kernel[static_cast<std::size_t>(i)];
    double power = r;  // r^(d+1)
    for (int k = 0; k < dimension; ++k) power *= r;
    const double f = power * phi * phi / (phi + clutter_ratio);
    const double simpson = (i == 0 || i == kIntervals) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    sum += simpson * f;
  }
  return surface * sum * kStep / 3.0 / d;
}

}  // namespace infosched
