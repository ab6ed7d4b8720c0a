// The event loop on the paper's scenario A: arrival times follow the scan
// period, noise statistics match the sensors, draws are common across policies
// and independent of the thread count.

#include "infosched/sim/engine.hpp"
#include "infosched/sim/stand_off.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "infosched/conformance/load_plugin.hpp"
#include "infosched/errors.hpp"
#include "infosched/math/angles.hpp"
#include "infosched/sim/parallel_runner.hpp"

namespace infosched {
namespace {

const std::filesystem::path kBuiltins = INFOSCHED_BUILTIN_PLUGIN_DIR;
const std::filesystem::path kTestPlugins = INFOSCHED_TEST_PLUGIN_DIR;

std::shared_ptr<const SensorModel> sensor(const std::string& name,
                                          const std::map<std::string, ParameterValue>& params) {
  return conformance::load_sensor_plugin(kBuiltins / ("infosched_sensor_" + name + ".so"), name, params);
}

Scenario scenario_a(double detection_probability = 1.0, double false_alarm_rate_hz = 0.0) {
  Scenario s;
  s.duration_s = 60.0;
  TargetSpec t;
  t.initial_state << 500, 50, 3500, -40;
  s.targets.push_back({"T1", t});
  for (const Vector2& position : {Vector2(1000, 1000), Vector2(2500, 2000)}) {
    PlatformSpec p{"S", PlatformMotion::fixed_at(position), {}};
    p.sensors.push_back({"aoa", sensor("aoa", {{"sigma_deg", 3.0}, {"detection_probability", detection_probability}}),
                         false_alarm_rate_hz, {}});
    p.sensors.push_back({"tdoa", sensor("tdoa", {}), false_alarm_rate_hz, {}});
    s.platforms.push_back(std::move(p));
  }
  return s;
}

Policy policy(const std::string& search_name, const std::vector<int>& sensors) {
  Policy p;
  p.name = search_name;
  p.search = conformance::load_search_plugin(kBuiltins / ("infosched_search_" + search_name + ".so"), search_name);
  for (int i = 0; i < 2; ++i) {
    PlatformChoices c;
    for (int s : sensors) {
      c.sensors.push_back(SensorChoice{s, s == 1 ? std::vector<SensorSetting>{{0.0}, {45.0}, {90.0}}
                                                 : std::vector<SensorSetting>{SensorSetting{}}});
    }
    p.platforms.push_back(c);
  }
  return p;
}

TEST(Engine, PulsesArriveOncePerScanAtEachReceiver) {
  const Scenario s = scenario_a();
  const Truth truth(s, 7, 0);
  const RunRecord r = run_policy(s, truth, policy("fixed", {0}), nullptr);
  for (int platform = 0; platform < 2; ++platform) {
    std::vector<double> times;
    for (const auto& m : r.measurements)
      if (m.platform == platform) times.push_back(m.time_s);
    ASSERT_GE(times.size(), 28u);
    ASSERT_LE(times.size(), 31u);
    const Vector2 receiver = s.platforms[static_cast<std::size_t>(platform)].motion.pose(0).position;
    const auto bearing = [&](double t) {
      const Vector2 d = receiver - position_of(truth.targets()[0].state(t));
      return std::atan2(d.y(), d.x());
    };
    for (std::size_t i = 1; i < times.size(); ++i) {
      // Between two pulses the beam (pi rad/s) turns once plus however far the
      // bearing from the target to the receiver moved: near the closest pass
      // (79 m from S2 at t = 39 s) that stretches the interval well past 2 s.
      const double expected =
          (2.0 * kPi + wrap_angle(bearing(times[i]) - bearing(times[i - 1]))) / kPi;
      EXPECT_NEAR(times[i] - times[i - 1], expected, 1e-6) << platform << " " << i;
      if (platform == 0) {
        EXPECT_NEAR(times[i] - times[i - 1], 2.0, 0.1);
      }
    }
  }
  EXPECT_EQ(r.decisions.size(), r.measurements.size() + 1);  // one at t = 0
}

TEST(Engine, MeasurementNoiseMatchesTheSensors) {
  const Scenario s = scenario_a();
  double aoa_sq = 0, tdoa_sq = 0;
  int aoa_n = 0, tdoa_n = 0;
  for (std::uint64_t r = 0; r < 20; ++r) {
    const Truth truth(s, 11, r);
    for (const auto& m : run_policy(s, truth, policy("random", {0, 1}), nullptr).measurements) {
      ASSERT_EQ(m.origin, 0);
      if (m.sensor == 0) {
        aoa_sq += std::pow(wrap_angle(m.value[0] - m.true_value[0]), 2);
        ++aoa_n;
      } else {
        tdoa_sq += std::pow(m.value[0] - m.true_value[0], 2);
        ++tdoa_n;
      }
    }
  }
  ASSERT_GT(aoa_n, 200);
  ASSERT_GT(tdoa_n, 200);
  // Standard deviations within 4 standard errors of the configured values.
  EXPECT_NEAR(std::sqrt(aoa_sq / aoa_n) / deg_to_rad(3.0), 1.0, 4.0 / std::sqrt(2.0 * aoa_n));
  EXPECT_NEAR(std::sqrt(tdoa_sq / tdoa_n) / 6e-9, 1.0, 4.0 / std::sqrt(2.0 * tdoa_n));
}

TEST(Engine, PoliciesShareTheRandomDraws) {
  // Pulse times do not depend on the sensor chosen, and a pulse measured by
  // AOA under both policies carries the same noise draw.
  const Scenario s = scenario_a();
  const Truth truth(s, 5, 3);
  const RunRecord baseline = run_policy(s, truth, policy("fixed", {0}), nullptr);
  const RunRecord random = run_policy(s, truth, policy("random", {0, 1}), nullptr);
  ASSERT_EQ(baseline.measurements.size(), random.measurements.size());
  int shared_aoa = 0;
  for (std::size_t i = 0; i < baseline.measurements.size(); ++i) {
    const auto& a = baseline.measurements[i];
    const auto& b = random.measurements[i];
    EXPECT_EQ(a.time_s, b.time_s);
    EXPECT_EQ(a.platform, b.platform);
    if (b.sensor == 0) {
      EXPECT_EQ(a.value[0], b.value[0]);
      ++shared_aoa;
    }
  }
  EXPECT_GT(shared_aoa, 5);
}

TEST(Engine, DetectionProbabilityAndFalseAlarms) {
  const Scenario s = scenario_a(0.7, 0.2);
  int pulses = 0, detected = 0, clutter = 0;
  for (std::uint64_t r = 0; r < 30; ++r) {
    const Truth truth(s, 2, r);
    const RunRecord rec = run_policy(s, truth, policy("fixed", {0}), nullptr);
    for (const auto& m : rec.measurements) (m.origin < 0 ? clutter : detected) += 1;
    pulses += rec.missed_detections;
  }
  pulses += detected;
  EXPECT_NEAR(static_cast<double>(detected) / pulses, 0.7, 4 * std::sqrt(0.21 / pulses));
  // 0.2 per second per sensor, 2 sensors, 60 s, 30 runs: 720 expected.
  EXPECT_NEAR(clutter, 720.0, 4 * std::sqrt(720.0));
}

TEST(Engine, ResultsDoNotDependOnTheThreadCount) {
  const Scenario s = scenario_a(0.9, 0.1);
  const Policy p = policy("random", {0, 1});
  const auto run = [&](int threads) {
    return run_realisations<std::vector<Measurement>>(8, threads, [&](std::size_t r) {
      const Truth truth(s, 99, r);
      return run_policy(s, truth, p, nullptr).measurements;
    });
  };
  const auto one = run(1), two = run(2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t r = 0; r < one.size(); ++r) {
    ASSERT_EQ(one[r].size(), two[r].size()) << r;
    for (std::size_t i = 0; i < one[r].size(); ++i) {
      EXPECT_EQ(one[r][i].time_s, two[r][i].time_s);
      EXPECT_EQ(one[r][i].value, two[r][i].value);
      EXPECT_EQ(one[r][i].sensor, two[r][i].sensor);
    }
  }
}

TEST(Engine, ASearchLeavingItsSpaceIsReported) {
  const Scenario s = scenario_a();
  Policy p = policy("fixed", {0});
  p.search = conformance::load_search_plugin(kTestPlugins / "infosched_test_test_plugins.so", "escapes");
  const Truth truth(s, 1, 0);
  try {
    run_policy(s, truth, p, nullptr);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("outside the action space"), std::string::npos) << e.what();
  }
}

TEST(Engine, ControlledPlatformsFlyTheChosenVelocities) {
  Scenario s = scenario_a();
  s.platforms[0].motion = PlatformMotion::controlled({1000, 1000}, 100.0);
  Policy p = policy("random", {0});
  p.platforms[0].directions = 8;
  p.platforms[0].speeds = 3;
  const Truth truth(s, 4, 0);
  const RunRecord r = run_policy(s, truth, p, nullptr);
  // Replaying the decisions reproduces the receiver positions of the measurements.
  for (const auto& m : r.measurements) {
    const auto poses = platform_poses(s, r.decisions, m.time_s);
    EXPECT_LT((poses[static_cast<std::size_t>(m.platform)].position - m.pose.position).norm(), 1e-6);
  }
  double travelled = (platform_poses(s, r.decisions, 60.0)[0].position - Vector2(1000, 1000)).norm();
  EXPECT_GT(travelled, 0.0);
  EXPECT_LE(travelled, 6000.0 + 1e-6);
}

TEST(StandOff, KeepsOnlyVelocitiesOutsideTheRadiusAndFallsBackToTheFarthest) {
  BeliefView belief;
  belief.hypothesis_probabilities = {0.6, 0.4};
  // Hypothesis 0: one target of two components; hypothesis 1: it elsewhere.
  belief.components.push_back({0.3, StateVector(100, 0, 0, 0), StateMatrix::Identity(), 0, 0});
  belief.components.push_back({0.3, StateVector(120, 0, 0, 0), StateMatrix::Identity(), 0, 0});
  belief.components.push_back({0.4, StateVector(0, 0, 300, 0), StateMatrix::Identity(), 1, 0});
  const auto targets = stand_off_targets(belief);
  ASSERT_EQ(targets.size(), 2u);
  EXPECT_TRUE(targets[0].isApprox(Vector2(110, 0)));  // the weighted mean of its components
  EXPECT_TRUE(targets[1].isApprox(Vector2(0, 300)));
  // From the origin with T = 2 s, nearest target: east (50 m/s) 10 m, north
  // 149 m, standing still 110 m, west 210 m.
  const std::vector<Vector2> grid{{50, 0}, {0, 50}, {-50, 0}, {0, 0}};
  EXPECT_EQ(velocities_keeping_stand_off(grid, Vector2::Zero(), 2.0, targets, 160.0), (std::vector<Vector2>{{-50, 0}}));
  EXPECT_EQ(velocities_keeping_stand_off(grid, Vector2::Zero(), 2.0, targets, 105.0),
            (std::vector<Vector2>{{0, 50}, {-50, 0}, {0, 0}}));
  // Nothing keeps 1 km: the velocity that gets farthest from the nearest target.
  const auto fallback = velocities_keeping_stand_off(grid, Vector2::Zero(), 2.0, targets, 1000.0);
  EXPECT_EQ(fallback, (std::vector<Vector2>{{-50, 0}}));
}

}  // namespace
}  // namespace infosched
