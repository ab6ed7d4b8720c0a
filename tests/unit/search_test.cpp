// The searches on the decisions of paper scenario B: coordinate search against
// the exhaustive joint search, and NLopt against the grid.

#include <gtest/gtest.h>

#include "infosched/conformance/gtest/conformance_suites.hpp"
#include "infosched/conformance/load_plugin.hpp"
#include "infosched/config/experiment_config.hpp"
#include "infosched/search/coordinate_step.hpp"
#include "infosched/evaluation/evaluate_policy.hpp"

namespace infosched {
namespace {

const std::filesystem::path kBuiltins = INFOSCHED_BUILTIN_PLUGIN_DIR;

// The built-in search `name` (grid lives in the coordinate library).
std::shared_ptr<const ActionSearch> search(const std::string& name,
                                           const std::map<std::string, ParameterValue>& p = {}) {
  const std::string library = name == "grid" ? "coordinate" : name;
  return conformance::load_search_plugin(kBuiltins / ("infosched_search_" + library + ".so"), name, p);
}

// Flies `primary`, and at every decision also asks `reference` on the same
// objective, keeping count.
class ComparingSearch final : public ActionSearch {
 public:
  ComparingSearch(std::shared_ptr<const ActionSearch> primary, std::shared_ptr<const ActionSearch> reference)
      : ActionSearch(primary->capabilities()), primary_(std::move(primary)), reference_(std::move(reference)) {}
  SearchResult search(const Objective& objective, const ActionSpace& space, std::span<const PlatformAction> previous,
                      RandomGenerator& rng) const override {
    const SearchResult a = primary_->search(objective, space, previous, rng);
    const SearchResult b = reference_->search(objective, space, previous, rng);
    ++decisions;
    same_action += a.action == b.action;
    const double ra = objective.evaluate(a.action), rb = objective.evaluate(b.action);
    worst_shortfall = std::max(worst_shortfall, (rb - ra) / std::max(std::abs(rb), 1e-300));
    return a;
  }
  mutable int decisions = 0;
  mutable int same_action = 0;
  mutable double worst_shortfall = -std::numeric_limits<double>::infinity();  // (reference - primary) / reference

 private:
  std::shared_ptr<const ActionSearch> primary_, reference_;
};

class ZeroObjectiveForTest final : public Objective {
 public:
  int platform_count() const override { return 2; }
  double evaluate(std::span<const PlatformAction>) const override { return 0.0; }
};

struct ScenarioB {
  PluginRegistry registry = PluginRegistry::with_default_paths();
  ExperimentConfig config =
      load_experiment_config(std::filesystem::path(INFOSCHED_SOURCE_DIR) / "configs/paper/trajectory.yaml", registry);
  Scenario scenario = config.scenario;
  std::vector<Policy> policies = build_policies(config);
  Policy policy(const std::string& name) const {
    for (const auto& p : policies)
      if (p.name == name) return p;
    throw std::runtime_error("no policy " + name);
  }
};

TEST(Searches, CoordinateAgreesWithJointSearchOnScenarioB) {
  const ScenarioB b;
  Policy p = b.policy("scheduled");
  auto comparing = std::make_shared<ComparingSearch>(p.search, search("joint"));
  p.search = comparing;
  for (std::uint64_t r = 0; r < 3; ++r) {
    const Truth truth(b.scenario, 1, r);
    evaluate_policy(b.scenario, truth, p, b.config.tracker, b.config.metrics);
  }
  ASSERT_GT(comparing->decisions, 500);
  const double agreement = static_cast<double>(comparing->same_action) / comparing->decisions;
  RecordProperty("agreement", std::to_string(agreement));
  EXPECT_GE(agreement, 0.95) << comparing->same_action << " of " << comparing->decisions;
}

TEST(Searches, NloptNeverScoresBelowTheBestGridAction) {
  const ScenarioB b;
  Policy p = b.policy("nlopt");
  auto comparing = std::make_shared<ComparingSearch>(p.search, search("grid"));
  p.search = comparing;
  const Truth truth(b.scenario, 1, 0);
  evaluate_policy(b.scenario, truth, p, b.config.tracker, b.config.metrics);
  ASSERT_GT(comparing->decisions, 100);
  EXPECT_LE(comparing->worst_shortfall, 1e-12);
}

TEST(Searches, JointRefusesTooLargeProductSets) {
  const auto joint = search("joint", {{"max_joint_actions", std::int64_t{10}}});
  std::vector<Vector2> velocities(4, Vector2::Zero());
  for (int i = 0; i < 4; ++i) velocities[static_cast<std::size_t>(i)] = Vector2(i, 0);
  const PlatformActionSpace platform({{0, {SensorSetting{}}}}, velocities);
  const ActionSpace space({platform, platform});
  const ZeroObjectiveForTest zero;
  auto rng = make_keyed_generator(1);
  try {
    joint->search(zero, space, {}, rng);
    FAIL() << "expected ParameterError";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("16 joint actions, more than max_joint_actions = 10"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace infosched
