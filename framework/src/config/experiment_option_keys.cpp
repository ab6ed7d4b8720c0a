#include "infosched/config/experiment_option_keys.hpp"

namespace infosched {

namespace {

template <typename T, typename Field>
OptionKey<ExperimentConfig> key(std::string section, Parameter<T> parameter, Field field, bool required = false) {
  return bind_option<ExperimentConfig>(std::move(section), std::move(parameter), field, required);
}

std::vector<OptionKey<ExperimentConfig>> declare() {
  using Integer = Parameter<std::int64_t>;
  using Real = Parameter<double>;
  return {
      key("experiment", Integer("realisations", "", "Monte Carlo realisations (infosched run --runs overrides)").at_least(1).at_most(1000000),
          [](auto& o) -> auto& { return o.experiment.realisations; }),
      key("experiment", Integer("seed", "", "seed of every random stream (--seed overrides)").at_least(0),
          [](auto& o) -> auto& { return o.experiment.seed; }),
      key("experiment", Integer("threads", "", "threads the realisations are spread over (--threads overrides)").at_least(1).at_most(256),
          [](auto& o) -> auto& { return o.experiment.threads; }),
      key("scenario", Real("duration_s", "s", "length of a realisation").greater_than(0.0).at_most(1e7),
          [](auto& o) -> auto& { return o.scenario.duration_s; }, true),
      key("scenario", Real("truth_step_s", "s", "knots of the noisy truth, and the rows of truth.csv").greater_than(0.0).at_most(1e4),
          [](auto& o) -> auto& { return o.scenario.truth_step_s; }),
      key("scenario",
          Real("scan_period_s", "s", "an emitter's scan period, unless a target gives its own; 1 / it is the tracker's pulse rate")
              .greater_than(0.0)
              .at_most(1e6),
          [](auto& o) -> auto& { return o.scan_period_s; }),
  };
}

}  // namespace

const std::vector<OptionKey<ExperimentConfig>>& experiment_option_keys() { return declared_once<&declare>(); }

}  // namespace infosched
