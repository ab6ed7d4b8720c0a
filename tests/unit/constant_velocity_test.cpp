#include "infosched/model/constant_velocity.hpp"

#include <gtest/gtest.h>

namespace infosched {
namespace {

TEST(ConstantVelocity, TransitionComposes) {
  EXPECT_LT((cv_transition(1.5) * cv_transition(2.0) - cv_transition(3.5)).norm(), 1e-14);
  StateVector x;
  x << 10, 2, -5, 3;
  const StateVector y = cv_transition(4.0) * x;
  EXPECT_DOUBLE_EQ(y[kX], 18.0);
  EXPECT_DOUBLE_EQ(y[kY], 7.0);
  EXPECT_DOUBLE_EQ(y[kVx], 2.0);
}

TEST(ConstantVelocity, ProcessNoiseIsTheIntegralOfWhiteAcceleration) {
  // Q(tau) = int_0^tau F(s) G q G' F(s)' ds with G the acceleration input
  // (velocity components), by the midpoint rule.
  const double q = 1.7, tau = 3.0;
  StateMatrix g_q_g = StateMatrix::Zero();
  g_q_g(kVx, kVx) = g_q_g(kVy, kVy) = q;
  StateMatrix integral = StateMatrix::Zero();
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double s = (i + 0.5) * tau / n;
    const StateMatrix f = cv_transition(s);
    integral += f * g_q_g * f.transpose() * (tau / n);
  }
  EXPECT_LT((integral - cv_process_noise(q, tau)).norm(), 1e-6);
}

TEST(ConstantVelocity, ProcessNoiseAddsUpOverSubintervals) {
  // Q(a + b) = F(b) Q(a) F(b)' + Q(b): irregular steps are consistent.
  const double q = 0.5, a = 0.7, b = 1.9;
  const StateMatrix f = cv_transition(b);
  EXPECT_LT((f * cv_process_noise(q, a) * f.transpose() + cv_process_noise(q, b) -
             cv_process_noise(q, a + b)).norm(), 1e-12);
}

}  // namespace
}  // namespace infosched
