#pragma once
// One measurement a candidate action would take: which platform and sensor,
// with which setting, from where (the platform's pose at t_k + T).

#include "infosched/model/platform_pose.hpp"
#include "infosched/sensing/sensor_setting.hpp"

namespace infosched {

class SensorModel;

struct PlannedMeasurement {
  int platform = 0;
  int sensor = 0;                        // index of the sensor on its platform
  const SensorModel* model = nullptr;    // not owned; outlives the evaluation
  SensorSetting setting;
  PlatformPose pose;                     // at the evaluation time t_k + T
};

}  // namespace infosched
