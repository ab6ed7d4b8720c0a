// Reward plugin `renyi`: the expected Renyi divergence of order alpha between
// posterior and prior, in closed form per Gaussian component (paper §III).

#include "infosched/plugin/manifest.hpp"
#include "infosched/reward/closed_form_reward.hpp"
#include "infosched/reward/reward_mode_parameter.hpp"

namespace {

using namespace infosched;

const Parameter<double> kAlpha =
    Parameter<double>("alpha", "", "order of the divergence").defaults_to(0.5).greater_than(0.0).less_than(1.0);

class RenyiReward final : public ClosedFormReward {
 public:
  explicit RenyiReward(const ParameterSet& p)
      : ClosedFormReward(
            reward_mode(p), [alpha = p[kAlpha]](const StackedMatrix& psi) { return expected_renyi(psi, alpha); },
            [alpha = p[kAlpha]](double psi) { return expected_renyi(psi, alpha); },
            linearisation(p), DivergenceForm{.kind = DivergenceForm::Kind::kRenyi, .alpha = p[kAlpha]},
            marginal(p)) {}
};

std::vector<PluginDescriptor> plugins() {
  return {reward_plugin<RenyiReward>(
      "renyi", "1.0.0", "Expected Renyi divergence (closed form per Gaussian component)",
      {kAlpha, reward_mode_parameter(), linearisation_parameter(), marginal_parameter()})};
}

}  // namespace

INFOSCHED_PLUGIN_LIBRARY(plugins)
