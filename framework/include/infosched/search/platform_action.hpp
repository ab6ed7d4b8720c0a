#pragma once
// What one platform does until its next measurement: which of its sensors
// measures, with which setting, and the velocity it flies.

#include <vector>

#include "infosched/math/types.hpp"
#include "infosched/sensing/sensor_setting.hpp"

namespace infosched {

struct PlatformAction {
  int sensor = 0;  // index of the sensor on the platform
  SensorSetting setting;
  Vector2 velocity = Vector2::Zero();  // m/s

  bool operator==(const PlatformAction& o) const {
    return sensor == o.sensor && setting == o.setting && velocity == o.velocity;
  }
};

// One action per platform, in platform order.
using JointAction = std::vector<PlatformAction>;

}  // namespace infosched
