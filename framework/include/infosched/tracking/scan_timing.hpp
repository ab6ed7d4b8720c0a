#pragma once
// When a bearing arrives says whether it can be the emitter's. A target's
// beam turns at a constant rate and a receiver gets its pulse when the beam
// points at it (paper §II), so the bearing z measured then is the beam's angle
// turned by pi:
//   z = theta(t) + pi + noise,   theta(t) = angle + rate (t - time_s),
// whatever the target's position. A track learns its emitter's beam from the
// bearings it takes; once the beam is known, a bearing at a time the beam was
// not pointing along it is almost surely a false alarm, however wide the
// track's own spread of bearings (a receiver inside it).
//
// The tracker uses the timing for the odds of where a measurement came from
// only: the state is still updated from the bearing alone, so the position
// bound stays the bearing-only one (with false alarms set aside at the
// pulses' times: metrics/position_bound.hpp).
//
// Before the beam is known a track's likelihoods are those of Poisson
// arrivals at the emitter's pulse rate (factor 1). The beam is fitted from
// its latest bearings once there are `lock_after` of them: the rate over the
// allowed scan periods and the angle, by weighted least squares on the
// circle. It is taken only if the fit is consistent with the bearings' noise
// and clearly better than any other rate (one receiver's pulses fit every
// multiple of the rate; receivers at other angles tell them apart).

#include <array>
#include <optional>

#include "infosched/math/types.hpp"

namespace infosched {

struct ScanTimingOptions {
  bool enabled = true;
  // The emitters' scan periods lie in [min_period_s, max_period_s]; 0: 2/3
  // and 3/2 of the nominal period (1 / pulse_rate_hz).
  double min_period_s = 0.0;
  double max_period_s = 0.0;
  int lock_after = 5;             // bearings before the beam is fitted
  // Bearings of those kept that a fit may leave out: a false alarm, or the
  // pulses of a second emitter close by that the track took before either
  // beam was known (the fit is of the largest subset that holds, of at
  // least lock_after bearings).
  int fit_may_leave_out = 1;
  double outlier_share = 0.01;    // chance a pulse does not follow the fitted beam
  double lock_margin = 25.0;      // least chi-square gap to the second-best rate
  // On the fit, the track is run again without the bearings it took off the
  // beam (EmitterOrigin, emitter_origin.hpp; early_updates.hpp).
  bool take_back = true;
  // Once the beam is known, a silent interval that holds the time the beam
  // passed a receiver counts that pulse as missed (1 - P_D), instead of
  // Poisson arrivals at the pulse rate (missed_pulses.hpp).
  bool missed_pulses = false;
  // Ranges: tracker_option_keys.cpp (the scan_timing section).
};

// One bearing's reading of the beam: its angle at time_s (z - pi) and the
// bearing's noise variance.
struct BeamObservation {
  double time_s = 0.0;
  double angle = 0.0;     // rad
  double variance = 0.0;  // rad^2, > 0
};

// A track's knowledge of its emitter's beam.
class BeamEstimate {
 public:
  static constexpr int kMaxPending = 8;

  bool locked() const { return locked_; }
  // Locked: the beam's angle and rate at time_s and their covariance.
  double time_s() const { return time_s_; }
  double angle() const { return angle_; }
  double rate() const { return rate_; }
  const Matrix2& covariance() const { return covariance_; }
  int pending() const { return pending_count_; }

  // log of the factor the bearing's arrival time puts on the odds that it
  // came from this emitter, against arrivals at the pulse rate: 0 before the
  // beam is known; else log((1 - outlier_share) 2 pi N(wrap(o.angle -
  // theta(o.time_s)); 0, var theta + o.variance) + outlier_share), which
  // averages to 1 over a scan (exactly, for a beam whose rate is known).
  double log_timing_factor(const BeamObservation& o, double outlier_share) const;

  // Locked: whether the bearing lies within 4 std of the beam at its time
  // (before or after time_s), the gate of the update below.
  bool follows(const BeamObservation& o) const;

  // The estimate after the track took the bearing. Locked: a Kalman update
  // (a bearing more than 4 std off the beam is not used, and three of them in
  // a row forget the beam). Otherwise it is kept, and the beam fitted
  // (fit_beam) once there are lock_after of them, leaving out up to
  // fit_may_leave_out where all do not fit (the largest subset that fits).
  BeamEstimate observed(const BeamObservation& o, double min_rate, double max_rate,
                        const ScanTimingOptions& options) const;

  // A beam known exactly (tests, and the lock below).
  static BeamEstimate known(double time_s, double angle, double rate, const Matrix2& covariance);

 private:
  bool locked_ = false;
  double time_s_ = 0.0, angle_ = 0.0, rate_ = 0.0;
  Matrix2 covariance_ = Matrix2::Zero();
  int misses_ = 0;
  // Not locked: the latest bearings, oldest first (fixed storage: tracks are
  // copied at every measurement).
  std::array<BeamObservation, kMaxPending> pending_{};
  int pending_count_ = 0;
};

// The beam that fits the bearings, rate in [min_rate, max_rate] (rad/s), if
// it is consistent with their noise (chi-square at 0.999) and every other
// rate fits worse by at least `margin` (chi-square); else none. From 3 to
// BeamEstimate::kMaxPending bearings, spanning at least the longest period
// allowed (bearings within one scan leave the rate open).
std::optional<BeamEstimate> fit_beam(const BeamObservation* observations, int count, double min_rate,
                                     double max_rate, double margin);

}  // namespace infosched
