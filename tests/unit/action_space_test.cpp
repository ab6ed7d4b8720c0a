#include "infosched/search/action_space.hpp"

#include <gtest/gtest.h>

#include "infosched/errors.hpp"

namespace infosched {
namespace {

PlatformActionSpace tdoa_or_aoa() {
  return PlatformActionSpace({{0, {SensorSetting{}}}, {1, {SensorSetting{0.0}, SensorSetting{90.0}}}},
                             {Vector2(0, 0), Vector2(10, 0), Vector2(0, 10)}, 20.0);
}

TEST(PlatformActionSpace, EnumeratesSensorsSettingsAndVelocitiesInIndexOrder) {
  const auto s = tdoa_or_aoa();
  ASSERT_EQ(s.size(), 9u);
  const auto all = s.enumerate();
  for (std::size_t i = 0; i < all.size(); ++i) EXPECT_EQ(all[i], s.action(i)) << i;
  EXPECT_EQ(all[0].sensor, 0);
  EXPECT_EQ(all[3].sensor, 1);
  EXPECT_EQ(all[3].setting, SensorSetting{0.0});
  EXPECT_EQ(all[8].setting, SensorSetting{90.0});
  EXPECT_EQ(all[8].velocity, Vector2(0, 10));
  EXPECT_THROW(s.action(9), ParameterError);
}

TEST(PlatformActionSpace, ContainsChecksSensorSettingAndSpeed) {
  const auto s = tdoa_or_aoa();
  std::string why;
  EXPECT_TRUE(s.contains({1, SensorSetting{90.0}, Vector2(12, 12)}));  // inside the disk
  EXPECT_FALSE(s.contains({1, SensorSetting{45.0}, Vector2(0, 0)}, 1e-9, &why));
  EXPECT_NE(why.find("setting"), std::string::npos);
  EXPECT_FALSE(s.contains({2, SensorSetting{}, Vector2(0, 0)}, 1e-9, &why));
  EXPECT_FALSE(s.contains({0, SensorSetting{}, Vector2(30, 0)}, 1e-9, &why));
  EXPECT_NE(why.find("exceeds"), std::string::npos);
  const PlatformActionSpace discrete({{0, {SensorSetting{}}}}, {Vector2(0, 0), Vector2(10, 0)});
  EXPECT_FALSE(discrete.contains({0, SensorSetting{}, Vector2(5, 0)}));
  EXPECT_TRUE(discrete.contains({0, SensorSetting{}, Vector2(10, 0)}));
}

TEST(ActionSpace, JointSizeIsTheProduct) {
  const ActionSpace space({tdoa_or_aoa(), tdoa_or_aoa()});
  EXPECT_EQ(space.joint_size(), 81u);
  std::string why;
  EXPECT_FALSE(space.contains(JointAction{tdoa_or_aoa().action(0)}, 1e-9, &why));
  EXPECT_NE(why.find("1 entries for 2 platforms"), std::string::npos);
}

TEST(PlatformActionSpace, RejectsEmptyChoices) {
  EXPECT_THROW(PlatformActionSpace({}, {Vector2::Zero()}), ParameterError);
  EXPECT_THROW(PlatformActionSpace({{0, {}}}, {Vector2::Zero()}), ParameterError);
  EXPECT_THROW(PlatformActionSpace({{0, {SensorSetting{}}}}, {}), ParameterError);
}

}  // namespace
}  // namespace infosched
