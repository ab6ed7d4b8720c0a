#include "infosched/tracking/missed_pulses.hpp"

#include <algorithm>
#include <cmath>

#include "infosched/math/angles.hpp"
#include "infosched/model/constant_velocity.hpp"

namespace infosched {

void TakenPulses::add(int platform, double time_s) {
  pulses_[static_cast<std::size_t>(next_)] = Pulse{platform, time_s};
  next_ = (next_ + 1) % kKept;
}

bool TakenPulses::holds(int platform, double time_s, double within_s) const {
  return std::any_of(pulses_.begin(), pulses_.end(),
                     [&](const Pulse& p) { return p.platform == platform && std::abs(p.time_s - time_s) <= within_s; });
}

namespace {

// The line from the target to the receiver at time t, and the variance of
// its direction from the target's spread across it.
struct Line {
  double direction = 0.0;
  double variance = 0.0;
  bool degenerate = false;
};

Line line_at(const GaussianComponent& target, double from_s, const PlatformPose& receiver, double velocity_change_mps,
             double t) {
  const StateMatrix f = cv_transition(t - from_s);
  const StateVector x = f * target.mean;
  const StateMatrix p = f * target.covariance * f.transpose();
  const double since = t - receiver.time_s;
  const Vector2 d = receiver.position + receiver.velocity * since - position_of(x);
  const double distance = d.norm();
  Line out;
  if (!(distance > 0.0)) {
    out.degenerate = true;
    return out;
  }
  const Vector2 across(-d.y() / distance, d.x() / distance);
  Matrix2 spread;
  spread << p(kX, kX), p(kX, kY), p(kY, kX), p(kY, kY);
  // The receiver may have turned since its report, as much as its velocity
  // has lately been changing between reports.
  const double drift = velocity_change_mps * velocity_change_mps * since * since;
  out.direction = std::atan2(d.y(), d.x());
  out.variance = (across.dot(spread * across) + drift) / (distance * distance);
  return out;
}

}  // namespace

bool missed_pulses(const BeamEstimate& beam, const GaussianComponent& target, const PlatformPose& receiver,
                   double velocity_change_mps, int platform, const TakenPulses& taken, double from_s, double to_s,
                   double detection_probability, std::vector<MissedPulse>& out) {
  const double rate = beam.rate();
  if (!beam.locked() || !(rate > 0.0)) return false;
  const Matrix2& c = beam.covariance();
  const auto beam_variance = [&](double t) {
    const double dt = t - beam.time_s();
    return c(0, 0) + 2.0 * dt * c(0, 1) + dt * dt * c(1, 1);
  };
  const double vague = kVagueRad * kVagueRad;
  const std::size_t before = out.size();
  const auto refuse = [&] {
    out.resize(before);
    return false;
  };
  // Pulse n is where theta(t) = angle + rate (t - time_s) meets the line's
  // direction + 2 pi n. The line turns as the target and the receiver move,
  // much slower than the beam, so a few fixed-point steps from the
  // direction at the interval's start find it.
  const Line start = line_at(target, from_s, receiver, velocity_change_mps, from_s);
  if (start.degenerate) return false;
  const double mid_s = 0.5 * (from_s + to_s);
  if (!(beam_variance(mid_s) + line_at(target, from_s, receiver, velocity_change_mps, mid_s).variance <= vague))
    return false;
  // A pulse is due kGuardStd std after its time, at most kGuardStd
  // kVagueRad / rate: the first due after from_s is no earlier than that
  // before it.
  const double earliest = from_s - kGuardStd * kVagueRad / rate;
  const double offset = wrap_angle(start.direction - beam.angle());
  double n = std::ceil((rate * (earliest - beam.time_s()) - offset) / (2.0 * kPi)) - 1.0;
  const double tau = to_s - from_s;
  for (;; n += 1.0) {
    double direction = beam.angle() + offset, t = 0.0;
    Line line = start;
    for (int step = 0; step < 4; ++step) {
      t = beam.time_s() + (direction + 2.0 * kPi * n - beam.angle()) / rate;
      line = line_at(target, from_s, receiver, velocity_change_mps, t);
      if (line.degenerate) return refuse();
      direction += wrap_angle(line.direction - direction);
    }
    if (t > to_s) break;
    const double variance = beam_variance(t) + line.variance;
    if (!(variance <= vague)) return refuse();
    const double guard = kGuardStd * std::sqrt(variance) / rate;
    const double due = t + guard;
    if (due <= from_s || due > to_s) continue;
    if (taken.holds(platform, t, guard)) continue;
    out.push_back(MissedPulse{std::clamp(t - from_s, 0.0, tau), detection_probability});
  }
  return true;
}

}  // namespace infosched
