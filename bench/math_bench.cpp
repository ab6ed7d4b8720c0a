// The math kernels every tracker update and reward evaluation runs.
#include <benchmark/benchmark.h>

#include "infosched/math/angles.hpp"
#include "infosched/math/unscented_transform.hpp"
#include "infosched/tracking/ray_bearing_update.hpp"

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

// One bearing update of one component along the rays from its receiver
// (ray_update.rays nodes), the tracker's update where a component holds
// its receiver: the cost against the unscented prediction above decides how
// far out the tracker can afford it.
void BM_RayBearingUpdate(benchmark::State& state) {
  GaussianComponent c;
  c.mean << 1030.0, 5.0, 1010.0, -3.0;
  c.covariance = StateMatrix::Identity() * 4.0;
  c.covariance(kX, kX) = c.covariance(kY, kY) = 100.0;
  const Vector2 receiver(1000.0, 1000.0);
  const int rays = static_cast<int>(state.range(0));
  double bearing = 0.3;
  for (auto _ : state) {
    bearing += 1e-6;
    benchmark::DoNotOptimize(ray_bearing_update(c, bearing, deg_to_rad(1.0), receiver, rays));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RayBearingUpdate)->Arg(16)->Arg(64);

}  // namespace
