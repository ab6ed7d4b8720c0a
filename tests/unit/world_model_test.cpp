#include <gtest/gtest.h>

#include <cmath>

#include "infosched/errors.hpp"
#include "infosched/model/constant_velocity.hpp"
#include "infosched/model/platform_motion.hpp"
#include "infosched/model/target_trajectory.hpp"

namespace infosched {
namespace {

TEST(TargetTrajectory, WithoutNoiseIsAStraightLine) {
  TargetSpec spec;
  spec.initial_state << 500, 50, 3500, -40;
  auto rng = make_keyed_generator(1);
  const TargetTrajectory t(spec, 60.0, 0.5, rng);
  const StateVector x = t.state(39.0);
  EXPECT_NEAR(x[kX], 500 + 50 * 39.0, 1e-9);
  EXPECT_NEAR(x[kY], 3500 - 40 * 39.0, 1e-9);
}

TEST(TargetTrajectory, PresenceFollowsAppearAndDisappear) {
  TargetSpec spec;
  spec.appear_s = 10;
  spec.disappear_s = 20;
  auto rng = make_keyed_generator(1);
  const TargetTrajectory t(spec, 60.0, 0.5, rng);
  EXPECT_FALSE(t.present(9.9));
  EXPECT_TRUE(t.present(15));
  EXPECT_FALSE(t.present(20.1));
}

TEST(TargetTrajectory, NoisyTruthHasTheModelCovariance) {
  // Spread of the state after 10 s over many draws against Q accumulated on the grid.
  TargetSpec spec;
  spec.process_noise_q = 2.0;
  const int n = 4000;
  StateMatrix scatter = StateMatrix::Zero();
  for (int i = 0; i < n; ++i) {
    auto rng = make_keyed_generator(3, static_cast<std::uint64_t>(i));
    const TargetTrajectory t(spec, 10.0, 0.5, rng);
    const StateVector x = t.state(10.0);
    scatter += x * x.transpose();
  }
  scatter /= n;
  const StateMatrix expected = cv_process_noise(2.0, 10.0);
  for (int i : {kX, kVx, kY, kVy}) {
    EXPECT_NEAR(scatter(i, i) / expected(i, i), 1.0, 0.1) << i;
  }
  EXPECT_NEAR(scatter(kX, kVx) / expected(kX, kVx), 1.0, 0.1);
}

TEST(PlatformMotion, WaypointsAtConstantSpeedThenHold) {
  const auto m = PlatformMotion::waypoints({{0, 0}, {300, 400}, {300, 0}}, 50.0);
  EXPECT_LT((m.pose(5.0).position - Vector2(150, 200)).norm(), 1e-9);
  EXPECT_LT((m.pose(5.0).velocity - Vector2(30, 40)).norm(), 1e-9);
  EXPECT_LT((m.pose(12.0).position - Vector2(300, 300)).norm(), 1e-9);
  EXPECT_LT((m.pose(100.0).position - Vector2(300, 0)).norm(), 1e-9);
  EXPECT_DOUBLE_EQ(m.pose(100.0).velocity.norm(), 0.0);
  EXPECT_THROW(PlatformMotion::waypoints({{0, 0}}, 5.0), ParameterError);
}

TEST(PlatformMotion, ControlledFollowsCommandsAndClipsSpeed) {
  auto m = PlatformMotion::controlled({0, 0}, 100.0);
  m.command_velocity(0.0, {10, 0});
  m.command_velocity(2.0, {0, 300});  // clipped to 100 m/s
  EXPECT_LT((m.pose(1.0).position - Vector2(10, 0)).norm(), 1e-12);
  EXPECT_LT((m.pose(3.0).position - Vector2(20, 100)).norm(), 1e-12);
  EXPECT_THROW(m.command_velocity(1.0, {0, 0}), ParameterError);
  auto still = PlatformMotion::fixed_at({5, 5});
  EXPECT_THROW(still.command_velocity(0.0, {1, 0}), ParameterError);
}

}  // namespace
}  // namespace infosched
