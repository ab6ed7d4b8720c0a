#pragma once
// When a rotating radar beam reaches a receiver. A target's beam points at
// angle theta(t) = phase + 2 pi t / T_scan; a receiver at bearing beta(t) from
// the target gets a pulse at the instants theta(t) = beta(t) (mod 2 pi). The
// sweep number (how many turns the beam has made) identifies a pulse
// independently of any policy, which keys its random draws (common random
// numbers).

#include <functional>

#include "infosched/math/types.hpp"

namespace infosched {


class EmitterScan {
 public:
  // phase_rad: beam angle at t = 0; scan_period_s > 0.
  EmitterScan(double phase_rad, double scan_period_s);

  double beam_angle(double t) const;
  double scan_period_s() const { return period_s_; }

  // The time of the first pulse after `after_s` reaching a receiver whose
  // bearing from the target at time t is `bearing(t)` (continuous; both may
  // move): the first instant the beam points along it, to about 1e-12 s,
  // found by marching up to a quarter scan at a time (shorter where the
  // bearing turns fast) and solving within the step that crosses. Exact also where the bearing turns as fast as
  // the beam or faster (a receiver metres from the target). Infinity if the
  // beam does not meet the receiver within ten scans (a receiver turning with
  // the beam). To step from one pulse to the next, pass a time a fraction of
  // a scan after the previous pulse, so rounding cannot find the same pulse
  // twice.
  double next_pulse(double after_s, const std::function<double(double)>& bearing) const;

 private:
  double phase_rad_;
  double period_s_;
};

}  // namespace infosched
