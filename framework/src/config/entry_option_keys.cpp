#include "infosched/config/entry_option_keys.hpp"

namespace infosched {

namespace {

using Integer = Parameter<std::int64_t>;
using Real = Parameter<double>;
using Flag = Parameter<bool>;

template <typename Options, typename T, typename Field>
OptionKey<Options> key(Parameter<T> parameter, Field field, bool required = false) {
  return bind_option<Options>("", std::move(parameter), field, required);
}

std::vector<OptionKey<TargetSpec>> declare_target() {
  return {
      defaulting_to(key<TargetSpec>(Real("appear_s", "s", "the target exists from this time").at_least(0.0),
                                    [](auto& o) -> auto& { return o.appear_s; }),
                    "0 (a trajectory file's: its first time)"),
      defaulting_to(key<TargetSpec>(Real("disappear_s", "s", "... and until this time; later than appear_s").at_least(0.0),
                                    [](auto& o) -> auto& { return o.disappear_s; }),
                    "never (a trajectory file's: its last time)"),
      key<TargetSpec>(Real("process_noise_q", "m^2/s^3", "q of the truth's constant-velocity motion; 0: a straight line; "
                                                         "not with a trajectory file")
                          .at_least(0.0),
                      [](auto& o) -> auto& { return o.process_noise_q; }),
      defaulting_to(key<TargetSpec>(Real("scan_period_s", "s", "this emitter's scan period").greater_than(0.0).at_most(1e6),
                                    [](auto& o) -> auto& { return o.scan_period_s; }),
                    "`scenario.scan_period_s`"),
  };
}

std::vector<OptionKey<MotionEntry>> declare_waypoints() {
  return {key<MotionEntry>(Real("speed_mps", "m/s", "speed along the waypoints").greater_than(0.0),
                           [](auto& o) -> auto& { return o.speed_mps; }, true)};
}

std::vector<OptionKey<MotionEntry>> declare_controlled() {
  return {key<MotionEntry>(Real("max_speed_mps", "m/s", "v_max of the velocities a policy may choose").greater_than(0.0),
                           [](auto& o) -> auto& { return o.max_speed_mps; }, true)};
}

std::vector<OptionKey<SensorInstance>> declare_sensor_entry() {
  return {key<SensorInstance>(Real("false_alarm_rate_hz", "1/s", "Poisson false alarms, uniform over the sensor's "
                                                                 "measurement space (which must then have a finite volume)")
                                  .at_least(0.0)
                                  .at_most(1e6),
                              [](auto& o) -> auto& { return o.false_alarm_rate_hz; })};
}

std::vector<OptionKey<ArrivalModel>> declare_fixed_rate() {
  return {
      key<ArrivalModel>(Real("period_s", "s", "the receiver sees each target once per period").greater_than(0.0),
                        [](auto& o) -> auto& { return o.period_s; }, true),
      key<ArrivalModel>(Real("phase_s", "s", "time of the first look").at_least(0.0),
                        [](auto& o) -> auto& { return o.phase_s; }),
      key<ArrivalModel>(Real("jitter_s", "s", "uniform jitter of each look; less than half of period_s").at_least(0.0),
                        [](auto& o) -> auto& { return o.jitter_s; }),
  };
}

std::vector<OptionKey<PolicyConfig>> declare_policy() {
  return {
      key<PolicyConfig>(
          Real("lookahead_s", "s", "T: rewards are evaluated at t_k + T").at_least(0.0).at_most(1e6),
          [](auto& o) -> auto& { return o.lookahead_s; }),
      key<PolicyConfig>(
          Real("stand_off_m", "m", "keep this far from every target the belief holds; 0: off")
              .at_least(0.0)
              .at_most(1e7),
          [](auto& o) -> auto& { return o.stand_off_m; }),
      key<PolicyConfig>(
          Real("undetected_weight", "",
               "what finding targets not yet detected is worth against the tracked belief: the reward "
               "of the tracker's undetected intensity (tracker.undetected) times this is added; 0: off")
              .at_least(0.0)
              .at_most(1e6),
          [](auto& o) -> auto& { return o.undetected_weight; }),
      key<PolicyConfig>(
          Integer("decision_budget_evaluations", "",
                  "objective evaluations one decision may spend (a candidate action each); the search "
                  "stops there and the best action evaluated is taken, the same in every run; 0: no "
                  "limit")
              .at_least(0)
              .at_most(1000000000),
          [](auto& o) -> auto& { return o.decision_budget_evaluations; }),
      key<PolicyConfig>(
          Real("decision_budget_ms", "ms",
               "wall-clock time one decision may take in a live loop (`infosched serve`); the search "
               "stops there and the best action evaluated is taken; simulated runs do not read it; "
               "0: no limit")
              .at_least(0.0)
              .at_most(1e7),
          [](auto& o) -> auto& { return o.decision_budget_ms; }),
  };
}

std::vector<OptionKey<VelocityGridEntry>> declare_velocity_grid() {
  return {
      key<VelocityGridEntry>(Integer("directions", "", "p: directions of the velocity grid").at_least(1).at_most(1000),
                             [](auto& o) -> auto& { return o.directions; }),
      key<VelocityGridEntry>(Integer("speeds", "", "q: speeds of the velocity grid, v_max j / q for j = 1..q").at_least(1).at_most(1000),
                             [](auto& o) -> auto& { return o.speeds; }),
      key<VelocityGridEntry>(Flag("continuous", "also offer continuous searches every velocity up to v_max in norm"),
                             [](auto& o) -> auto& { return o.continuous; }),
  };
}

std::vector<OptionKey<ComparisonWindow>> declare_window() {
  return {
      key<ComparisonWindow>(Real("from_s", "s", "the window's start").at_least(0.0),
                            [](auto& o) -> auto& { return o.from_s; }, true),
      key<ComparisonWindow>(Real("to_s", "s", "its end; later than from_s").at_least(0.0),
                            [](auto& o) -> auto& { return o.to_s; }, true),
  };
}

}  // namespace

const std::vector<OptionKey<TargetSpec>>& target_option_keys() { return declared_once<&declare_target>(); }
const std::vector<OptionKey<MotionEntry>>& waypoints_motion_keys() { return declared_once<&declare_waypoints>(); }
const std::vector<OptionKey<MotionEntry>>& controlled_motion_keys() { return declared_once<&declare_controlled>(); }
const std::vector<OptionKey<SensorInstance>>& sensor_entry_keys() { return declared_once<&declare_sensor_entry>(); }
const std::vector<OptionKey<ArrivalModel>>& fixed_rate_arrival_keys() { return declared_once<&declare_fixed_rate>(); }
const std::vector<OptionKey<PolicyConfig>>& policy_option_keys() { return declared_once<&declare_policy>(); }
const std::vector<OptionKey<VelocityGridEntry>>& velocity_grid_keys() { return declared_once<&declare_velocity_grid>(); }
const std::vector<OptionKey<ComparisonWindow>>& window_option_keys() { return declared_once<&declare_window>(); }

}  // namespace infosched
