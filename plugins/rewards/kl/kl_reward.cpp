// Reward plugin `kl`: the expected Kullback-Leibler divergence (mutual
// information) 1/2 log|I + Psi|, the alpha -> 1 limit of `renyi`.

#include "infosched/plugin/manifest.hpp"
#include "infosched/reward/closed_form.hpp"

namespace {

using namespace infosched;

std::unique_ptr<Reward> make_kl(const ParameterSet& p) {
  return make_closed_form_reward({[](const StackedMatrix& psi) { return expected_kl(psi); },
                                  [](double psi) { return expected_kl(psi); },
                                  DivergenceForm{.kind = DivergenceForm::Kind::kKullbackLeibler}},
                                 closed_form_options(p));
}

std::vector<PluginDescriptor> plugins() {
  return {reward_plugin("kl", "1.0.0", "Expected Kullback-Leibler divergence (mutual information)",
                        {reward_mode_parameter(), linearisation_parameter(), marginal_parameter()}, make_kl)};
}

}  // namespace

INFOSCHED_PLUGIN_LIBRARY(plugins)
