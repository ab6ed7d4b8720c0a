// Truth from a table, fixed-rate sensors and known initial tracks.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "infosched/conformance/linear_position_sensor.hpp"
#include "infosched/conformance/load_plugin.hpp"
#include "infosched/errors.hpp"
#include "infosched/model/tabulated_trajectory.hpp"
#include "infosched/model/target_trajectory.hpp"
#include "infosched/sim/engine.hpp"
#include "infosched/tracking/multi_bernoulli_mixture_tracker.hpp"

namespace infosched {
namespace {

const std::filesystem::path kBuiltins = INFOSCHED_BUILTIN_PLUGIN_DIR;

std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "infosched_csv_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

std::string csv_error(const std::string& text) {
  try {
    TabulatedTrajectory::read_csv(write("t.csv", text));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(TabulatedTrajectory, AStraightLineTableIsTheConstantVelocityTarget) {
  std::string text = "time_s,x_m,y_m\n";
  for (int k = 0; k <= 60; k += 5) {
    text += std::to_string(k) + "," + std::to_string(500 + 50 * k) + "," + std::to_string(3500 - 40 * k) + "\n";
  }
  const auto table = TabulatedTrajectory::read_csv(write("line.csv", text));
  TargetSpec cv;
  cv.initial_state << 500, 50, 3500, -40;
  auto rng = make_keyed_generator(1);
  const TargetTrajectory straight(cv, 60, 0.5, rng);
  for (double t = 0; t <= 60; t += 0.37) {
    EXPECT_LT((table.state(t) - straight.state(t)).norm(), 1e-9) << t;
  }
}

TEST(TabulatedTrajectory, InterpolatesGivenVelocities) {
  const auto table = TabulatedTrajectory::read_csv(write("v.csv", "vx_mps,time_s,x_m,y_m,vy_mps\n0,0,0,0,0\n10,2,10,0,0\n"));
  const StateVector x = table.state(1.0);
  EXPECT_DOUBLE_EQ(x[kX], 5.0);
  EXPECT_DOUBLE_EQ(x[kVx], 5.0);
}

TEST(TabulatedTrajectory, MalformedFilesNameTheLineAndColumn) {
  EXPECT_NE(csv_error("").find("t.csv: the trajectory file is empty; expected a header row time_s,x_m,y_m"), std::string::npos);
  EXPECT_NE(csv_error("time_s,x_m\n0,1\n1,2\n").find("t.csv:1:1: missing column 'y_m'"), std::string::npos)
      << csv_error("time_s,x_m\n0,1\n1,2\n");
  const std::string bad_number = csv_error("time_s,x_m,y_m\n0,1,2\n1,abc,2\n");
  EXPECT_NE(bad_number.find("t.csv:3:3: x_m: expected a finite number, got 'abc'"), std::string::npos) << bad_number;
  const std::string backwards = csv_error("time_s,x_m,y_m\n0,1,2\n2,1,2\n1,1,2\n");
  EXPECT_NE(backwards.find("t.csv:4:1: time_s: time goes backwards"), std::string::npos) << backwards;
  EXPECT_NE(csv_error("time_s,x_m,y_m,z_m\n").find("unknown column 'z_m'"), std::string::npos);
  EXPECT_NE(csv_error("time_s,x_m,y_m\n0,1,2\n").find("at least two rows"), std::string::npos);
}

TEST(TabulatedTrajectory, WindowsLineEndsAndAByteOrderMarkReadAsPlainText) {
  const std::string text = "# a comment\ntime_s, x_m ,y_m\n0,0,0\n\n2,10,4\n";
  std::string crlf;
  for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const auto plain = TabulatedTrajectory::read_csv(write("lf.csv", text));
  for (const auto& variant : {crlf, "\xEF\xBB\xBF" + text, "\xEF\xBB\xBF" + crlf}) {
    const auto other = TabulatedTrajectory::read_csv(write("variant.csv", variant));
    EXPECT_EQ(other.state(1.0), plain.state(1.0));
  }
  EXPECT_EQ(plain.state(1.0), (StateVector() << 5, 5, 2, 2).finished());
  EXPECT_NE(csv_error("time_s,x_m,x_m\n").find("t.csv:1:12: column 'x_m' given twice"), std::string::npos)
      << csv_error("time_s,x_m,x_m\n");
  EXPECT_NE(csv_error("time_s,x_m,y_m\n0,1,2,\n").find("t.csv:2:1: expected 3 columns"), std::string::npos);
}

TEST(FixedRateArrival, SamplesEveryPeriodWithBoundedJitter) {
  Scenario s;
  s.duration_s = 30;
  TargetSpec t;
  t.initial_state << 1000, 5, 1000, 0;
  s.targets.push_back({"T", t});
  auto aoa = conformance::load_sensor_plugin(kBuiltins / "infosched_sensor_aoa.so", "aoa");
  ArrivalModel a{true, 1.0, 0.25, 0.1};
  s.platforms.push_back({"P", PlatformMotion::fixed_at({0, 0}), {{"aoa", aoa, 0.0, a}}});
  Policy p;
  p.search = conformance::load_search_plugin(kBuiltins / "infosched_search_fixed.so", "fixed");
  p.platforms.push_back(PlatformChoices{{SensorChoice{0, {SensorSetting{}}}}});
  const Truth truth(s, 1, 0);
  const RunRecord r = run_policy(s, truth, p, nullptr);
  ASSERT_EQ(r.measurements.size(), 30u);
  for (std::size_t k = 0; k < r.measurements.size(); ++k) {
    EXPECT_NEAR(r.measurements[k].time_s, 0.25 + static_cast<double>(k), 0.1 + 1e-12) << k;
  }
}

TEST(FixedRateArrival, SimultaneousSamplesAreEachMeasuredInAFixedOrder) {
  // Two receivers sampling at the same instants, and one receiver seeing two
  // targets at once: every sample is a measurement (none is dropped for
  // sharing a time stamp), ordered by platform, then target.
  Scenario s;
  s.duration_s = 10;
  TargetSpec a, b;
  a.initial_state << 1000, 5, 1000, 0;
  b.initial_state << -1000, 0, 2000, 3;
  s.targets.push_back({"A", a});
  s.targets.push_back({"B", b});
  auto aoa = conformance::load_sensor_plugin(kBuiltins / "infosched_sensor_aoa.so", "aoa");
  const ArrivalModel every_second{true, 1.0, 0.5, 0.0};
  s.platforms.push_back({"P", PlatformMotion::fixed_at({0, 0}), {{"aoa", aoa, 0.0, every_second}}});
  s.platforms.push_back({"Q", PlatformMotion::fixed_at({500, -300}), {{"aoa", aoa, 0.0, every_second}}});
  Policy p;
  p.search = conformance::load_search_plugin(kBuiltins / "infosched_search_fixed.so", "fixed");
  p.platforms.assign(2, PlatformChoices{{SensorChoice{0, {SensorSetting{}}}}});
  const Truth truth(s, 1, 0);
  const RunRecord r = run_policy(s, truth, p, nullptr);
  ASSERT_EQ(r.measurements.size(), 10u * 2u * 2u);
  for (std::size_t k = 0; k < r.measurements.size(); ++k) {
    const Measurement& m = r.measurements[k];
    EXPECT_DOUBLE_EQ(m.time_s, 0.5 + static_cast<double>(k / 4)) << k;
    EXPECT_EQ(m.platform, static_cast<int>(k % 4 / 2)) << k;
    EXPECT_EQ(m.origin, static_cast<int>(k % 2)) << k;
  }
}

TEST(InitialTracks, StartTheTrackerWithoutBirth) {
  TrackerOptions o;
  o.model.birth_rate_hz = 0.0;
  GaussianComponent c;
  c.mean << 100, 0, 200, 0;
  c.covariance = StateMatrix::Identity() * 400.0;
  o.model.initial_tracks.push_back(GaussianMixture({c}));
  MultiBernoulliMixtureTracker tracker(o);
  ASSERT_EQ(tracker.estimates(0.0).size(), 1u);
  const conformance::LinearPositionSensor sensor(10.0);
  Measurement m;
  m.time_s = 1.0;
  m.value = MeasurementVector(2);
  m.value << 103, 198;
  tracker.update(m, sensor, 0.0);
  // With birth off and no clutter the measurement must update the known track.
  ASSERT_EQ(tracker.hypotheses().size(), 1u);
  ASSERT_EQ(tracker.estimates(1.0).size(), 1u);
  EXPECT_NEAR(tracker.estimates(1.0)[0].mean[kX], 103.0, 2.0);
}

}  // namespace
}  // namespace infosched
