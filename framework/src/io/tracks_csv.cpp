#include "infosched/io/tracks_csv.hpp"

#include <sstream>

namespace infosched {

std::string tracks_csv(const std::vector<TrackSnapshot>& snapshots) {
  std::ostringstream s;
  s.precision(17);
  s << "realisation,time_s,track,x_m,vx_mps,y_m,vy_mps";
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) s << ",P" << i << j;
  s << ",hypothesis_probability\n";
  for (const auto& snap : snapshots) {
    for (const auto& e : snap.estimates) {
      s << snap.realisation << ',' << snap.time_s << ',' << e.id;
      for (int i = 0; i < 4; ++i) s << ',' << e.mean[i];
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) s << ',' << e.covariance(i, j);
      s << ',' << snap.hypothesis_probability << '\n';
    }
  }
  return s.str();
}

}  // namespace infosched
