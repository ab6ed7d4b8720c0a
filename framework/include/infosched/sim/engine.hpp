#pragma once
// The event loop of one realisation under one policy, in time order:
//   a pulse reaches a platform's active sensor (or a false alarm occurs)
//   -> detected with P_D -> estimator update -> scheduling decision
//   -> platforms fly and sensors switch until the next event.
// A decision is also taken at t = 0 to choose the first actions.

#include <functional>
#include <optional>
#include <vector>

#include "infosched/policy/policy.hpp"
#include "infosched/tracking/estimator.hpp"
#include "infosched/sensing/measurement.hpp"
#include "infosched/sim/scenario.hpp"
#include "infosched/sim/truth.hpp"

namespace infosched {

struct Decision {
  double time_s = 0.0;
  JointAction action;
  std::optional<double> reward;
  double wall_us = 0.0;  // decision latency (not part of the repeatable results)
};

// A pulse that reached a receiver from a target, detected or not (the
// Cramer-Rao bound is evaluated along these).
struct PulseRecord {
  double time_s = 0.0;
  int platform = 0;
  int target = 0;
  int sensor = 0;
  SensorSetting setting;
  PlatformPose pose;
  bool detected = false;
};

// Calls at(t) at each of `times` (ascending) while the run passes them, with
// the estimator holding every measurement before t.
struct Probe {
  std::vector<double> times;
  std::function<void(double)> at;
};

struct RunRecord {
  std::vector<Measurement> measurements;
  std::vector<PulseRecord> pulses;
  std::vector<Decision> decisions;
  int missed_detections = 0;    // pulses that reached a receiver but were not detected
  int degenerate_pulses = 0;    // pulses dropped for degenerate geometry
  int stand_off_corrections = 0;  // search results moved to keep the stand-off
  int budget_cuts = 0;            // decisions the policy's decision budget stopped short
};

// Runs `policy` on `truth`. `estimator` may be null (measurements are only
// recorded). Throws Error if the search returns an action outside the action
// space.
RunRecord run_policy(const Scenario& scenario, const Truth& truth, const Policy& policy,
                     Estimator* estimator, const Probe& probe = {});

// The platforms' motions with the velocity commands of a run's decisions up
// to time t replayed, and their poses at t.
std::vector<PlatformMotion> platform_motions(const Scenario& scenario, const std::vector<Decision>& decisions,
                                             double t);
std::vector<PlatformPose> platform_poses(const Scenario& scenario,
                                         const std::vector<Decision>& decisions, double t);

}  // namespace infosched
