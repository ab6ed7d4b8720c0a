#include "infosched/metrics/position_bound.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "infosched/errors.hpp"
#include "infosched/math/spd.hpp"
#include "infosched/metrics/origin_uncertainty.hpp"
#include "infosched/model/constant_velocity.hpp"
#include "infosched/tracking/timed_bearing.hpp"

namespace infosched {

namespace {

// Covariance form of the prediction keeps the recursion stable: P = J^-1.
StateMatrix predict_covariance(const StateMatrix& p, double q, double tau) {
  if (tau <= 0.0) return p;
  const StateMatrix f = cv_transition(tau);
  return symmetrised(StateMatrix(f * p * f.transpose() + cv_process_noise(q, tau)));
}

// c of origin_uncertainty.hpp: the receiver's false-alarm intensity in
// whitened measurement coordinates over the emitter's detection rate.
double clutter_ratio(double false_alarm_rate_hz, const MeasurementMatrix& r, const MeasurementSpace& space,
                     double pulse_period_s, double pd) {
  if (false_alarm_rate_hz <= 0.0 || pd <= 0.0) return 0.0;
  const double whitened_volume = std::sqrt(r.determinant());
  return false_alarm_rate_hz * whitened_volume / space.volume() * pulse_period_s / pd;
}

}  // namespace

std::vector<int> match_initial_tracks(const Truth& truth, const TrackerOptions& tracker) {
  const auto& tracks = tracker.model.initial_tracks;
  const auto& targets = truth.targets();
  std::vector<int> target_of(tracks.size(), -1);
  // Greedy on the squared Mahalanobis distance of each present target's true
  // state under each track's moment-matched Gaussian: exact for the usual
  // case of tracks that each sit near one target.
  struct Pair {
    double d2;
    std::size_t track, target;
  };
  std::vector<Pair> pairs;
  for (std::size_t a = 0; a < tracks.size(); ++a) {
    const StateVector mean = tracks[a].mean();
    const Eigen::LDLT<StateMatrix> ldlt(tracks[a].covariance());
    for (std::size_t i = 0; i < targets.size(); ++i) {
      if (!targets[i].present(0.0)) continue;
      const StateVector e = targets[i].state(0.0) - mean;
      pairs.push_back({e.dot(ldlt.solve(e)), a, i});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) {
    return x.d2 < y.d2 || (x.d2 == y.d2 && (x.track < y.track || (x.track == y.track && x.target < y.target)));
  });
  std::vector<bool> target_taken(targets.size(), false);
  for (const Pair& pr : pairs) {
    if (target_of[pr.track] >= 0 || target_taken[pr.target]) continue;
    target_of[pr.track] = static_cast<int>(pr.target);
    target_taken[pr.target] = true;
  }
  return target_of;
}

std::vector<std::vector<double>> position_bound_mse(const Scenario& scenario, const Truth& truth,
                                                    const std::vector<PulseRecord>& pulses,
                                                    const std::vector<double>& times,
                                                    const TrackerOptions& tracker) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::size_t n = scenario.targets.size();
  std::vector<std::vector<double>> out(times.size(), std::vector<double>(n, nan));
  const std::vector<int> initial_target = match_initial_tracks(truth, tracker);
  const bool birth_on = tracker.model.birth_rate_hz > 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const TargetTrajectory& target = truth.targets()[i];
    const double q = target.spec().process_noise_q;
    bool started = false;
    StateMatrix p = StateMatrix::Identity();
    double t_p = 0.0;
    for (std::size_t a = 0; a < initial_target.size(); ++a) {
      if (initial_target[a] != static_cast<int>(i)) continue;
      p = tracker.model.initial_tracks[a].covariance();
      started = true;
    }
    if (!started && !birth_on) continue;  // the tracker can never start it
    std::size_t k = 0;
    const auto emit_until = [&](double t) {
      for (; k < times.size() && times[k] < t; ++k) {
        if (started && target.present(times[k])) {
          const StateMatrix pk = predict_covariance(p, q, times[k] - t_p);
          out[k][i] = pk(kX, kX) + pk(kY, kY);
        }
      }
    };
    for (const PulseRecord& pulse : pulses) {
      if (pulse.target != static_cast<int>(i)) continue;
      emit_until(pulse.time_s);
      const SensorInstance& instance =
          scenario.platforms[static_cast<std::size_t>(pulse.platform)].sensors[static_cast<std::size_t>(pulse.sensor)];
      const SensorModel& sensor = *instance.model;
      const StateVector x = target.state(pulse.time_s);
      try {
        if (!started) {
          if (!pulse.detected) continue;
          const MeasurementVector z = sensor.measure(x, pulse.pose, pulse.setting);
          p = sensor.birth_density(z, pulse.pose, pulse.setting, tracker.model.birth).covariance();
          started = true;
        } else {
          const StateMatrix pred = predict_covariance(p, q, pulse.time_s - t_p);
          const MeasurementJacobian h = sensor.jacobian(x, pulse.pose, pulse.setting);
          const MeasurementMatrix r = sensor.noise_covariance(x, pulse.pose, pulse.setting);
          const double pd = sensor.detection_probability(x, pulse.pose, pulse.setting);
          // A tracker that reads a bearing's arrival time against the beam
          // can tell the emitter's pulse from every false alarm at another
          // time: the clutter-free information.
          const bool timed =
              timed_bearing(tracker.scan_timing, instance.arrival.fixed_rate, sensor, pulse.pose, pulse.setting)
                  .has_value();
          const double fraction =
              timed ? 1.0
                    : detection_information_fraction(
                          clutter_ratio(instance.false_alarm_rate_hz, r,
                                        sensor.measurement_space(pulse.pose, pulse.setting),
                                        instance.arrival.fixed_rate ? instance.arrival.period_s
                                                                    : target.spec().scan_period_s,
                                        pd),
                          static_cast<int>(r.rows()));
          const StateMatrix j = StateMatrix(pred.inverse()) + pd * fraction * h.transpose() * r.inverse() * h;
          p = symmetrised(StateMatrix(j.inverse()));
        }
        t_p = pulse.time_s;
      } catch (const DegenerateGeometryError&) {
        continue;
      }
    }
    emit_until(std::numeric_limits<double>::infinity());
  }
  return out;
}

}  // namespace infosched
