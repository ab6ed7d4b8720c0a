// Overrides of config values (run --set, sweep --set): the syntax, paths
// through mappings and lists, sections added, errors that say what the config
// has, the cartesian product of points, and relative file paths made absolute.

#include "infosched/config/config_override.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "infosched/errors.hpp"

namespace infosched {
namespace {

const std::string kConfig = R"(experiment: {name: x, realisations: 3}
scenario:
  targets:
    - {name: T1, trajectory_file: data/t1.csv}
tracker: {max_hypotheses: 20}
policies:
  - name: S1
    reward: {plugin: renyi, params: {alpha: 0.5}}
    search: {plugin: coordinate}
  - name: S2
    reward: {plugin: kl}
    search: {plugin: my_plugins/libmine.so}
)";

std::string error_of(const std::vector<ConfigOverride>& o) {
  try {
    apply_overrides(kConfig, "c.yaml", o);
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigOverride, ParsesValuesAndKeepsBracketedLists) {
  const auto [path, values] = parse_sweep_option("policies[S1].reward.params.alpha=0.1,0.3, 0.5");
  EXPECT_EQ(path, "policies[S1].reward.params.alpha");
  EXPECT_EQ(values, (std::vector<std::string>{"0.1", "0.3", " 0.5"}));
  EXPECT_EQ(parse_sweep_option("a.b=[1, 2],[3,4]").second, (std::vector<std::string>{"[1, 2]", "[3,4]"}));
  EXPECT_EQ(parse_sweep_option("a.b={x: 1, y: 2},{x: 3}").second, (std::vector<std::string>{"{x: 1, y: 2}", "{x: 3}"}));
  for (const std::string bad : {"alpha", "=1", "a=", "a=1,,2"}) {
    EXPECT_THROW(parse_sweep_option(bad), ParameterError) << bad;
  }
}

TEST(ConfigOverride, SetsValuesThroughMappingsAndLists) {
  const std::string out = apply_overrides(kConfig, "c.yaml",
                                          {{"policies[S1].reward.params.alpha", "0.3"},
                                           {"tracker.max_hypotheses", "60"},
                                           {"policies[1].reward.params.alpha", "0.9"}});  // added: kl had none
  EXPECT_NE(out.find("alpha: 0.3"), std::string::npos) << out;
  EXPECT_NE(out.find("max_hypotheses: 60"), std::string::npos) << out;
  EXPECT_NE(out.find("alpha: 0.9"), std::string::npos) << out;
  EXPECT_EQ(out.find("alpha: 0.5"), std::string::npos) << out;
}

TEST(ConfigOverride, AddsTheSectionsAConfigLeavesAtTheirDefaults) {
  // tracker.scan_timing and the kl policy's reward params are not in the
  // config: both are added, nested where the path says.
  const std::string out = apply_overrides(kConfig, "c.yaml",
                                          {{"tracker.scan_timing.take_back", "false"},
                                           {"policies[S2].search.params.pieces", "{a: 1, b: [2, 3]}"}});
  const YAML::Node root = YAML::Load(out);
  EXPECT_FALSE(root["tracker"]["scan_timing"]["take_back"].as<bool>()) << out;
  EXPECT_EQ(root["tracker"]["max_hypotheses"].as<int>(), 20) << out;
  EXPECT_EQ(root["policies"][1]["search"]["params"]["pieces"]["b"][1].as<int>(), 3) << out;
  EXPECT_EQ(root["policies"][1]["search"]["plugin"].as<std::string>(), "my_plugins/libmine.so") << out;
  // A misspelt section is added too: the strict reader refuses it with the
  // keys allowed there (cli.run_set_misspelt_section).
  EXPECT_TRUE(YAML::Load(apply_overrides(kConfig, "c.yaml", {{"trackr.max_hypotheses", "1"}}))["trackr"]);
}

TEST(ConfigOverride, ABrokenPathSaysWhatTheConfigHas) {
  // A list element is not made up: a missing list says what the mapping has.
  EXPECT_NE(error_of({{"polices[S1].reward.plugin", "kl"}}).find("has no key 'polices' (did you mean 'policies'?)"),
            std::string::npos);
  EXPECT_NE(error_of({{"policies[S3].reward.plugin", "kl"}}).find("no element named 'S3'"), std::string::npos);
  EXPECT_NE(error_of({{"policies[S3].reward.plugin", "kl"}}).find("names: S1, S2"), std::string::npos);
  EXPECT_NE(error_of({{"policies[7].reward.plugin", "kl"}}).find("has 2 elements; no index 7"), std::string::npos);
  EXPECT_NE(error_of({{"policies[S1].reward", "kl"}}).find("is a mapping, not a value"), std::string::npos);
  EXPECT_NE(error_of({{"tracker.max_hypotheses", "[1,"}}).find("not a YAML value"), std::string::npos);
  EXPECT_NE(error_of({{"tracker..x", "1"}}).find("is not a key"), std::string::npos);
}

TEST(ConfigOverride, PointsAreEveryCombinationFirstOptionSlowest) {
  const auto points = sweep_points({{"a", {"1", "2"}}, {"b", {"x", "y", "z"}}});
  ASSERT_EQ(points.size(), 6u);
  EXPECT_EQ(points[0][0].value + points[0][1].value, "1x");
  EXPECT_EQ(points[2][0].value + points[2][1].value, "1z");
  EXPECT_EQ(points[3][0].value + points[3][1].value, "2x");
}

TEST(ConfigOverride, RelativeFilePathsBecomeAbsolute) {
  const std::string out = apply_overrides(kConfig, "c.yaml", {}, "/data/study");
  EXPECT_NE(out.find("/data/study/data/t1.csv"), std::string::npos) << out;
  EXPECT_NE(out.find("/data/study/my_plugins/libmine.so"), std::string::npos) << out;
  EXPECT_NE(out.find("plugin: coordinate"), std::string::npos) << out;  // a plugin name stays a name
}

}  // namespace
}  // namespace infosched
