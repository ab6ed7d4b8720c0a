// Plugins with a defect their author can make: one declares `sigma_m` and
// reads `sigma_ms`; the other reads an undeclared `huber_k` only when its
// `robust` flag is set (it declares `huber_threshold`), which the defaults
// never reach. The registry must
// report it as the plugin's defect (naming what it declares, with "did you
// mean"), and `plugins check` must find both.
#include "test_searches.hpp"

namespace {

class ReadsUndeclared final : public test_plugins::FirstActionSearch {
 public:
  explicit ReadsUndeclared(const infosched::ParameterSet& p) : FirstActionSearch(p), sigma_(p.real("sigma_ms")) {}

 private:
  double sigma_;
};

class ReadsUndeclaredOnABranch final : public test_plugins::FirstActionSearch {
 public:
  explicit ReadsUndeclaredOnABranch(const infosched::ParameterSet& p)
      : FirstActionSearch(p), k_(p.boolean("robust") ? p.real("huber_k") : 0.0) {}

 private:
  double k_;
};

std::vector<infosched::PluginDescriptor> plugins() {
  using infosched::ParameterSpec;
  return {infosched::search_plugin<ReadsUndeclared>(
              "reads_undeclared", "1.0.0", "declares sigma_m, reads sigma_ms",
              {ParameterSpec::real("sigma_m", "m", "a noise level").defaults_to(1.0).greater_than(0.0)}),
          infosched::search_plugin<ReadsUndeclaredOnABranch>(
              "reads_undeclared_on_a_branch", "1.0.0", "reads huber_k, undeclared, when robust",
              {ParameterSpec::boolean("robust", "use a robust loss").defaults_to(false),
               ParameterSpec::real("huber_threshold", "", "Huber threshold (the code reads huber_k)")
                   .defaults_to(1.345)
                   .greater_than(0.0)})};
}

}  // namespace

INFOSCHED_PLUGIN_LIBRARY(plugins)
