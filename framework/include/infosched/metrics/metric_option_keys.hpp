#pragma once
// The scalar options of the `metrics:` block, declared once and bound to
// their fields of MetricOptions (util/option_keys.hpp); the comparison
// windows, a list, are read by the config reader.

#include <vector>

#include "infosched/metrics/metric_options.hpp"
#include "infosched/parameters/option_keys.hpp"

namespace infosched {

const std::vector<OptionKey<MetricOptions>>& metric_option_keys();

}  // namespace infosched
