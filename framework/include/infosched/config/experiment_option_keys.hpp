#pragma once
// The scalar options of the `experiment:` and `scenario:` blocks, declared
// once and bound to their fields of ExperimentConfig (util/option_keys.hpp):
// sections "experiment" and "scenario". What they do not cover is read beside
// them: the experiment's name and output_dir, the scenario's targets.

#include <vector>

#include "infosched/config/experiment_config.hpp"
#include "infosched/parameters/option_keys.hpp"

namespace infosched {

const std::vector<OptionKey<ExperimentConfig>>& experiment_option_keys();

}  // namespace infosched
