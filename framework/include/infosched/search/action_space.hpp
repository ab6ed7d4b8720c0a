#pragma once
// The actions a policy may choose from. Per platform: which sensors may
// measure, with which discrete settings, and which velocities (a discrete set,
// plus optionally the whole disk |v| <= max_speed_mps for continuous searches).

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "infosched/search/platform_action.hpp"

namespace infosched {

struct SensorChoice {
  int sensor = 0;                      // index of the sensor on the platform
  std::vector<SensorSetting> settings;  // at least one (an empty setting if none)
};

class PlatformActionSpace {
 public:
  PlatformActionSpace() = default;
  // `sensors` and `velocities` must be non-empty; max_speed_mps > 0 allows
  // continuous velocities inside that disk. Throws ParameterError otherwise.
  PlatformActionSpace(std::vector<SensorChoice> sensors, std::vector<Vector2> velocities,
                      double max_speed_mps = 0.0);

  const std::vector<SensorChoice>& sensors() const { return sensors_; }
  const std::vector<Vector2>& velocities() const { return velocities_; }
  double max_speed_mps() const { return max_speed_mps_; }
  bool continuous_velocity() const { return max_speed_mps_ > 0.0; }

  // Number of discrete actions: sum over sensors of settings x velocities.
  std::size_t size() const { return size_; }

  // The discrete action at `index` in [0, size()): sensors outermost, then
  // settings, then velocities.
  PlatformAction action(std::size_t index) const;

  // All discrete actions, in index order.
  std::vector<PlatformAction> enumerate() const;

  // True if `a` is allowed: its sensor and setting are listed and its velocity
  // is one of the discrete velocities or (when continuous) inside the disk, to
  // a tolerance of `tolerance_mps`. If not, `why` (when given) says why.
  bool contains(const PlatformAction& a, double tolerance_mps = 1e-9,
                std::string* why = nullptr) const;

 private:
  std::vector<SensorChoice> sensors_;
  std::vector<Vector2> velocities_;
  double max_speed_mps_ = 0.0;
  std::size_t size_ = 0;
};

class ActionSpace {
 public:
  ActionSpace() = default;
  explicit ActionSpace(std::vector<PlatformActionSpace> platforms)
      : platforms_(std::move(platforms)) {}

  int platform_count() const { return static_cast<int>(platforms_.size()); }
  const PlatformActionSpace& platform(int i) const { return platforms_.at(i); }
  const std::vector<PlatformActionSpace>& platforms() const { return platforms_; }

  // Size of the product set; saturates at SIZE_MAX.
  std::size_t joint_size() const;

  bool contains(std::span<const PlatformAction> joint, double tolerance_mps = 1e-9,
                std::string* why = nullptr) const;

 private:
  std::vector<PlatformActionSpace> platforms_;
};

}  // namespace infosched
