#pragma once
// How a platform moves: static; a scripted path through waypoints at a
// constant speed (then holding at the last one); or velocity-controlled, where
// the scheduler sets a velocity (|v| <= v_max) that holds until its next
// decision. Positions are exact at any time.

#include <vector>

#include "infosched/model/platform_pose.hpp"

namespace infosched {

class PlatformMotion {
 public:
  enum class Kind { kStatic, kWaypoints, kControlled };

  static PlatformMotion fixed_at(Vector2 position);
  // At least two waypoints, speed > 0. Throws ParameterError.
  static PlatformMotion waypoints(std::vector<Vector2> points, double speed_mps);
  static PlatformMotion controlled(Vector2 start, double max_speed_mps);

  Kind kind() const { return kind_; }
  bool controllable() const { return kind_ == Kind::kControlled; }
  double max_speed_mps() const { return max_speed_mps_; }

  // Pose at time t >= 0 (for a controlled platform: given the commands so far).
  PlatformPose pose(double t) const;

  // From time t on, fly at `velocity` (controlled platforms only; the speed is
  // clipped to max_speed_mps). Commands must come in time order; a command at
  // the time of the last one replaces it. Throws ParameterError otherwise.
  void command_velocity(double t, Vector2 velocity);

 private:
  struct Segment {
    double start_s;
    Vector2 start_position;
    Vector2 velocity;
  };
  Kind kind_ = Kind::kStatic;
  double max_speed_mps_ = 0.0;
  std::vector<Vector2> points_;  // static: one; waypoints: the path
  std::vector<double> arrival_s_;  // waypoints: time at each point
  std::vector<Segment> segments_;  // controlled
};

}  // namespace infosched
