#include "infosched/sensing/emitter_scan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "infosched/errors.hpp"
#include "infosched/math/angles.hpp"

namespace infosched {

namespace {

// How far ahead a pulse is looked for before the receiver is taken to turn
// with the beam and never meet it.
constexpr double kSearchScans = 10.0;
// Steps this short (in scans) need not keep the bearing slower than the beam.
constexpr double kShortStepScans = 1.0 / 32.0;

}  // namespace

EmitterScan::EmitterScan(double phase_rad, double scan_period_s)
    : phase_rad_(phase_rad), period_s_(scan_period_s) {
  if (!(period_s_ > 0.0)) throw ParameterError("scan_period_s must be > 0");
}

double EmitterScan::beam_angle(double t) const { return phase_rad_ + 2.0 * kPi * t / period_s_; }

double EmitterScan::next_pulse(double after_s, const std::function<double(double)>& bearing) const {
  // The beam's lead over the receiver's bearing, f(t) = beam(t) - bearing(t)
  // with the bearing unwrapped, is continuous; a pulse is where it crosses a
  // multiple of 2 pi, from either side (a receiver that turns about the
  // target faster than the beam is overtaken backwards). March in steps over
  // which the bearing turns by under half a radian and, unless the step is
  // short, at under a quarter of the beam's rate (f then rises through it),
  // halving them where it turns faster, then solve within the step that
  // crosses. A fixed-point
  // iteration on beam(t) = bearing(t) does not converge where the bearing
  // turns about as fast as the beam (a receiver metres from the target).
  const double omega = 2.0 * kPi / period_s_;
  const double longest_step = 0.25 * period_s_, shortest_step = 1e-9 * period_s_;
  double t0 = after_s, unwrapped0 = bearing(after_s);
  const double lead0 = beam_angle(t0) - unwrapped0;
  const double low = 2.0 * kPi * std::floor(lead0 / (2.0 * kPi)), high = low + 2.0 * kPi;
  // First try to step just past where a receiver whose bearing stays put
  // would get its pulse.
  double step = std::clamp(1.02 * (high - lead0) / omega, 1e-6 * period_s_, longest_step);
  while (t0 < after_s + kSearchScans * period_s_) {
    const double t1 = t0 + step;
    const double unwrapped1 = unwrapped0 + wrap_angle(bearing(t1) - unwrapped0);
    const double turned = std::abs(unwrapped1 - unwrapped0);
    const bool fast = turned > 0.25 * omega * step && step > kShortStepScans * period_s_;
    if ((turned > 0.5 || fast) && step > shortest_step) {
      step *= 0.5;
      continue;
    }
    const double lead1 = beam_angle(t1) - unwrapped1;
    // A lead on `low` at after_s itself is a pulse at after_s, which does not count.
    const bool up = lead1 >= high, down = lead1 < low || (lead1 == low && t0 > after_s);
    if (up || down) {
      const double level = up ? high : low;
      // Within the step the bearing turns by under a radian: unwrapped
      // around its value at t0. Regula falsi (Illinois) on the bracket.
      const auto excess = [&](double t) {
        return beam_angle(t) - (unwrapped0 + wrap_angle(bearing(t) - unwrapped0)) - level;
      };
      double a = t0, fa = beam_angle(t0) - unwrapped0 - level, b = t1, fb = lead1 - level;
      int side = 0;
      for (int iteration = 0; iteration < 100 && b - a > 1e-13 * (1.0 + std::abs(b)); ++iteration) {
        const double c = fa == fb ? 0.5 * (a + b) : std::clamp(b - fb * (b - a) / (fb - fa), a, b);
        const double fc = excess(c);
        if (fc == 0.0) {
          a = b = c;
          break;
        }
        if ((fc > 0.0) == (fb > 0.0)) {
          b = c;
          fb = fc;
          if (side == -1) fa *= 0.5;
          side = -1;
        } else {
          a = c;
          fa = fc;
          if (side == 1) fb *= 0.5;
          side = 1;
        }
      }
      if (b > after_s) return b;
    }
    t0 = t1;
    unwrapped0 = unwrapped1;
    step = std::min(longest_step, 2.0 * step);
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace infosched
