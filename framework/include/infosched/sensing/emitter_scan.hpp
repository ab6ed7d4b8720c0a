#pragma once
// When a rotating radar beam reaches a receiver. A target's beam points at
// angle theta(t) = phase + 2 pi t / T_scan; a receiver at bearing beta(t) from
// the target gets a pulse at the instants theta(t) = beta(t) (mod 2 pi). The
// sweep number (how many turns the beam has made) identifies a pulse
// independently of any policy, which keys its random draws (common random
// numbers).

#include <cstdint>
#include <functional>

#include "infosched/math/types.hpp"

namespace infosched {

struct Pulse {
  double time_s = 0.0;
  std::int64_t sweep = 0;  // floor((theta(t) - beta) / 2 pi) at the pulse: the turn count
};

class EmitterScan {
 public:
  // phase_rad: beam angle at t = 0; scan_period_s > 0.
  EmitterScan(double phase_rad, double scan_period_s);

  double beam_angle(double t) const;
  double scan_period_s() const { return period_s_; }

  // The first pulse strictly after `after_s` reaching a receiver whose bearing
  // from the target at time t is `bearing(t)` (a smooth function; both may
  // move). Solved by fixed-point iteration on the sweep, exact to 1e-9 s for
  // platform and target speeds far below the beam's sweep speed.
  Pulse next_pulse(double after_s, const std::function<double(double)>& bearing) const;

 private:
  double phase_rad_;
  double period_s_;
};

}  // namespace infosched
