// Reward plugin `renyi`: the expected Renyi divergence of order alpha between
// posterior and prior, in closed form per Gaussian component (paper §III).

#include "infosched/plugin/manifest.hpp"
#include "infosched/reward/closed_form.hpp"

namespace {

using namespace infosched;

const Parameter<double> kAlpha =
    Parameter<double>("alpha", "", "order of the divergence").defaults_to(0.5).greater_than(0.0).less_than(1.0);

std::unique_ptr<Reward> make_renyi(const ParameterSet& p) {
  const double alpha = p[kAlpha];
  return make_closed_form_reward({[alpha](const StackedMatrix& psi) { return expected_renyi(psi, alpha); },
                                  [alpha](double psi) { return expected_renyi(psi, alpha); },
                                  DivergenceForm{.kind = DivergenceForm::Kind::kRenyi, .alpha = alpha}},
                                 closed_form_options(p));
}

std::vector<PluginDescriptor> plugins() {
  return {reward_plugin("renyi", "1.0.0", "Expected Renyi divergence (closed form per Gaussian component)",
                        {kAlpha, reward_mode_parameter(), linearisation_parameter(), marginal_parameter()},
                        make_renyi)};
}

}  // namespace

INFOSCHED_PLUGIN_LIBRARY(plugins)
