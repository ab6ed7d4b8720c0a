#pragma once
// A track of one Gaussian component at (x, y), at rest, with position std
// `position_std` and unit velocity variance: what the tests of counterparts
// and of the track report build hypotheses from.

#include <memory>

#include "infosched/tracking/track.hpp"

namespace infosched::test_support {

inline TrackPtr gaussian_track(int id, double x, double y, double position_std = 10.0, double existence = 1.0) {
  auto t = std::make_shared<Track>();
  t->id = id;
  t->existence = existence;
  GaussianComponent c;
  c.weight = 1.0;
  c.mean << x, 0.0, y, 0.0;
  c.covariance = StateMatrix::Identity();
  c.covariance(kX, kX) = c.covariance(kY, kY) = position_std * position_std;
  t->density = GaussianMixture({c});
  return t;
}

}  // namespace infosched::test_support
