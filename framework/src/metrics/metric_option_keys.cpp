#include "infosched/metrics/metric_option_keys.hpp"

namespace infosched {

namespace {

template <typename Field>
OptionKey<MetricOptions> key(Parameter<double> parameter, Field field) {
  return bind_option<MetricOptions>("", std::move(parameter), field);
}

std::vector<OptionKey<MetricOptions>> declare() {
  return {
      key(Parameter<double>("time_step_s", "s", "metric bins at 0, step, 2 step, ...").greater_than(0.0),
          [](auto& o) -> auto& { return o.time_step_s; }),
      key(Parameter<double>("ospa_cutoff_m", "m", "OSPA/GOSPA cut-off c; also the gate for assigning estimates to targets")
              .greater_than(0.0),
          [](auto& o) -> auto& { return o.ospa_cutoff_m; }),
      key(Parameter<double>("ospa_order", "", "OSPA/GOSPA order p").at_least(1.0),
          [](auto& o) -> auto& { return o.ospa_order; }),
      key(Parameter<double>("average_from_s", "s", "time averages in summary.json start here (skip the transient)")
              .at_least(0.0),
          [](auto& o) -> auto& { return o.average_from_s; }),
  };
}

}  // namespace

const std::vector<OptionKey<MetricOptions>>& metric_option_keys() { return declared_once<&declare>(); }

}  // namespace infosched
