// A plugin with a defect its author can make: it declares `sigma_m` and reads
// `sigma_ms`. The registry must report it as the plugin's defect (naming what
// it declares, with "did you mean"), and `plugins check` must find it.
#include "test_searches.hpp"

namespace {

class ReadsUndeclared final : public test_plugins::FirstActionSearch {
 public:
  explicit ReadsUndeclared(const infosched::ParameterSet& p) : FirstActionSearch(p), sigma_(p.real("sigma_ms")) {}

 private:
  double sigma_;
};

std::vector<infosched::PluginDescriptor> plugins() {
  return {infosched::search_plugin<ReadsUndeclared>(
      "reads_undeclared", "1.0.0", "declares sigma_m, reads sigma_ms",
      {infosched::ParameterSpec::real("sigma_m", "m", "a noise level").defaults_to(1.0).greater_than(0.0)})};
}

}  // namespace

INFOSCHED_PLUGIN_LIBRARY(plugins)
