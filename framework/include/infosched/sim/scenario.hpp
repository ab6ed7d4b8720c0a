#pragma once
// A scenario ready to simulate: true targets, platforms with their motion and
// sensor objects (created from plugins), and the run length.

#include <memory>
#include <string>
#include <vector>

#include "infosched/model/platform_motion.hpp"
#include "infosched/model/target_trajectory.hpp"
#include "infosched/sensing/sensor_model.hpp"

namespace infosched {

// When a receiver gets a target's pulses: when the target's rotating beam
// sweeps it (the paper's model), or at a fixed rate (classic bearings-only
// benchmarks), t_k = phase + k period + jitter * U(-1, 1).
struct ArrivalModel {
  bool fixed_rate = false;
  double period_s = 1.0;
  double phase_s = 0.0;
  double jitter_s = 0.0;  // < period / 2, so pulses stay in order
};

struct SensorInstance {
  std::string name;  // unique on its platform; defaults to the plugin name
  std::shared_ptr<const SensorModel> model;
  double false_alarm_rate_hz = 0.0;  // Poisson, uniform over the measurement space
  ArrivalModel arrival;
};

struct PlatformSpec {
  std::string name;
  PlatformMotion motion;
  std::vector<SensorInstance> sensors;
};

struct TargetInstance {
  std::string name;
  TargetSpec spec;
};

struct Scenario {
  double duration_s = 60.0;
  double truth_step_s = 0.5;  // knots of noisy truth, and the rows of truth.csv
  std::vector<TargetInstance> targets;
  std::vector<PlatformSpec> platforms;
};

}  // namespace infosched
