// The math kernels every tracker update and reward evaluation runs.
#include <benchmark/benchmark.h>

#include "infosched/math/angles.hpp"
#include "infosched/math/unscented_transform.hpp"

namespace {

using namespace infosched;

void BM_UnscentedBearingPrediction(benchmark::State& state) {
  const UnscentedTransform ut;
  StateVector m;
  m << 500.0, 50.0, 3500.0, -40.0;
  StateMatrix p = StateMatrix::Identity() * 100.0;
  const auto bearing = [](const StateVector& x) -> MeasurementVector {
    MeasurementVector z(1);
    z[0] = std::atan2(x[kY] - 1000.0, x[kX] - 1000.0);
    return z;
  };
  const auto residual = [](const MeasurementVector& a, const MeasurementVector& b) -> MeasurementVector {
    MeasurementVector r(1);
    r[0] = wrap_angle(a[0] - b[0]);
    return r;
  };
  for (auto _ : state) {
    m[kX] += 1e-3;
    benchmark::DoNotOptimize(ut.predict(m, p, bearing, residual));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_UnscentedBearingPrediction);

}  // namespace
