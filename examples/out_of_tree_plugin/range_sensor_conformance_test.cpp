// The plugin author's side of the conformance kit: one factory, one line.
#include "infosched/conformance/gtest/conformance_suites.hpp"
#include "infosched/conformance/load_plugin.hpp"
#include "infosched/sensing/sensor_model.hpp"

struct RangeSensorFactory {
  static std::shared_ptr<const infosched::SensorModel> make() {
    return infosched::conformance::load_sensor_plugin(PLUGIN_FILE, "example_range");
  }
};

// GoogleTest pastes the suite name into identifiers, so enrol inside the
// suites' namespace.
namespace infosched::conformance {
INSTANTIATE_TYPED_TEST_SUITE_P(ExampleRange, SensorConformance, RangeSensorFactory);
}
