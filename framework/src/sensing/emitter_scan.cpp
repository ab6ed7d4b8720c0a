#include "infosched/sensing/emitter_scan.hpp"

#include <cmath>

#include "infosched/errors.hpp"
#include "infosched/math/angles.hpp"

namespace infosched {

EmitterScan::EmitterScan(double phase_rad, double scan_period_s)
    : phase_rad_(phase_rad), period_s_(scan_period_s) {
  if (!(period_s_ > 0.0)) throw ParameterError("scan_period_s must be > 0");
}

double EmitterScan::beam_angle(double t) const { return phase_rad_ + 2.0 * kPi * t / period_s_; }

double EmitterScan::next_pulse(double after_s, const std::function<double(double)>& bearing) const {
  const double omega = 2.0 * kPi / period_s_;
  // Unwrap the bearing around its value at `after_s`, so a bearing crossing
  // +-pi does not shift the pulse by a whole turn.
  const double bearing0 = bearing(after_s);
  const auto unwrapped = [&](double t) { return bearing0 + wrap_angle(bearing(t) - bearing0); };
  const double turn = std::floor((beam_angle(after_s) - bearing0) / (2.0 * kPi)) + 1.0;
  double t = after_s;
  for (int iteration = 0; iteration < 50; ++iteration) {
    // Solve beam_angle(t) = bearing(t) + 2 pi turn with the bearing frozen at t.
    const double next = (unwrapped(t) + 2.0 * kPi * turn - phase_rad_) / omega;
    const bool converged = std::abs(next - t) < 1e-10;
    t = next;
    if (converged) break;
  }
  if (!(t > after_s)) {
    // The bearing moved against the beam across `after_s`: look a little later.
    return next_pulse(after_s + 1e-3 * period_s_, bearing);
  }
  return t;
}

}  // namespace infosched
