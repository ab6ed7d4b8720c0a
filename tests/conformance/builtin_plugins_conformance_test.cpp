// The built-in plugins run the same typed conformance suites an out-of-tree
// plugin author runs; the deliberately wrong test plugins must fail them.

#include <gtest/gtest.h>

#include "infosched/conformance/gtest/conformance_suites.hpp"
#include "infosched/conformance/linear_position_sensor.hpp"
#include "infosched/conformance/load_plugin.hpp"
#include "infosched/conformance/plugin_checks.hpp"
#include "infosched/search/action_search.hpp"
#include "infosched/sensing/sensor_model.hpp"

namespace infosched::conformance {
namespace {

const std::filesystem::path kBuiltins = INFOSCHED_BUILTIN_PLUGIN_DIR;
const std::filesystem::path kTestPlugins = INFOSCHED_TEST_PLUGIN_DIR;

struct AoaFactory {
  static std::shared_ptr<const SensorModel> make() {
    return load_sensor_plugin(kBuiltins / "infosched_sensor_aoa.so", "aoa");
  }
};
struct TdoaFactory {
  static std::shared_ptr<const SensorModel> make() {
    return load_sensor_plugin(kBuiltins / "infosched_sensor_tdoa.so", "tdoa");
  }
};
struct RangeRateFactory {
  static std::shared_ptr<const SensorModel> make() {
    return load_sensor_plugin(kBuiltins / "infosched_sensor_range_rate.so", "range_rate");
  }
};
struct LinearPositionFactory {
  static std::shared_ptr<const SensorModel> make() {
    return std::make_shared<LinearPositionSensor>(25.0);
  }
};
using SensorFactories = ::testing::Types<AoaFactory, TdoaFactory, RangeRateFactory, LinearPositionFactory>;
INSTANTIATE_TYPED_TEST_SUITE_P(Builtin, SensorConformance, SensorFactories);

struct FixedFactory {
  static std::shared_ptr<const ActionSearch> make() {
    return load_search_plugin(kBuiltins / "infosched_search_fixed.so", "fixed");
  }
};
struct RandomFactory {
  static std::shared_ptr<const ActionSearch> make() {
    return load_search_plugin(kBuiltins / "infosched_search_random.so", "random",
                              {{"continuous", true}});
  }
};
// The search plugin `Name` from the built-in library infosched_search_<Library>.
template <const char* Name, const char* Library = Name>
struct BuiltinSearchFactory {
  static std::shared_ptr<const ActionSearch> make() {
    return load_search_plugin(kBuiltins / ("infosched_search_" + std::string(Library) + ".so"), Name);
  }
};
constexpr char kGrid[] = "grid", kCoordinate[] = "coordinate", kJoint[] = "joint", kWeightedBest[] = "weighted_best",
               kNlopt[] = "nlopt", kHorizon[] = "horizon";
using SearchFactories =
    ::testing::Types<FixedFactory, RandomFactory, BuiltinSearchFactory<kGrid, kCoordinate>, BuiltinSearchFactory<kCoordinate>,
                     BuiltinSearchFactory<kJoint>, BuiltinSearchFactory<kWeightedBest>, BuiltinSearchFactory<kNlopt>,
                     BuiltinSearchFactory<kHorizon>>;
INSTANTIATE_TYPED_TEST_SUITE_P(Builtin, SearchConformance, SearchFactories);

TEST(ConformanceCanFail, SensorWithWrongJacobianFailsTheJacobianCheck) {
  auto sensor = load_sensor_plugin(kTestPlugins / "infosched_test_test_plugins.so", "wrong_jacobian");
  const CheckResult r = check_sensor_jacobian(*sensor);
  EXPECT_FALSE(r.passed);
  EXPECT_NE(r.detail.find("differs from central differences"), std::string::npos) << r.detail;
}

TEST(ConformanceCanFail, SearchThatEscapesItsSpaceFails) {
  auto search = load_search_plugin(kTestPlugins / "infosched_test_test_plugins.so", "escapes");
  const CheckResult r = check_search_inside_space(*search);
  EXPECT_FALSE(r.passed);
  EXPECT_NE(r.detail.find("velocity"), std::string::npos) << r.detail;
}

TEST(ConformanceCanFail, SensorWithBiasedSamplingFails) {
  // The linear sensor with noise declared 25 m but sampled with 25 m is fine;
  // a sensor claiming less noise than it samples must fail the sampling check.
  class Overconfident final : public SensorModel {
   public:
    LinearPositionSensor inner{50.0};
    int measurement_dimension() const override { return 2; }
    std::span<const SettingSpec> settings() const override { return {}; }
    MeasurementSpace measurement_space(const PlatformPose& p, const SensorSetting& s) const override {
      return inner.measurement_space(p, s);
    }
    MeasurementVector measure(const StateVector& x, const PlatformPose& p, const SensorSetting& s) const override {
      return inner.measure(x, p, s);
    }
    MeasurementJacobian jacobian(const StateVector& x, const PlatformPose& p, const SensorSetting& s) const override {
      return inner.jacobian(x, p, s);
    }
    MeasurementMatrix noise_covariance(const StateVector&, const PlatformPose&, const SensorSetting&) const override {
      return MeasurementMatrix::Identity(2, 2) * 45.0 * 45.0;  // claims 45 m, samples 50 m
    }
    MeasurementVector residual(const MeasurementVector& a, const MeasurementVector& b) const override { return a - b; }
    double detection_probability(const StateVector&, const PlatformPose&, const SensorSetting&) const override { return 1; }
    MeasurementVector sample(const StateVector& x, const PlatformPose& p, const SensorSetting& s, RandomGenerator& g) const override {
      return inner.sample(x, p, s, g);
    }
    GaussianMixture birth_density(const MeasurementVector& z, const PlatformPose& p, const SensorSetting& s,
                                  const BirthOptions& o) const override {
      return inner.birth_density(z, p, s, o);
    }
  } sensor;
  EXPECT_FALSE(check_sensor_sampling(sensor).passed);
}

TEST(PluginChecks, ReportsAFactoryThatThrows) {
  PluginRegistry registry;
  const auto p = registry.resolve(PluginKind::kSearch,
                                  (kTestPlugins / "infosched_test_test_plugins.so").string() + ":throws_on_create");
  const auto report = check_plugin(p);
  ASSERT_FALSE(report.empty());
  EXPECT_FALSE(all_passed(report));
  EXPECT_NE(report[0].detail.find("gain and mode do not go together"), std::string::npos);
}

TEST(PluginChecks, ReportsARequiredParameterWithoutDefault) {
  PluginRegistry registry;
  const auto p = registry.resolve(PluginKind::kSearch,
                                  (kTestPlugins / "infosched_test_test_plugins.so").string() + ":schema_demo");
  const auto report = check_plugin(p);
  ASSERT_EQ(report.size(), 1u);
  EXPECT_NE(report[0].detail.find("missing required parameter 'gain'"), std::string::npos);
}

}  // namespace
}  // namespace infosched::conformance
