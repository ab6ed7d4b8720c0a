// A component tau seconds back, given only what it says now
// (tracking/retrodict_component.hpp): against a Monte Carlo of
// the constant-velocity model run backwards, x(t - tau) = F(-tau) (x(t) - w)
// with x(t) drawn from the component and w from the process noise.

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>

#include "infosched/math/random.hpp"
#include "infosched/model/constant_velocity.hpp"
#include "infosched/tracking/retrodict_component.hpp"

namespace infosched {
namespace {

StateVector draw(const StateMatrix& lower, RandomGenerator& rng) {
  StateVector z;
  for (int i = 0; i < 4; ++i) z(i) = standard_normal(rng);
  return lower * z;
}

TEST(RetrodictComponent, MatchesTheModelRunBackwards) {
  GaussianComponent c;
  c.weight = 0.3;
  c.mean << 1200.0, -8.0, 700.0, 5.0;
  c.covariance << 400.0, 30.0, -50.0, 2.0,  //
      30.0, 9.0, 1.0, 0.5,                  //
      -50.0, 1.0, 900.0, 20.0,              //
      2.0, 0.5, 20.0, 4.0;
  const double q = 0.5, tau = 6.0;
  const GaussianComponent back = retrodict_component(c, q, tau);
  EXPECT_EQ(back.weight, c.weight);

  RandomGenerator rng(11);
  const StateMatrix now = c.covariance.llt().matrixL();
  const StateMatrix noise = cv_process_noise(q, tau).llt().matrixL();
  const StateMatrix f_back = cv_transition(-tau);
  constexpr int kDraws = 200000;
  StateVector sum = StateVector::Zero();
  StateMatrix outer = StateMatrix::Zero();
  for (int n = 0; n < kDraws; ++n) {
    const StateVector x = f_back * (c.mean + draw(now, rng) - draw(noise, rng));
    sum += x;
    outer += x * x.transpose();
  }
  const StateVector mean = sum / kDraws;
  const StateMatrix covariance = outer / kDraws - mean * mean.transpose();
  for (int i = 0; i < 4; ++i) {
    // Monte Carlo error: std / sqrt(N) for the mean, sqrt(2 / N) of the
    // variance scale for the covariance; 5 of them.
    const double std_i = std::sqrt(back.covariance(i, i));
    EXPECT_NEAR(mean(i), back.mean(i), 5.0 * std_i / std::sqrt(kDraws)) << i;
    for (int j = 0; j < 4; ++j) {
      const double scale = std_i * std::sqrt(back.covariance(j, j));
      EXPECT_NEAR(covariance(i, j), back.covariance(i, j), 5.0 * scale * std::sqrt(2.0 / kDraws)) << i << j;
    }
  }
}

TEST(RetrodictComponent, NoTimeBackIsTheComponent) {
  GaussianComponent c;
  c.mean << 1.0, 2.0, 3.0, 4.0;
  c.covariance = StateMatrix::Identity();
  const GaussianComponent back = retrodict_component(c, 0.5, 0.0);
  EXPECT_EQ(back.mean, c.mean);
  EXPECT_EQ(back.covariance, c.covariance);
}

}  // namespace
}  // namespace infosched
