// Reward plugin `kl`: the expected Kullback-Leibler divergence (mutual
// information) 1/2 log|I + Psi|, the alpha -> 1 limit of `renyi`.

#include "infosched/plugin/manifest.hpp"
#include "infosched/reward/closed_form_reward.hpp"
#include "infosched/reward/reward_mode_parameter.hpp"

namespace {

using namespace infosched;

class KlReward final : public ClosedFormReward {
 public:
  explicit KlReward(const ParameterSet& p)
      : ClosedFormReward(
            reward_mode(p), [](const StackedMatrix& psi) { return expected_kl(psi); },
            [](double psi) { return expected_kl(psi); },
            linearisation(p), DivergenceForm{.kind = DivergenceForm::Kind::kKullbackLeibler}, marginal(p)) {}
};

std::vector<PluginDescriptor> plugins() {
  return {reward_plugin<KlReward>("kl", "1.0.0", "Expected Kullback-Leibler divergence (mutual information)",
                                  {reward_mode_parameter(), linearisation_parameter(), marginal_parameter()})};
}

}  // namespace

INFOSCHED_PLUGIN_LIBRARY(plugins)
