#include "infosched/tracking/scan_timing.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <vector>

#include <Eigen/LU>

#include "infosched/math/angles.hpp"

namespace infosched {

namespace {

// Chi-square quantiles at 0.999 for 1..6 degrees of freedom (a fit of up to
// kMaxPending = 8 bearings has count - 2).
constexpr std::array<double, 6> kChiSquare999 = {10.828, 13.816, 16.266, 18.467, 20.515, 22.458};

struct Fit {
  double angle = 0.0;  // at mean_time
  double rate = 0.0;
  double cost = 0.0;   // sum of squared whitened residuals
  Matrix2 covariance = Matrix2::Zero();
};

// Sum of the squared whitened residuals of the bearings against the beam
// (angle at mean_time, rate).
double cost_of(const BeamObservation* o, int n, double mean_time, double angle, double rate) {
  double cost = 0.0;
  for (int k = 0; k < n; ++k) {
    const double r = wrap_angle(o[k].angle - angle - rate * (o[k].time_s - mean_time));
    cost += r * r / o[k].variance;
  }
  return cost;
}

// Gauss-Newton on (angle, rate) from a start close enough that the
// residuals' wrapping does not change (linear least squares once it holds:
// the normal matrix does not depend on the estimate).
Fit refine(const BeamObservation* o, int n, double mean_time, double angle, double rate) {
  Matrix2 normal = Matrix2::Zero();
  for (int k = 0; k < n; ++k) {
    const Vector2 a(1.0, o[k].time_s - mean_time);
    normal += (1.0 / o[k].variance) * a * a.transpose();
  }
  Fit f;
  f.angle = angle;
  f.rate = rate;
  f.covariance = normal.inverse();
  for (int iteration = 0; iteration < 6; ++iteration) {
    Vector2 gradient = Vector2::Zero();
    for (int k = 0; k < n; ++k) {
      const double dt = o[k].time_s - mean_time;
      const double r = wrap_angle(o[k].angle - f.angle - f.rate * dt);
      gradient += (r / o[k].variance) * Vector2(1.0, dt);
    }
    const Vector2 step = f.covariance * gradient;
    f.angle = wrap_angle(f.angle + step(0));
    f.rate += step(1);
    if (std::abs(step(0)) < 1e-12 && std::abs(step(1)) < 1e-12) break;
  }
  f.cost = cost_of(o, n, mean_time, f.angle, f.rate);
  return f;
}

struct Fitted {
  BeamEstimate beam;
  double cost;
};

std::optional<Fitted> fit(const BeamObservation* o, int n, double min_rate, double max_rate, double margin) {
  if (n < 3 || n > BeamEstimate::kMaxPending || !(min_rate > 0.0) || !(max_rate > min_rate)) return std::nullopt;
  double first = o[0].time_s, last = o[0].time_s, weight_total = 0.0, mean_time = 0.0;
  for (int k = 0; k < n; ++k) {
    first = std::min(first, o[k].time_s);
    last = std::max(last, o[k].time_s);
    weight_total += 1.0 / o[k].variance;
    mean_time += o[k].time_s / o[k].variance;
  }
  mean_time /= weight_total;
  // Bearings within one scan leave the rate open.
  const double span = last - first;
  if (!(span * min_rate >= 2.0 * kPi)) return std::nullopt;
  // A grid fine enough that from each point's best angle the residuals'
  // wrapping is right once the grid's nearest rate is refined: the residuals
  // move by at most step / 2 * span < pi / 4.
  const double step = kPi / (2.0 * span);
  const int points = static_cast<int>(std::ceil((max_rate - min_rate) / step)) + 1;
  std::vector<double> cost(static_cast<std::size_t>(points)), angle(static_cast<std::size_t>(points));
  for (int i = 0; i < points; ++i) {
    const double rate = std::min(max_rate, min_rate + i * step);
    double c = 0.0, s = 0.0;
    for (int k = 0; k < n; ++k) {
      const double a = o[k].angle - rate * (o[k].time_s - mean_time);
      c += std::cos(a) / o[k].variance;
      s += std::sin(a) / o[k].variance;
    }
    const double mean = std::atan2(s, c);
    cost[static_cast<std::size_t>(i)] = cost_of(o, n, mean_time, mean, rate);
    angle[static_cast<std::size_t>(i)] = mean;
  }
  // Every local minimum of the grid, refined; the same minimum found twice
  // counts once.
  std::vector<Fit> minima;
  for (int i = 0; i < points; ++i) {
    const auto at = [&](int j) { return cost[static_cast<std::size_t>(j)]; };
    if ((i > 0 && at(i - 1) < at(i)) || (i + 1 < points && at(i + 1) < at(i))) continue;
    const Fit f = refine(o, n, mean_time, angle[static_cast<std::size_t>(i)], std::min(max_rate, min_rate + i * step));
    if (f.rate < min_rate - step || f.rate > max_rate + step) continue;
    const bool seen = std::any_of(minima.begin(), minima.end(),
                                  [&](const Fit& m) { return std::abs(m.rate - f.rate) < 0.25 * step; });
    if (!seen) minima.push_back(f);
  }
  if (minima.empty()) return std::nullopt;
  std::sort(minima.begin(), minima.end(), [](const Fit& a, const Fit& b) { return a.cost < b.cost; });
  const Fit& best = minima.front();
  const int dof = n - 2;
  const double limit = kChiSquare999[static_cast<std::size_t>(dof - 1)];
  if (!(best.cost <= limit)) return std::nullopt;
  if (minima.size() > 1 && minima[1].cost - best.cost < margin) return std::nullopt;
  // Referred to the latest bearing's time.
  const double dt = last - mean_time;
  Matrix2 shift;
  shift << 1.0, dt, 0.0, 1.0;
  return Fitted{BeamEstimate::known(last, wrap_angle(best.angle + best.rate * dt), best.rate,
                                    shift * best.covariance * shift.transpose()),
                best.cost};
}

double normal_density(double r, double variance) {
  return std::exp(-0.5 * r * r / variance) / std::sqrt(2.0 * kPi * variance);
}

}  // namespace

std::optional<BeamEstimate> fit_beam(const BeamObservation* observations, int count, double min_rate,
                                     double max_rate, double margin) {
  auto f = fit(observations, count, min_rate, max_rate, margin);
  if (!f) return std::nullopt;
  return f->beam;
}

BeamEstimate BeamEstimate::known(double time_s, double angle, double rate, const Matrix2& covariance) {
  BeamEstimate b;
  b.locked_ = true;
  b.time_s_ = time_s;
  b.angle_ = wrap_angle(angle);
  b.rate_ = rate;
  b.covariance_ = covariance;
  return b;
}

double BeamEstimate::log_timing_factor(const BeamObservation& o, double outlier_share) const {
  if (!locked_) return 0.0;
  const double dt = o.time_s - time_s_;
  const double variance =
      covariance_(0, 0) + 2.0 * dt * covariance_(0, 1) + dt * dt * covariance_(1, 1) + o.variance;
  const double r = wrap_angle(o.angle - angle_ - rate_ * dt);
  // The wrapped normal; three turns each way are plenty where it is not
  // already flat (a variance of pi^2 is within 1e-4 of uniform).
  double density = 0.0;
  for (int turn = -3; turn <= 3; ++turn) density += normal_density(r + 2.0 * kPi * turn, variance);
  return std::log((1.0 - outlier_share) * 2.0 * kPi * density + outlier_share);
}

bool BeamEstimate::follows(const BeamObservation& o) const {
  if (!locked_) return false;
  const double dt = o.time_s - time_s_;
  const double variance =
      covariance_(0, 0) + 2.0 * dt * covariance_(0, 1) + dt * dt * covariance_(1, 1) + o.variance;
  const double r = wrap_angle(o.angle - angle_ - rate_ * dt);
  return r * r <= 16.0 * variance;
}

BeamEstimate BeamEstimate::observed(const BeamObservation& o, double min_rate, double max_rate,
                                    const ScanTimingOptions& options) const {
  if (locked_) {
    const double dt = o.time_s - time_s_;
    Matrix2 transition;
    transition << 1.0, dt, 0.0, 1.0;
    const Matrix2 predicted = transition * covariance_ * transition.transpose();
    const double innovation_variance = predicted(0, 0) + o.variance;
    const double r = wrap_angle(o.angle - angle_ - rate_ * dt);
    BeamEstimate out = *this;
    if (!follows(o)) {
      // Not the beam's: three in a row and the beam is forgotten.
      if (++out.misses_ < 3) return out;
      BeamEstimate fresh;
      fresh.pending_[0] = o;
      fresh.pending_count_ = 1;
      return fresh;
    }
    const Vector2 gain = predicted.col(0) / innovation_variance;
    out.time_s_ = o.time_s;
    out.angle_ = wrap_angle(angle_ + rate_ * dt + gain(0) * r);
    out.rate_ = rate_ + gain(1) * r;
    out.covariance_ = predicted - gain * predicted.row(0);
    out.covariance_ = 0.5 * (out.covariance_ + out.covariance_.transpose()).eval();
    out.misses_ = 0;
    return out;
  }
  BeamEstimate out = *this;
  if (out.pending_count_ == kMaxPending) {
    std::rotate(out.pending_.begin(), out.pending_.begin() + 1, out.pending_.end());
    --out.pending_count_;
  }
  out.pending_[static_cast<std::size_t>(out.pending_count_++)] = o;
  const int n = out.pending_count_;
  if (n < options.lock_after) return out;
  if (auto f = fit(out.pending_.data(), n, min_rate, max_rate, options.lock_margin)) return f->beam;
  // A false alarm among them, or a second emitter's pulses, spoils the fit:
  // the largest subsets that leave out up to fit_may_leave_out, the best of
  // those that hold at the largest size any does.
  std::array<BeamObservation, kMaxPending> subset{};
  for (int left_out = 1; left_out <= options.fit_may_leave_out && n - left_out >= options.lock_after; ++left_out) {
    std::optional<Fitted> best;
    for (unsigned mask = 0; mask < (1u << n); ++mask) {
      if (std::popcount(mask) != n - left_out) continue;
      int m = 0;
      for (int k = 0; k < n; ++k) {
        if (mask & (1u << k)) subset[static_cast<std::size_t>(m++)] = out.pending_[static_cast<std::size_t>(k)];
      }
      auto f = fit(subset.data(), m, min_rate, max_rate, options.lock_margin);
      if (f && (!best || f->cost < best->cost)) best = std::move(f);
    }
    if (best) return best->beam;
  }
  return out;
}

}  // namespace infosched
