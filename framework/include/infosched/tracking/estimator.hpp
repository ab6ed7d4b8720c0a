#pragma once
// What the engine feeds measurements to and asks for a belief: the tracker
// implements it. A scheduling decision reads belief(t_k + T).

#include "infosched/belief/belief_view.hpp"
#include "infosched/sensing/measurement.hpp"

namespace infosched {

class SensorModel;

class Estimator {
 public:
  virtual ~Estimator();
  // Incorporates one measurement taken by `sensor`, whose receiver has false
  // alarms at `false_alarm_rate_hz` (time order is guaranteed).
  virtual void update(const Measurement& measurement, const SensorModel& sensor,
                      double false_alarm_rate_hz) = 0;
  // The belief predicted to time t (>= the last update's time).
  virtual BeliefView belief(double t) const = 0;
};

}  // namespace infosched
