#include "infosched/metrics/ratio_of_totals.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace infosched {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kZ95 = 1.959963984540054;
}  // namespace

void RatioOfTotals::add(double a, double b) {
  ++n_;
  const double da = a - mean_a_, db = b - mean_b_;
  mean_a_ += da / n_;
  mean_b_ += db / n_;
  m_aa_ += da * (a - mean_a_);
  m_bb_ += db * (b - mean_b_);
  m_ab_ += da * (b - mean_b_);
}

double RatioOfTotals::ratio() const { return mean_b_ > 0.0 ? mean_a_ / mean_b_ : kNaN; }

double RatioOfTotals::ci95() const {
  const double r = ratio();
  if (n_ < 2 || std::isnan(r)) return kNaN;
  // sum (d_i - mean d)^2 with mean d = mean_a - r mean_b = 0.
  const double ss = std::max(0.0, m_aa_ - 2.0 * r * m_ab_ + r * r * m_bb_);
  const double variance = ss / (n_ - 1) / (n_ * mean_b_ * mean_b_);
  return kZ95 * std::sqrt(variance);
}

std::pair<double, double> RatioOfTotals::sqrt_ci95() const {
  const double r = ratio(), h = ci95();
  if (std::isnan(r) || std::isnan(h)) return {kNaN, kNaN};
  return {std::sqrt(std::max(0.0, r - h)), std::sqrt(r + h)};
}

}  // namespace infosched
