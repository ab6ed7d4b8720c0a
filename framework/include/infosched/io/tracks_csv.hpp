#pragma once
// tracks.csv: the tracker's estimates at the metric times, one row per
// realisation, time and track of the most probable hypothesis:
//   realisation,time_s,track,x_m,vx_mps,y_m,vy_mps,P00..P33 (row-major),hypothesis_probability
// Written by `infosched simulate --tracks` (closed loop) and `infosched track`
// (replay of a measurement log); 17 significant digits, so the two compare
// byte for byte.

#include <string>
#include <vector>

#include "infosched/tracking/multi_bernoulli_mixture_tracker.hpp"

namespace infosched {

struct TrackSnapshot {
  std::size_t realisation = 0;
  double time_s = 0.0;
  std::vector<TrackEstimate> estimates;
  double hypothesis_probability = 0.0;
};

std::string tracks_csv(const std::vector<TrackSnapshot>& snapshots);

}  // namespace infosched
