#pragma once
// When a track whose emitter's beam is known should have been heard. A
// receiver gets an emitter's pulse when the beam points at it (paper §II):
// at the times t at which the beam's angle, theta(t) = angle + rate (t -
// time_s) (scan_timing.hpp), equals the direction phi from the target to the
// receiver, modulo 2 pi. A silent interval that holds such a time says more
// than a Poisson arrival at the pulse rate would: the pulse was missed, with
// probability 1 - P_D, where the Poisson model charges exp(-P_D) a scan. So a
// track whose target has gone loses its existence at the pace of the pulses
// it misses, and a component that puts the target where a pulse was due and
// did not come loses its weight.
//
// A pulse is judged once, in the interval in which it became due: when its
// time plus `kGuardStd` of its std (the beam's and phi's, from the
// component's spread across the line to the receiver, and where a moving
// receiver may be since its last report) has passed. The line is taken at
// the pulse's own time: target and receiver move while the beam turns. A pulse the
// track took (TakenPulses) is not missed. Where the times are too uncertain
// to tell (an angular std above kVagueRad) the receiver's detections stay
// those of the Poisson model.

#include <array>
#include <vector>

#include "infosched/math/gaussian_mixture.hpp"
#include "infosched/math/types.hpp"
#include "infosched/model/platform_pose.hpp"
#include "infosched/tracking/scan_timing.hpp"
#include "infosched/tracking/silent_interval.hpp"

namespace infosched {

// The latest pulses a track took from receivers it times, each by its
// platform and arrival time (fixed storage: tracks are copied at every
// measurement).
class TakenPulses {
 public:
  static constexpr int kKept = 8;

  void add(int platform, double time_s);
  // Whether it took a pulse of `platform` within `within_s` of time_s.
  bool holds(int platform, double time_s, double within_s) const;

 private:
  struct Pulse {
    int platform = -1;
    double time_s = 0.0;
  };
  std::array<Pulse, kKept> pulses_{};
  int next_ = 0;
};

inline constexpr double kGuardStd = 4.0;   // a pulse is due at its time plus this many std
inline constexpr double kVagueRad = 0.25;  // beyond this angular std a pulse's time says nothing

// The pulses of a locked `beam` at a receiver that the silent interval
// (from_s, to_s] judges missed, appended to `out` as offsets from from_s
// (clamped into [0, to_s - from_s]) with `detection_probability`. The target
// is the component (at from_s), moving at constant velocity; the receiver
// moves on from `receiver` (position, velocity, time), give or take
// `velocity_change_mps` times the time since (it may have turned), and is on
// `platform`. Returns false,
// appending none, where the receiver cannot be timed (a vague time, the
// receiver at the target).
bool missed_pulses(const BeamEstimate& beam, const GaussianComponent& target, const PlatformPose& receiver,
                   double velocity_change_mps, int platform, const TakenPulses& taken, double from_s, double to_s,
                   double detection_probability, std::vector<MissedPulse>& out);

}  // namespace infosched
