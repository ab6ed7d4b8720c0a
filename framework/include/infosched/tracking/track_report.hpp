#pragma once
// What the tracker reports of its hypotheses: the tracks of the most
// probable one whose existence, marginalised over all of them, reaches a
// threshold, each under a label that stays with the target, at its mean over
// the hypotheses that agree with the best one.
//
// The same target can be held under different ids (born from different
// measurements in different hypotheses), so in each hypothesis a reported
// track's counterpart is the track with its id, else the nearest
// statistically indistinguishable one (same_target_counterparts). Counting
// by id alone splits such a target's existence between its ids, and neither
// is reported.

#include <map>
#include <vector>

#include "infosched/tracking/track.hpp"

namespace infosched {

struct TrackEstimate {
  int id = 0;  // the label
  StateVector mean;
  StateMatrix covariance;
  double existence = 1.0;  // marginalised over the hypotheses
};

class TrackReport {
 public:
  // Throws ParameterError unless 0 < existence_threshold <= 1.
  explicit TrackReport(double existence_threshold);

  // The estimates from hypotheses given as log weights (any common offset)
  // and their tracks, all at one time. With w_h = P(h) r_h over the
  // hypotheses that hold a counterpart, each estimate's existence is
  // sum_h w_h; its mean is the w-weighted mean m of the counterparts whose
  // means lie inside the best track's own gate (squared Mahalanobis distance
  // under its covariance at most kChiSquare4Point999); its covariance is the
  // expected squared error of m over all of them,
  //   sum_h w_h (P_h + (m_h - m)(m_h - m)') / sum_h w_h.
  // The best hypothesis decides which targets are reported; the mean over
  // the association histories that agree with it says where: the best one
  // alone commits to a history that under clutter is often wrong, and a
  // counterpart outside its gate (a stale duplicate, a track still spread
  // along a bearing) is another account of the target, which only widens
  // the covariance.
  //
  // The label is the one the target was last reported under, if an id that
  // holds at least a tenth of its existence carries it and no other
  // estimate has taken it; else the oldest such id that is free (and not
  // another reported track's own); else its own id (or, taken too, a label
  // of its own beyond every id). So the best hypothesis flipping between two
  // ids of one target does not switch its label. Remembers the labels given.
  std::vector<TrackEstimate> report(const std::vector<double>& log_weights,
                                    const std::vector<std::vector<TrackPtr>>& tracks);

 private:
  double existence_threshold_;
  std::map<int, int> label_of_id_;  // the label each track id was last reported under
};

}  // namespace infosched
