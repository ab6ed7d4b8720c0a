#pragma once
// Typed GoogleTest suites over the conformance checks. A plugin built with
// infosched_add_plugin() and tested with infosched_add_plugin_test() (CMake)
// enrols each of its plugins with one line, from any namespace:
//
//   INFOSCHED_SENSOR_CONFORMANCE(ExampleRange, "example_range");
//   INFOSCHED_REWARD_CONFORMANCE(MyReward, "my_reward");
//   INFOSCHED_SEARCH_CONFORMANCE(MySearch, "my_search");
//
// The first argument names the test suite; the plugin is created with its
// defaults from the library under test (INFOSCHED_PLUGIN_FILE, defined by
// infosched_add_plugin_test). For other parameters or check options, write a
// factory type with a static make() (and optionally a static options()
// returning the kind's *CheckOptions) and enrol it with
// INFOSCHED_SENSOR_CONFORMANCE_WITH(Name, Factory) (and the reward and search
// forms).

#include <gtest/gtest.h>

#include <memory>
#include <type_traits>

#include "infosched/conformance/checks.hpp"
#include "infosched/conformance/load_plugin.hpp"
#include "infosched/reward/reward.hpp"
#include "infosched/search/action_search.hpp"

namespace infosched::conformance {

namespace detail {
template <typename Factory, typename Options>
Options options_of() {
  if constexpr (requires { Factory::options(); }) {
    return Factory::options();
  } else {
    return Options{};
  }
}
}  // namespace detail

#define INFOSCHED_EXPECT_CHECK(call)                       \
  do {                                                     \
    const ::infosched::conformance::CheckResult r_ = call; \
    EXPECT_TRUE(r_.passed) << r_.name << ": " << r_.detail; \
    if (r_.skipped) GTEST_SKIP() << r_.detail;             \
  } while (0)

template <typename Factory>
class SensorConformance : public ::testing::Test {
 protected:
  std::shared_ptr<const SensorModel> sensor_ = Factory::make();
  SensorCheckOptions options_ = detail::options_of<Factory, SensorCheckOptions>();
};
TYPED_TEST_SUITE_P(SensorConformance);
TYPED_TEST_P(SensorConformance, JacobianMatchesFiniteDifferences) {
  INFOSCHED_EXPECT_CHECK(check_sensor_jacobian(*this->sensor_, this->options_));
}
TYPED_TEST_P(SensorConformance, PositionDerivativesMatchFiniteDifferences) {
  INFOSCHED_EXPECT_CHECK(check_sensor_position_derivatives(*this->sensor_, this->options_));
}
TYPED_TEST_P(SensorConformance, ResidualWrapsAngles) {
  INFOSCHED_EXPECT_CHECK(check_sensor_residual(*this->sensor_, this->options_));
}
TYPED_TEST_P(SensorConformance, NoiseIsSpdAndDetectionIsAProbability) {
  INFOSCHED_EXPECT_CHECK(check_sensor_noise_and_detection(*this->sensor_, this->options_));
}
TYPED_TEST_P(SensorConformance, SamplingMatchesNoiseModel) {
  INFOSCHED_EXPECT_CHECK(check_sensor_sampling(*this->sensor_, this->options_));
}
TYPED_TEST_P(SensorConformance, BirthDensityCoversTruth) {
  INFOSCHED_EXPECT_CHECK(check_sensor_birth(*this->sensor_, this->options_));
}
TYPED_TEST_P(SensorConformance, DegenerateGeometryIsReported) {
  INFOSCHED_EXPECT_CHECK(check_sensor_degenerate_geometry(*this->sensor_, this->options_));
}
TYPED_TEST_P(SensorConformance, ScalarLinearisationMatchesDefault) {
  INFOSCHED_EXPECT_CHECK(check_sensor_scalar_linearisation(*this->sensor_, this->options_));
}
TYPED_TEST_P(SensorConformance, BearingGeometryMatchesMeasurement) {
  INFOSCHED_EXPECT_CHECK(check_sensor_bearing_geometry(*this->sensor_, this->options_));
}
REGISTER_TYPED_TEST_SUITE_P(SensorConformance, JacobianMatchesFiniteDifferences,
                            PositionDerivativesMatchFiniteDifferences, ResidualWrapsAngles, NoiseIsSpdAndDetectionIsAProbability,
                            SamplingMatchesNoiseModel, BirthDensityCoversTruth,
                            DegenerateGeometryIsReported, ScalarLinearisationMatchesDefault,
                            BearingGeometryMatchesMeasurement);

template <typename Factory>
class RewardConformance : public ::testing::Test {
 protected:
  std::shared_ptr<const Reward> reward_ = Factory::make();
  RewardCheckOptions options_ = detail::options_of<Factory, RewardCheckOptions>();
};
TYPED_TEST_SUITE_P(RewardConformance);
TYPED_TEST_P(RewardConformance, FiniteAndNonnegative) {
  INFOSCHED_EXPECT_CHECK(check_reward_finite_nonnegative(*this->reward_, this->options_));
}
TYPED_TEST_P(RewardConformance, UninformativeMeasurementGivesZero) {
  INFOSCHED_EXPECT_CHECK(check_reward_uninformative(*this->reward_, this->options_));
}
TYPED_TEST_P(RewardConformance, MonotoneInNoise) {
  INFOSCHED_EXPECT_CHECK(check_reward_monotone_in_noise(*this->reward_, this->options_));
}
TYPED_TEST_P(RewardConformance, Deterministic) {
  INFOSCHED_EXPECT_CHECK(check_reward_deterministic(*this->reward_, this->options_));
}
TYPED_TEST_P(RewardConformance, SeparableWhenDeclared) {
  INFOSCHED_EXPECT_CHECK(check_reward_separable(*this->reward_, this->options_));
}
TYPED_TEST_P(RewardConformance, AlternativesMatchEvaluate) {
  INFOSCHED_EXPECT_CHECK(check_reward_alternatives(*this->reward_, this->options_));
}
TYPED_TEST_P(RewardConformance, DetectionProbabilityScalesAMeasurement) {
  INFOSCHED_EXPECT_CHECK(check_reward_detection_probability(*this->reward_, this->options_));
}
TYPED_TEST_P(RewardConformance, ValueIsPerTarget) {
  INFOSCHED_EXPECT_CHECK(check_reward_per_target(*this->reward_, this->options_));
}
REGISTER_TYPED_TEST_SUITE_P(RewardConformance, FiniteAndNonnegative,
                            UninformativeMeasurementGivesZero, MonotoneInNoise, Deterministic,
                            SeparableWhenDeclared, AlternativesMatchEvaluate, DetectionProbabilityScalesAMeasurement,
                            ValueIsPerTarget);

template <typename Factory>
class SearchConformance : public ::testing::Test {
 protected:
  std::shared_ptr<const ActionSearch> search_ = Factory::make();
  SearchCheckOptions options_ = detail::options_of<Factory, SearchCheckOptions>();
};
TYPED_TEST_SUITE_P(SearchConformance);
TYPED_TEST_P(SearchConformance, ResultInsideActionSpace) {
  INFOSCHED_EXPECT_CHECK(check_search_inside_space(*this->search_, this->options_));
}
TYPED_TEST_P(SearchConformance, DeterministicForASeed) {
  INFOSCHED_EXPECT_CHECK(check_search_deterministic(*this->search_, this->options_));
}
TYPED_TEST_P(SearchConformance, FindsOptimum) {
  INFOSCHED_EXPECT_CHECK(check_search_finds_optimum(*this->search_, this->options_));
}
TYPED_TEST_P(SearchConformance, ReportedRewardMatchesObjective) {
  INFOSCHED_EXPECT_CHECK(check_search_reports_reward(*this->search_, this->options_));
}
TYPED_TEST_P(SearchConformance, WorksWithADecisionContext) {
  INFOSCHED_EXPECT_CHECK(check_search_with_decision_context(*this->search_, this->options_));
}
REGISTER_TYPED_TEST_SUITE_P(SearchConformance, ResultInsideActionSpace, DeterministicForASeed,
                            FindsOptimum, ReportedRewardMatchesObjective, WorksWithADecisionContext);

// A test program need not instantiate every kind.
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(SensorConformance);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(RewardConformance);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(SearchConformance);

}  // namespace infosched::conformance

// Enrolment from any namespace (GoogleTest pastes the suite's name into
// identifiers, so INSTANTIATE_TYPED_TEST_SUITE_P must sit in its namespace).
#define INFOSCHED_DETAIL_CONFORMANCE_WITH(suite, name, factory)               \
  namespace infosched::conformance {                                          \
  INSTANTIATE_TYPED_TEST_SUITE_P(name, suite, factory);                       \
  }                                                                           \
  static_assert(true, "")
#define INFOSCHED_SENSOR_CONFORMANCE_WITH(name, factory) \
  INFOSCHED_DETAIL_CONFORMANCE_WITH(SensorConformance, name, factory)
#define INFOSCHED_REWARD_CONFORMANCE_WITH(name, factory) \
  INFOSCHED_DETAIL_CONFORMANCE_WITH(RewardConformance, name, factory)
#define INFOSCHED_SEARCH_CONFORMANCE_WITH(name, factory) \
  INFOSCHED_DETAIL_CONFORMANCE_WITH(SearchConformance, name, factory)

// The plugin `plugin` of the library under test, with its defaults.
#define INFOSCHED_DETAIL_PLUGIN_FACTORY(name, loader, type, plugin)                            \
  namespace infosched::conformance {                                                            \
  struct name##PluginFactory {                                                                  \
    static std::shared_ptr<const type> make() { return loader(INFOSCHED_PLUGIN_FILE, plugin); } \
  };                                                                                            \
  }                                                                                             \
  static_assert(true, "")
#define INFOSCHED_SENSOR_CONFORMANCE(name, plugin)                                              \
  INFOSCHED_DETAIL_PLUGIN_FACTORY(name, load_sensor_plugin, ::infosched::SensorModel, plugin); \
  INFOSCHED_SENSOR_CONFORMANCE_WITH(name, name##PluginFactory)
#define INFOSCHED_REWARD_CONFORMANCE(name, plugin)                                         \
  INFOSCHED_DETAIL_PLUGIN_FACTORY(name, load_reward_plugin, ::infosched::Reward, plugin); \
  INFOSCHED_REWARD_CONFORMANCE_WITH(name, name##PluginFactory)
#define INFOSCHED_SEARCH_CONFORMANCE(name, plugin)                                               \
  INFOSCHED_DETAIL_PLUGIN_FACTORY(name, load_search_plugin, ::infosched::ActionSearch, plugin); \
  INFOSCHED_SEARCH_CONFORMANCE_WITH(name, name##PluginFactory)
