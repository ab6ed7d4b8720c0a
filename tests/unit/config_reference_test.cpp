// The core config's options are declared once: the config reader, the
// options' validate() and docs/config.md's tables all follow the declaration.

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "infosched/config/config_reference.hpp"
#include "infosched/config/experiment_option_keys.hpp"
#include "infosched/metrics/metric_option_keys.hpp"
#include "infosched/tracking/tracker_option_keys.hpp"

namespace infosched {
namespace {

TEST(ConfigReference, TheDocHoldsTheGeneratedTables) {
  std::ifstream in(std::string(INFOSCHED_SOURCE_DIR) + "/docs/config.md");
  ASSERT_TRUE(in) << "docs/config.md not found";
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  const auto begin = doc.find(kConfigReferenceBegin), end = doc.find(kConfigReferenceEnd);
  ASSERT_NE(begin, std::string::npos) << "docs/config.md lacks the marker " << kConfigReferenceBegin;
  ASSERT_NE(end, std::string::npos) << "docs/config.md lacks the marker " << kConfigReferenceEnd;
  const std::size_t from = begin + std::string(kConfigReferenceBegin).size() + 1;  // after the newline
  EXPECT_EQ(doc.substr(from, end - from), core_config_reference())
      << "docs/config.md's option tables differ from the declarations: run scripts/update_config_reference.sh";
}

TEST(ConfigReference, EveryDeclaredDefaultIsAllowedAndIsTheStructsDefault) {
  // The defaults come from the structs, so a range that excludes a default is
  // a declaration error; validate() of the default options is then empty.
  for (const auto& key : tracker_option_keys()) {
    EXPECT_EQ(key.spec.check(*key.spec.default_value), "") << "tracker." << key.path();
    EXPECT_EQ(format_value(key.get(TrackerOptions{})), format_value(*key.spec.default_value)) << key.path();
  }
  for (const auto& key : metric_option_keys()) {
    EXPECT_EQ(key.spec.check(*key.spec.default_value), "") << "metrics." << key.path();
  }
  for (const auto& key : experiment_option_keys()) {
    if (key.spec.required()) continue;  // scenario.duration_s: a config must give it
    EXPECT_EQ(key.spec.check(*key.spec.default_value), "") << key.path();
  }
  EXPECT_EQ(TrackerOptions{}.validate(), "");
  EXPECT_EQ(MetricOptions{}.validate(), "");
}

TEST(ConfigReference, ValidateNamesTheOptionAsTheConfigSpellsItWithWhatItAllows) {
  TrackerOptions o;
  o.split.max_pieces = 0;
  EXPECT_EQ(o.validate(), "split.max_pieces must be an integer in [1, 1000], got 0");
  MetricOptions m;
  m.ospa_order = 0.5;
  EXPECT_EQ(m.validate(), "ospa_order must be a real number >= 1, got 0.5");
}

TEST(ConfigReference, KeysAreUniquePerSection) {
  std::set<std::string> paths;
  for (const auto& key : tracker_option_keys()) EXPECT_TRUE(paths.insert(key.path()).second) << key.path();
}

}  // namespace
}  // namespace infosched
