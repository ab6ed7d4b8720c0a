#include "infosched/model/platform_motion.hpp"

#include <algorithm>

#include "infosched/errors.hpp"

namespace infosched {

PlatformMotion PlatformMotion::fixed_at(Vector2 position) {
  PlatformMotion m;
  m.kind_ = Kind::kStatic;
  m.points_ = {position};
  return m;
}

PlatformMotion PlatformMotion::waypoints(std::vector<Vector2> points, double speed_mps) {
  if (points.size() < 2) throw ParameterError("a scripted path needs at least two waypoints");
  if (!(speed_mps > 0.0)) throw ParameterError("a scripted path needs a speed > 0");
  PlatformMotion m;
  m.kind_ = Kind::kWaypoints;
  m.max_speed_mps_ = speed_mps;
  m.arrival_s_.push_back(0.0);
  for (std::size_t i = 1; i < points.size(); ++i) {
    m.arrival_s_.push_back(m.arrival_s_.back() + (points[i] - points[i - 1]).norm() / speed_mps);
  }
  m.points_ = std::move(points);
  return m;
}

PlatformMotion PlatformMotion::controlled(Vector2 start, double max_speed_mps) {
  if (!(max_speed_mps > 0.0)) throw ParameterError("a controlled platform needs max_speed_mps > 0");
  PlatformMotion m;
  m.kind_ = Kind::kControlled;
  m.max_speed_mps_ = max_speed_mps;
  m.segments_.push_back({0.0, start, Vector2::Zero()});
  return m;
}

PlatformPose PlatformMotion::pose(double t) const {
  PlatformPose p;
  p.time_s = t;
  switch (kind_) {
    case Kind::kStatic:
      p.position = points_[0];
      break;
    case Kind::kWaypoints: {
      const auto it = std::upper_bound(arrival_s_.begin(), arrival_s_.end(), t);
      if (it == arrival_s_.end()) {
        p.position = points_.back();
        break;
      }
      const auto i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - arrival_s_.begin()));
      const Vector2 leg = points_[i] - points_[i - 1];
      const Vector2 direction = leg / leg.norm();
      p.velocity = max_speed_mps_ * direction;
      p.position = points_[i - 1] + p.velocity * std::max(0.0, t - arrival_s_[i - 1]);
      break;
    }
    case Kind::kControlled: {
      auto it = std::upper_bound(segments_.begin(), segments_.end(), t,
                                 [](double time, const Segment& s) { return time < s.start_s; });
      const Segment& s = it == segments_.begin() ? segments_.front() : *(it - 1);
      p.velocity = s.velocity;
      p.position = s.start_position + s.velocity * std::max(0.0, t - s.start_s);
      break;
    }
  }
  return p;
}

void PlatformMotion::command_velocity(double t, Vector2 velocity) {
  if (kind_ != Kind::kControlled) throw ParameterError("this platform's velocity is not controlled");
  if (!velocity.allFinite()) throw NumericalError("commanded velocity is not finite");
  const double speed = velocity.norm();
  if (speed > max_speed_mps_) velocity *= max_speed_mps_ / speed;
  const Segment& last = segments_.back();
  if (t < last.start_s) throw ParameterError("velocity commands must come in time order");
  if (t == last.start_s) {
    segments_.back().velocity = velocity;
    return;
  }
  segments_.push_back({t, last.start_position + last.velocity * (t - last.start_s), velocity});
}

}  // namespace infosched
