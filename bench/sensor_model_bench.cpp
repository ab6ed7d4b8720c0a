// Sensor model evaluations (h + Jacobian) per second, through the plugin
// interface exactly as the tracker and rewards call them.
#include <benchmark/benchmark.h>

#include "infosched/conformance/load_plugin.hpp"
#include "infosched/sensing/sensor_model.hpp"

namespace {

using namespace infosched;

void BM_SensorMeasureAndJacobian(benchmark::State& state, const char* library, const char* name) {
  const auto sensor = conformance::load_sensor_plugin(
      std::string(INFOSCHED_BUILTIN_PLUGIN_DIR) + "/" + library, name);
  PlatformPose pose;
  pose.position = {1000.0, 1000.0};
  SensorSetting setting;
  for (const auto& spec : sensor->settings()) setting.push_back(spec.default_value);
  StateVector x;
  x << 500.0, 50.0, 3500.0, -40.0;
  double sink = 0.0;
  for (auto _ : state) {
    x[kX] += 1e-3;
    const MeasurementVector z = sensor->measure(x, pose, setting);
    const MeasurementJacobian h = sensor->jacobian(x, pose, setting);
    sink += z[0] + h(0, kX);
  }
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK_CAPTURE(BM_SensorMeasureAndJacobian, aoa, "infosched_sensor_aoa.so", "aoa");
BENCHMARK_CAPTURE(BM_SensorMeasureAndJacobian, tdoa, "infosched_sensor_tdoa.so", "tdoa");

}  // namespace
