// A run's tracker counters (PolicyEvaluation::tracker_counts) are the
// tracker's own, each zero with its option off: a platform over a target in
// clutter (configs/stress/vanishing_under_platform.yaml) makes ray updates,
// uncontested mixtures, fitted beams, measurements taken back and gated
// updates; paper B's two targets merged hypotheses. (A refused update is
// numerical trouble: tests/unit/component_split_test.cpp makes one.)

#include <gtest/gtest.h>

#include <filesystem>

#include "infosched/config/experiment_config.hpp"
#include "infosched/evaluation/evaluate_policy.hpp"

namespace infosched {
namespace {

struct ConfigRun {
  explicit ConfigRun(const std::string& config_path)
      : config(load_experiment_config(std::filesystem::path(INFOSCHED_SOURCE_DIR) / config_path, registry)),
        policies(build_policies(config)) {}
  PluginRegistry registry = PluginRegistry::with_default_paths();
  ExperimentConfig config;
  std::vector<Policy> policies;
  TrackerCounts counts(const TrackerOptions& tracker) const {
    const Truth truth(config.scenario, config.experiment.seed, 0);
    return evaluate_policy(config.scenario, truth, policies.at(1), tracker, config.metrics).tracker_counts;
  }
};

TEST(TrackerCounts, EachCountsWhatItsOptionDoes) {
  const ConfigRun v("configs/stress/vanishing_under_platform.yaml");
  ASSERT_EQ(v.policies.at(1).name, "renyi");
  const TrackerCounts all = v.counts(v.config.tracker);
  EXPECT_GT(all.ray_updates, 0);
  EXPECT_GT(all.uncontested_mixtures, 0);
  EXPECT_GT(all.beams_fitted, 0);
  EXPECT_GT(all.taken_back, 0);
  EXPECT_GT(all.gated_updates, 0);

  TrackerOptions off = v.config.tracker;
  off.ray_update.enabled = false;
  EXPECT_EQ(v.counts(off).ray_updates, 0);
  off = v.config.tracker;
  off.association.uncontested = AssociationUpdate::kBranch;
  EXPECT_EQ(v.counts(off).uncontested_mixtures, 0);
  off = v.config.tracker;
  off.scan_timing.enabled = false;
  EXPECT_EQ(v.counts(off).beams_fitted, 0);
  off = v.config.tracker;
  off.scan_timing.take_back = false;
  const TrackerCounts kept = v.counts(off);
  EXPECT_GT(kept.beams_fitted, 0);
  EXPECT_EQ(kept.taken_back, 0);
  off = v.config.tracker;
  off.association.gate_margin = 0.0;
  EXPECT_EQ(v.counts(off).gated_updates, 0);

  const ConfigRun b("configs/paper/trajectory.yaml");
  ASSERT_EQ(b.policies.at(1).name, "scheduled");
  EXPECT_GT(b.counts(b.config.tracker).merged_hypotheses, 0);
  off = b.config.tracker;
  off.merge.hypothesis_distance = 0.0;
  EXPECT_EQ(b.counts(off).merged_hypotheses, 0);
}

}  // namespace
}  // namespace infosched
