#include "infosched/sim/engine.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "infosched/errors.hpp"
#include "infosched/math/angles.hpp"
#include "infosched/sim/decide.hpp"

namespace infosched {

namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

// The state of the world under one policy as the loop advances.
class Run {
 public:
  Run(const Scenario& scenario, const Truth& truth, const Policy& policy, Estimator* estimator,
      const Probe& probe)
      : scenario_(scenario), truth_(truth), policy_(policy), estimator_(estimator), probe_(probe) {
    if (policy_.platforms.size() != scenario_.platforms.size()) {
      throw ParameterError("policy '" + policy_.name + "' has choices for " +
                           std::to_string(policy_.platforms.size()) + " platforms, the scenario has " +
                           std::to_string(scenario_.platforms.size()));
    }
    for (const auto& p : scenario_.platforms) motions_.push_back(p.motion);
    next_clutter_.assign(scenario_.platforms.size(), 0);
    last_pulse_s_.assign(scenario_.platforms.size(), std::vector<double>(scenario_.targets.size(), -kNever));
    pulse_count_.assign(scenario_.platforms.size(), std::vector<std::int64_t>(scenario_.targets.size(), 0));
  }

  RunRecord execute() {
    decide(0.0);
    double now = 0.0;
    std::size_t next_probe = 0;
    const auto probe_until = [&](double t) {
      while (next_probe < probe_.times.size() && probe_.times[next_probe] <= t) {
        if (probe_.at) probe_.at(probe_.times[next_probe]);
        ++next_probe;
      }
    };
    while (true) {
      const Event e = next_event(now);
      if (!(e.time_s <= scenario_.duration_s)) break;
      // Probes see the belief before the measurements at or after their time.
      probe_until(std::nextafter(e.time_s, -kNever));
      now = e.time_s;
      if (e.target >= 0) {
        const auto p = static_cast<std::size_t>(e.platform), i = static_cast<std::size_t>(e.target);
        last_pulse_s_[p][i] = e.time_s;
        pulse_count_[p][i] = e.index + 1;
      } else {
        ++next_clutter_[static_cast<std::size_t>(e.platform)];
      }
      if (handle(e)) decide(now);
    }
    probe_until(scenario_.duration_s);
    return std::move(record_);
  }

 private:
  struct Event {
    double time_s = kNever;
    int platform = -1;
    int target = -1;  // -1: false alarm
    std::int64_t index = 0;  // pulse count of the (platform, target) pair, or clutter index
  };

  // The next event at or after `now` that has not been handled: several
  // events may share a time stamp (two receivers sampling at once, one
  // receiver seeing two targets), and each is handled, in a fixed order:
  // pulses before false alarms, then the lower platform, then the lower target.
  Event next_event(double now) {
    Event best;
    for (std::size_t p = 0; p < motions_.size(); ++p) {
      for (std::size_t i = 0; i < truth_.targets().size(); ++i) {
        const TargetTrajectory& target = truth_.targets()[i];
        if (now > target.spec().disappear_s) continue;
        const double from = std::max(now, target.spec().appear_s);
        const PlatformMotion& motion = motions_[p];
        const auto bearing = [&](double t) {
          const Vector2 d = motion.pose(t).position - position_of(target.state(t));
          return std::atan2(d.y(), d.x());
        };
        const SensorInstance& active =
            scenario_.platforms[p].sensors[static_cast<std::size_t>(current_[p].sensor)];
        double t = kNever;
        std::int64_t index = pulse_count_[p][i];
        if (active.arrival.fixed_rate) {
          // The first sample k of this pair after `from`, keyed by k itself.
          const ArrivalModel& a = active.arrival;
          index = std::max<std::int64_t>(index, static_cast<std::int64_t>(std::floor((from - a.phase_s) / a.period_s)));
          for (;; ++index) {
            auto rng = truth_.generator(Stream::kArrivalJitter, i, p, static_cast<std::uint64_t>(index));
            t = a.phase_s + static_cast<double>(index) * a.period_s + a.jitter_s * (2.0 * uniform01(rng) - 1.0);
            if (t >= from && t > last_pulse_s_[p][i]) break;
          }
        } else {
          // A quarter scan after this pair's last pulse: rounding cannot find it again.
          const double not_before = last_pulse_s_[p][i] + 0.25 * truth_.emitters()[i].scan_period_s();
          // next_pulse is strictly after its argument: a pulse at `from` counts.
          t = truth_.emitters()[i].next_pulse(std::max(std::nextafter(from, -kNever), not_before), bearing);
        }
        if (!target.present(t)) continue;
        // Ties (simultaneous pulses) go to the lower platform, then target index.
        if (t < best.time_s) best = Event{t, static_cast<int>(p), static_cast<int>(i), index};
      }
      const auto& clutter = truth_.clutter_times()[p];
      auto& k = next_clutter_[p];
      while (k < clutter.size() && clutter[k] < now) ++k;
      if (k < clutter.size() && clutter[k] < best.time_s) {
        best = Event{clutter[k], static_cast<int>(p), -1, static_cast<std::int64_t>(k)};
      }
    }
    return best;
  }

  // Returns true if a measurement was received (and a decision is due).
  bool handle(const Event& e) {
    const auto p = static_cast<std::size_t>(e.platform);
    const PlatformAction& active = current_[p];
    const SensorInstance& sensor = scenario_.platforms[p].sensors[static_cast<std::size_t>(active.sensor)];
    Measurement m;
    m.time_s = e.time_s;
    m.platform = e.platform;
    m.sensor = active.sensor;
    m.setting = active.setting;
    m.pose = motions_[p].pose(e.time_s);
    if (e.target < 0) {
      // Candidate false alarm at the platform's highest rate, thinned to the
      // active sensor's rate.
      auto rng = truth_.generator(Stream::kClutterValue, p, static_cast<std::uint64_t>(e.index));
      if (uniform01(rng) * truth_.clutter_max_rate_hz()[p] >= sensor.false_alarm_rate_hz) {
        return false;
      }
      const MeasurementSpace space = sensor.model->measurement_space(m.pose, m.setting);
      m.value.resize(space.dimension);
      for (int d = 0; d < space.dimension; ++d) {
        const auto& c = space.components[static_cast<std::size_t>(d)];
        m.value[d] = c.min + (c.max - c.min) * uniform01(rng);
      }
      m.origin = -1;
    } else {
      const StateVector x = truth_.targets()[static_cast<std::size_t>(e.target)].state(e.time_s);
      PulseRecord pulse{e.time_s, e.platform, e.target, active.sensor, active.setting, m.pose, false};
      const auto key_target = static_cast<std::uint64_t>(e.target);
      const auto key_pulse = static_cast<std::uint64_t>(e.index);
      try {
        auto detect = truth_.generator(Stream::kDetection, key_target, p, key_pulse);
        if (uniform01(detect) >= sensor.model->detection_probability(x, m.pose, m.setting)) {
          ++record_.missed_detections;
          record_.pulses.push_back(pulse);
          return false;
        }
        auto noise = truth_.generator(Stream::kMeasurementNoise, key_target, p, key_pulse);
        m.value = sensor.model->sample(x, m.pose, m.setting, noise);
        m.true_value = sensor.model->measure(x, m.pose, m.setting);
        pulse.detected = true;
        record_.pulses.push_back(pulse);
      } catch (const DegenerateGeometryError&) {
        ++record_.degenerate_pulses;
        return false;
      }
      m.origin = e.target;
    }
    if (estimator_ != nullptr) estimator_->update(m, *sensor.model, sensor.false_alarm_rate_hz);
    record_.measurements.push_back(m);
    return true;
  }

  void decide(double t) {
    const auto started = std::chrono::steady_clock::now();
    auto rng = truth_.generator(Stream::kSearch, record_.decisions.size());
    DecisionOutcome outcome = infosched::decide(scenario_, motions_, policy_, estimator_, t, current_, plan_, rng);
    record_.stand_off_corrections += outcome.stand_off_corrections;
    if (outcome.budget_cut) ++record_.budget_cuts;
    plan_ = std::move(outcome.plan);
    for (std::size_t p = 0; p < motions_.size(); ++p) {
      if (motions_[p].controllable()) motions_[p].command_velocity(t, outcome.action[p].velocity);
    }
    current_ = outcome.action;
    Decision d;
    d.time_s = t;
    d.action = std::move(outcome.action);
    d.reward = outcome.reward;
    d.wall_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - started).count();
    record_.decisions.push_back(std::move(d));
  }

  const Scenario& scenario_;
  const Truth& truth_;
  const Policy& policy_;
  Estimator* estimator_;
  const Probe& probe_;
  std::vector<PlatformMotion> motions_;
  std::vector<std::size_t> next_clutter_;
  // Per [platform][target]: the last pulse's time, and how many pulses came,
  // which keys the detection and noise draws of the next one.
  std::vector<std::vector<double>> last_pulse_s_;
  std::vector<std::vector<std::int64_t>> pulse_count_;
  JointAction current_;
  std::vector<double> plan_;  // the search's plan from the last decision
  RunRecord record_;
};

}  // namespace

Estimator::~Estimator() = default;

RunRecord run_policy(const Scenario& scenario, const Truth& truth, const Policy& policy,
                     Estimator* estimator, const Probe& probe) {
  return Run(scenario, truth, policy, estimator, probe).execute();
}

std::vector<PlatformMotion> platform_motions(const Scenario& scenario, const std::vector<Decision>& decisions,
                                             double t) {
  std::vector<PlatformMotion> out;
  for (std::size_t p = 0; p < scenario.platforms.size(); ++p) {
    PlatformMotion motion = scenario.platforms[p].motion;
    if (motion.controllable()) {
      for (const auto& d : decisions) {
        if (d.time_s > t) break;
        motion.command_velocity(d.time_s, d.action[p].velocity);
      }
    }
    out.push_back(std::move(motion));
  }
  return out;
}

std::vector<PlatformPose> platform_poses(const Scenario& scenario,
                                         const std::vector<Decision>& decisions, double t) {
  std::vector<PlatformPose> out;
  for (const PlatformMotion& motion : platform_motions(scenario, decisions, t)) out.push_back(motion.pose(t));
  return out;
}

}  // namespace infosched
