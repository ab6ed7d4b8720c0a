#pragma once
// One received measurement, as the tracker sees it plus what only the
// simulation knows (its true origin and noise-free value).

#include "infosched/math/types.hpp"
#include "infosched/model/platform_pose.hpp"
#include "infosched/sensing/sensor_setting.hpp"

namespace infosched {

struct Measurement {
  double time_s = 0.0;
  int platform = 0;
  int sensor = 0;  // index of the sensor on its platform
  SensorSetting setting;
  PlatformPose pose;  // of the platform at time_s
  MeasurementVector value;
  // Simulation truth: the target index it came from, or -1 for a false alarm,
  // and the noise-free value (empty for a false alarm).
  int origin = -1;
  MeasurementVector true_value;
};

}  // namespace infosched
