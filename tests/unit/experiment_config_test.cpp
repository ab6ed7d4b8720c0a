// The config reader: typed values from a good file, and for each kind of bad
// input an error naming file, line, column, key path and what is allowed.

#include "infosched/config/experiment_config.hpp"

#include <gtest/gtest.h>

#include "support/config_error.hpp"

#include <filesystem>
#include <fstream>

namespace infosched {
namespace {

const std::filesystem::path kTestPlugins = INFOSCHED_TEST_PLUGIN_DIR;
const std::filesystem::path kBuiltins = INFOSCHED_BUILTIN_PLUGIN_DIR;

PluginRegistry registry() {
  PluginRegistry r;
  r.add_directory(kBuiltins);
  r.add_library(kTestPlugins / "infosched_test_test_plugins.so");
  return r;
}

const char* kGood = R"(experiment:
  name: demo
  realisations: 4
  seed: 9
platforms:
  - name: east
    sensors:
      - plugin: aoa
        params: {sigma_deg: 2.5}
    motion: {type: static, position: [0, 0]}
  - name: west
    sensors:
      - plugin: aoa
    motion: {type: controlled, position: [100, 0], max_speed_mps: 80}
policies:
  - name: baseline
    search: {plugin: fixed}
  - name: demo
    search:
      plugin: schema_demo
      params: {gain: 2, mode: exact, weights: [1, 2.5]}
scenario:
  duration_s: 30
  targets:
    - {name: t1, initial_state: [1000, 5, 2000, -5]}
)";

ConfigError error_of(const std::string& text) { return test::config_error_of(text, registry()); }

// Replace the first occurrence of `from` in the good config.
std::string good_with(const std::string& from, const std::string& to) {
  std::string s = kGood;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(ExperimentConfig, RefusesClutterThatEveryBirthWouldStartBelowThePruneThreshold) {
  // birth 0.01 / (0.01 + 20) = 5e-4 < 1e-3: every new track is removed at once.
  const ConfigError e = error_of(good_with("        params: {sigma_deg: 2.5}",
                                           "        params: {sigma_deg: 2.5}\n        false_alarm_rate_hz: 20"));
  EXPECT_EQ(e.where().key_path, "platforms[0].sensors[0].false_alarm_rate_hz") << e.what();
  EXPECT_NE(e.problem().find("existence_prune_threshold"), std::string::npos) << e.problem();
  EXPECT_NE(e.problem().find("at least 0.02"), std::string::npos) << e.problem();
  // At 9.9 false alarms per second a birth starts just above it.
  PluginRegistry r = registry();
  EXPECT_NO_THROW(load_experiment_config_from_string(
      good_with("        params: {sigma_deg: 2.5}",
                "        params: {sigma_deg: 2.5}\n        false_alarm_rate_hz: 9.9"),
      "good.yaml", r));
  // A lower threshold accepts the 20.
  EXPECT_NO_THROW(load_experiment_config_from_string(
      good_with("        params: {sigma_deg: 2.5}",
                "        params: {sigma_deg: 2.5}\n        false_alarm_rate_hz: 20") +
          "tracker:\n  existence_prune_threshold: 1e-4\n  existence_report_threshold: 0.5\n",
      "good.yaml", r));
}

TEST(ExperimentConfig, AFalseAlarmRateNeedsAMeasurementSpaceToDrawThemOver) {
  const ConfigError e = error_of(good_with("      - plugin: aoa\n        params: {sigma_deg: 2.5}",
                                           "      - plugin: point_space\n        false_alarm_rate_hz: 0.1"));
  EXPECT_EQ(e.where().key_path, "platforms[0].sensors[0].false_alarm_rate_hz") << e.what();
  EXPECT_NE(e.problem().find("declares a measurement space of volume 0"), std::string::npos) << e.what();
  // Without false alarms the same sensor is fine.
  auto r = registry();
  EXPECT_NO_THROW(load_experiment_config_from_string(
      good_with("      - plugin: aoa\n        params: {sigma_deg: 2.5}", "      - plugin: point_space"), "ok.yaml", r));
}

TEST(ExperimentConfig, AStandOffNeedsASteeredPlatformAndRoomToKeepIt) {
  // The baseline steers nothing.
  ConfigError e = error_of(good_with("    search: {plugin: fixed}", "    search: {plugin: fixed}\n    stand_off_m: 50"));
  EXPECT_EQ(e.where().key_path, "policies[0].stand_off_m") << e.what();
  EXPECT_NE(e.problem().find("steers no platform"), std::string::npos) << e.what();
  const std::string steered = "    search: {plugin: fixed}\n    actions:\n      - {platform: west, velocities: {directions: 4}}";
  e = error_of(good_with("    search: {plugin: fixed}", steered + "\n    stand_off_m: 1e6"));
  EXPECT_NE(e.problem().find("less than the scenario's extent"), std::string::npos) << e.what();
  e = error_of(good_with("    search: {plugin: fixed}", steered + "\n    stand_off_m: -5"));
  EXPECT_EQ(e.where().key_path, "policies[0].stand_off_m") << e.what();
  auto r = registry();
  EXPECT_NO_THROW(load_experiment_config_from_string(good_with("    search: {plugin: fixed}", steered + "\n    stand_off_m: 50"),
                                                     "ok.yaml", r));
}

// The planner (search plugin `horizon`): h outside 1..10, a reward without a
// closed form or in joint mode, no reward, no platform with continuous
// velocities: each a config error at the policy's search.
TEST(ExperimentConfig, APlanningSearchNeedsAClosedFormRewardAndContinuousVelocities) {
  const std::string from = "    search: {plugin: fixed}";
  auto planner = [](const std::string& reward, const std::string& params, const std::string& velocities) {
    return reward + "    search: {plugin: horizon" + params + "}\n    actions:\n      - {platform: west, velocities: " +
           velocities + "}";
  };
  const std::string renyi = "    reward: {plugin: renyi, params: {mode: separable}}\n";
  const std::string continuous = "{directions: 8, speeds: 2, continuous: true}";
  for (const char* steps : {"0", "11", "2.5"}) {
    const ConfigError e = error_of(good_with(from, planner(renyi, std::string(", params: {steps: ") + steps + "}", continuous)));
    EXPECT_EQ(e.where().key_path, "policies[0].search.params.steps") << e.what();
  }
  auto build_error = [&](const std::string& text) {
    auto r = registry();
    const ExperimentConfig cfg = load_experiment_config_from_string(text, "planner.yaml", r);
    try {
      build_policies(cfg);
    } catch (const ConfigError& e) {
      return e;
    }
    ADD_FAILURE() << "no ConfigError for:\n" << text;
    return ConfigError({}, "none");
  };
  ConfigError e = build_error(good_with(from, planner("", "", continuous)));
  EXPECT_EQ(e.where().key_path, "policies[0].search") << e.what();
  EXPECT_NE(e.problem().find("give the policy a `reward`"), std::string::npos) << e.what();
  e = build_error(good_with(from, planner("    reward: {plugin: montecarlo}\n", "", continuous)));
  EXPECT_NE(e.problem().find("'montecarlo' has none (use renyi or kl)"), std::string::npos) << e.what();
  e = build_error(good_with(from, planner("    reward: {plugin: kl, params: {mode: joint}}\n", "", continuous)));
  EXPECT_NE(e.problem().find("use mode: separable"), std::string::npos) << e.what();
  // The default mode is joint: the planner asks for separable by name.
  e = build_error(good_with(from, planner("    reward: {plugin: renyi}\n", "", continuous)));
  EXPECT_EQ(e.where().key_path, "policies[0].search") << e.what();
  EXPECT_NE(e.problem().find("use mode: separable"), std::string::npos) << e.what();
  e = build_error(good_with(from, planner(renyi, "", "{directions: 8, speeds: 2}")));
  EXPECT_NE(e.problem().find("continuous velocities"), std::string::npos) << e.what();
  // A platform that is not velocity-controlled cannot be given velocities at all.
  ConfigError f = error_of(good_with(from, renyi + "    search: {plugin: horizon}\n    actions:\n      - {platform: east, velocities: " + continuous + "}"));
  EXPECT_NE(f.problem().find("is not velocity-controlled"), std::string::npos) << f.what();
  auto r = registry();
  const ExperimentConfig ok = load_experiment_config_from_string(good_with(from, planner(renyi, ", params: {steps: 4}", continuous)), "ok.yaml", r);
  EXPECT_NO_THROW(build_policies(ok));
}

TEST(ExperimentConfig, ReadsAGoodConfig) {
  auto r = registry();
  const auto cfg = load_experiment_config_from_string(kGood, "good.yaml", r);
  EXPECT_EQ(cfg.experiment.name, "demo");
  EXPECT_EQ(cfg.experiment.realisations, 4);
  EXPECT_EQ(cfg.experiment.seed, 9u);
  EXPECT_EQ(cfg.experiment.threads, 1);
  EXPECT_EQ(cfg.experiment.output_dir, std::filesystem::path("results/demo"));
  ASSERT_EQ(cfg.scenario.platforms.size(), 2u);
  EXPECT_DOUBLE_EQ(cfg.sensor_plugins[0][0].parameters.real("sigma_deg"), 2.5);
  EXPECT_DOUBLE_EQ(cfg.sensor_plugins[1][0].parameters.real("sigma_deg"), 3.0);
  ASSERT_EQ(cfg.policies.size(), 2u);
  const auto& demo = cfg.policies[1].search.parameters;
  EXPECT_DOUBLE_EQ(demo.real("gain"), 2.0);
  EXPECT_EQ(demo.integer("count"), 3);
  EXPECT_TRUE(demo.boolean("enabled"));
  EXPECT_EQ(demo.string("mode"), "exact");
  EXPECT_EQ(demo.real_list("weights"), (std::vector<double>{1.0, 2.5}));
  EXPECT_NO_THROW(instantiate_plugins(cfg));
}

TEST(ExperimentConfig, ARequiredScenarioKeyLeftOutIsNamedWhereItBelongs) {
  // scenario.duration_s is declared required (experiment_option_keys).
  const auto e = error_of(good_with("  duration_s: 30\n", ""));
  EXPECT_EQ(e.where().key_path, "scenario.duration_s");
  EXPECT_NE(e.problem().find("missing required key 'duration_s'"), std::string::npos) << e.problem();
}

TEST(ExperimentConfig, UnknownKeyHasLocationPathAndSuggestion) {
  const auto e = error_of(good_with("  seed: 9", "  sed: 9"));
  EXPECT_EQ(e.where().line, 4);
  EXPECT_EQ(e.where().column, 3);
  EXPECT_EQ(e.where().key_path, "experiment.sed");
  EXPECT_NE(e.problem().find("unknown key 'sed' (did you mean 'seed'?)"), std::string::npos);
  EXPECT_NE(e.problem().find("allowed keys: realisations, seed, threads, name, output_dir"), std::string::npos);
  EXPECT_NE(std::string(e.what()).find("bad.yaml:4:3: experiment.sed: "), std::string::npos) << e.what();
}

TEST(ExperimentConfig, UnknownPluginParameter) {
  const auto e = error_of(good_with("{sigma_deg: 2.5}", "{sigma_dg: 2.5}"));
  EXPECT_EQ(e.where().key_path, "platforms[0].sensors[0].params.sigma_dg");
  EXPECT_EQ(e.where().line, 9);
  EXPECT_NE(e.problem().find("did you mean 'sigma_deg'?"), std::string::npos);
}

TEST(ExperimentConfig, OutOfRangePluginParameter) {
  const auto e = error_of(good_with("{sigma_deg: 2.5}", "{sigma_deg: -1}"));
  EXPECT_EQ(e.where().key_path, "platforms[0].sensors[0].params.sigma_deg");
  EXPECT_NE(e.problem().find("must be a real number in (0, 180) (deg), got -1"), std::string::npos) << e.problem();
}

TEST(ExperimentConfig, WrongTypePluginParameter) {
  const auto e = error_of(good_with("{sigma_deg: 2.5}", "{sigma_deg: wide}"));
  EXPECT_NE(e.problem().find("expected a real number"), std::string::npos) << e.problem();
  EXPECT_NE(e.problem().find("'wide'"), std::string::npos);
  const auto e2 = error_of(good_with("gain: 2,", "gain: 2, count: 1.5,"));
  EXPECT_EQ(e2.where().key_path, "policies[1].search.params.count");
  EXPECT_NE(e2.problem().find("expected an integer"), std::string::npos) << e2.problem();
}

TEST(ExperimentConfig, MissingRequiredPluginParameter) {
  const auto e = error_of(good_with("gain: 2, ", ""));
  EXPECT_EQ(e.where().key_path, "policies[1].search.params.gain");
  EXPECT_NE(e.problem().find("missing required parameter 'gain' of search plugin 'schema_demo'"), std::string::npos)
      << e.problem();
}

TEST(ExperimentConfig, UnknownPluginName) {
  const auto e = error_of(good_with("plugin: aoa", "plugin: aoaa"));
  EXPECT_EQ(e.where().key_path, "platforms[0].sensors[0].plugin");
  EXPECT_NE(e.problem().find("unknown sensor plugin 'aoaa' (did you mean 'aoa'?)"), std::string::npos);
}

TEST(ExperimentConfig, FrameworkValuesAreRangeChecked) {
  const auto e = error_of(good_with("realisations: 4", "realisations: 0"));
  EXPECT_EQ(e.where().key_path, "experiment.realisations");
  EXPECT_NE(e.problem().find("must be an integer in [1, 1000000], got 0"), std::string::npos) << e.problem();
  const auto dup = error_of(good_with("name: west", "name: east"));
  EXPECT_NE(dup.problem().find("already named 'east'"), std::string::npos);
  const auto missing = error_of(good_with("policies:", "polices:"));
  EXPECT_NE(missing.problem().find("did you mean 'policies'?"), std::string::npos);
}

TEST(ExperimentConfig, FactoryRefusalIsReportedAtThePluginLocation) {
  auto r = registry();
  const auto cfg = load_experiment_config_from_string(
      good_with("plugin: fixed", "plugin: throws_on_create"), "bad.yaml", r);
  try {
    instantiate_plugins(cfg);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.where().line, 17);
    EXPECT_NE(e.problem().find("gain and mode do not go together"), std::string::npos);
  }
}

TEST(ExperimentConfig, ScenarioAndTrackerSectionsAreChecked) {
  const auto motion = error_of(good_with("type: static", "type: statik"));
  EXPECT_NE(motion.problem().find("unknown motion type 'statik' (did you mean 'static'?)"), std::string::npos)
      << motion.problem();
  const auto arrival = error_of(good_with("      - plugin: aoa\n    motion: {type: controlled",
                                          "      - plugin: aoa\n        arrival: {type: fixed_rate, period_s: 1, jitter_s: 0.6}\n"
                                          "    motion: {type: controlled"));
  EXPECT_NE(arrival.problem().find("must be less than half of period_s"), std::string::npos) << arrival.problem();
  const auto track = error_of(std::string(kGood) +
                              "tracker:\n  initial_tracks:\n    - mean: [0, 0, 0, 0]\n"
                              "      covariance: [[1, 0, 0, 0], [0, -1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]\n");
  EXPECT_EQ(track.where().key_path, "tracker.initial_tracks[0].covariance");
  EXPECT_NE(track.problem().find("must be symmetric positive definite"), std::string::npos);
}

TEST(ExperimentConfig, TrackExistenceSettingsAreChecked) {
  const auto report = error_of(std::string(kGood) +
                               "tracker:\n  existence_prune_threshold: 0.01\n  existence_report_threshold: 0.005\n");
  EXPECT_EQ(report.where().key_path, "tracker.existence_report_threshold");
  EXPECT_NE(report.problem().find("0.01"), std::string::npos) << report.problem();
  const auto prune = error_of(std::string(kGood) + "tracker:\n  existence_prune_threshold: 0.7\n");
  EXPECT_EQ(prune.where().key_path, "tracker.existence_prune_threshold");
  const auto lifetime = error_of(std::string(kGood) + "tracker:\n  target_lifetime_s: 0\n");
  EXPECT_EQ(lifetime.where().key_path, "tracker.target_lifetime_s");
  const auto belief = error_of(std::string(kGood) + "tracker:\n  belief: {max_component: 5}\n");
  EXPECT_NE(belief.problem().find("did you mean 'max_components'?"), std::string::npos) << belief.problem();
  const auto cap = error_of(std::string(kGood) + "tracker:\n  belief: {max_components: 0}\n");
  EXPECT_EQ(cap.where().key_path, "tracker.belief.max_components");
  const auto pieces = error_of(std::string(kGood) + "tracker:\n  split: {max_pieces: 0}\n");
  EXPECT_EQ(pieces.where().key_path, "tracker.split.max_pieces");
  const auto by_weight = error_of(std::string(kGood) + "tracker:\n  split: {pieces_by_weight: sometimes}\n");
  EXPECT_EQ(by_weight.where().key_path, "tracker.split.pieces_by_weight");
  EXPECT_NE(by_weight.problem().find("true or false"), std::string::npos) << by_weight.problem();
  const auto threshold = error_of(std::string(kGood) + "tracker:\n  split: {nonlinearity_threshold: -1}\n");
  EXPECT_EQ(threshold.where().key_path, "tracker.split.nonlinearity_threshold");
  const auto gate = error_of(std::string(kGood) + "tracker:\n  gate_margin: 2\n");
  EXPECT_EQ(gate.where().key_path, "tracker.gate_margin");
}

TEST(ExperimentConfig, CloseRangeAndHypothesisOptionsAreReadAndChecked) {
  // Every section the declarations name is read (ray_update among them).
  auto r = registry();
  const ExperimentConfig c = load_experiment_config_from_string(
      std::string(kGood) +
          "tracker:\n  ray_update: {enabled: false, curvature_at_least: 0.2, receiver_within_std: 4, rays: 8}\n"
          "  uncontested_update: branch\n  hypothesis_merge_distance: 0.5\n  hypothesis_merge_existence: 0.2\n",
      "good.yaml", r);
  EXPECT_FALSE(c.tracker.ray_update.enabled);
  EXPECT_EQ(c.tracker.ray_update.curvature_at_least, 0.2);
  EXPECT_EQ(c.tracker.ray_update.receiver_within_std, 4.0);
  EXPECT_EQ(c.tracker.ray_update.rays, 8);
  EXPECT_EQ(c.tracker.association.uncontested, AssociationUpdate::kBranch);
  EXPECT_EQ(c.tracker.merge.hypothesis_distance, 0.5);
  EXPECT_EQ(c.tracker.merge.hypothesis_existence, 0.2);
  const auto rays = error_of(std::string(kGood) + "tracker:\n  ray_update: {rays: 1}\n");
  EXPECT_EQ(rays.where().key_path, "tracker.ray_update.rays");
  EXPECT_NE(rays.problem().find("[2, 200]"), std::string::npos) << rays.problem();
  const auto within = error_of(std::string(kGood) + "tracker:\n  ray_update: {receiver_within_std: 0}\n");
  EXPECT_EQ(within.where().key_path, "tracker.ray_update.receiver_within_std");
  const auto curvature = error_of(std::string(kGood) + "tracker:\n  ray_update: {curvature_at_least: -1}\n");
  EXPECT_EQ(curvature.where().key_path, "tracker.ray_update.curvature_at_least");
  const auto uncontested = error_of(std::string(kGood) + "tracker:\n  uncontested_update: sometimes\n");
  EXPECT_EQ(uncontested.where().key_path, "tracker.uncontested_update");
  EXPECT_NE(uncontested.problem().find("marginal, branch"), std::string::npos) << uncontested.problem();
  const auto tentative = error_of(std::string(kGood) + "tracker:\n  tentative_update: greedy\n");
  EXPECT_EQ(tentative.where().key_path, "tracker.tentative_update");
  EXPECT_NE(tentative.problem().find("marginal, branch"), std::string::npos) << tentative.problem();
  const auto distance = error_of(std::string(kGood) + "tracker:\n  hypothesis_merge_distance: -1\n");
  EXPECT_EQ(distance.where().key_path, "tracker.hypothesis_merge_distance");
  const auto existence = error_of(std::string(kGood) + "tracker:\n  hypothesis_merge_existence: 2\n");
  EXPECT_EQ(existence.where().key_path, "tracker.hypothesis_merge_existence");
  EXPECT_GT(existence.where().line, 0);
}

TEST(ExperimentConfig, ScanTimingOptionsAreReadAndChecked) {
  auto r = registry();
  const ExperimentConfig c = load_experiment_config_from_string(
      std::string(kGood) +
          "tracker:\n  scan_timing: {enabled: false, min_period_s: 1.5, max_period_s: 4, lock_after: 6, "
          "outlier_share: 0.05, lock_margin: 16, take_back: false}\n",
      "good.yaml", r);
  EXPECT_FALSE(c.tracker.scan_timing.enabled);
  EXPECT_EQ(c.tracker.scan_timing.min_period_s, 1.5);
  EXPECT_EQ(c.tracker.scan_timing.max_period_s, 4.0);
  EXPECT_EQ(c.tracker.scan_timing.lock_after, 6);
  EXPECT_EQ(c.tracker.scan_timing.outlier_share, 0.05);
  EXPECT_EQ(c.tracker.scan_timing.lock_margin, 16.0);
  EXPECT_FALSE(c.tracker.scan_timing.take_back);
  EXPECT_TRUE(TrackerOptions{}.scan_timing.take_back);
  const auto take_back = error_of(std::string(kGood) + "tracker:\n  scan_timing: {take_back: sometimes}\n");
  EXPECT_EQ(take_back.where().key_path, "tracker.scan_timing.take_back");
  EXPECT_GT(take_back.where().line, 0);
  const auto lock = error_of(std::string(kGood) + "tracker:\n  scan_timing: {lock_after: 2}\n");
  EXPECT_EQ(lock.where().key_path, "tracker.scan_timing.lock_after");
  EXPECT_NE(lock.problem().find("[3, 8]"), std::string::npos) << lock.problem();
  const auto share = error_of(std::string(kGood) + "tracker:\n  scan_timing: {outlier_share: 0}\n");
  EXPECT_EQ(share.where().key_path, "tracker.scan_timing.outlier_share");
  // Periods the wrong way round, or a minimum above the default maximum.
  const auto order = error_of(std::string(kGood) + "tracker:\n  scan_timing: {min_period_s: 3, max_period_s: 2}\n");
  EXPECT_EQ(order.where().key_path, "tracker.scan_timing.min_period_s");
  EXPECT_GT(order.where().line, 0);
  EXPECT_NE(order.problem().find("max_period_s"), std::string::npos) << order.problem();
  const auto above = error_of(std::string(kGood) + "tracker:\n  scan_timing: {min_period_s: 100}\n");
  EXPECT_EQ(above.where().key_path, "tracker.scan_timing.min_period_s");
}

TEST(ExperimentConfig, ComplexKeyIsAConfigError) {
  const auto e = error_of("experiment:\n  ? {a: 1}\n  : 2\n");
  EXPECT_GT(e.where().line, 0);
}

TEST(ExperimentConfig, BadFiles) {
  auto r = registry();
  const auto dir = std::filesystem::temp_directory_path() / "infosched_config_test";
  std::filesystem::create_directories(dir);
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return dir / name;
  };
  const auto message = [&](const std::filesystem::path& p) -> std::string {
    try {
      load_experiment_config(p, r);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(message(dir / "missing.yaml").find("missing.yaml: no such file"), std::string::npos);
  EXPECT_NE(message(dir).find("is a directory"), std::string::npos);
  EXPECT_NE(message(write("empty.yaml", "")).find("the file is empty"), std::string::npos);
  EXPECT_NE(message(write("list.yaml", "- a\n- b\n")).find("top level must be a mapping"), std::string::npos);
  const std::string invalid = message(write("invalid.yaml", "experiment:\n  name: [unclosed\n"));
  EXPECT_NE(invalid.find("invalid YAML"), std::string::npos) << invalid;
  EXPECT_NE(invalid.find("invalid.yaml:3:"), std::string::npos) << invalid;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace infosched
