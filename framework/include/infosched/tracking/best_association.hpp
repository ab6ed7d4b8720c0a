#pragma once
// What the tracker's most probable hypothesis made of one measurement: the
// existing track that took it, or the track it started (a new target, or a
// false alarm kept as a tentative track), or neither. For `infosched track
// --associations`: why a track lives on is usually in which measurements it
// took.

#include <optional>
#include <vector>

#include "infosched/tracking/multi_bernoulli_mixture_tracker.hpp"

namespace infosched {

struct BestAssociation {
  std::optional<int> track;    // an existing track updated with the measurement
  std::optional<int> started;  // a track the measurement started
};

// Taken just before the update with a measurement, read just after it. A
// track that took the measurement is a new object with that measurement's
// time as its last update; the tracks held before are kept alive here, so a
// track updated by an earlier measurement of the same time is told apart.
class AssociationProbe {
 public:
  explicit AssociationProbe(const MultiBernoulliMixtureTracker& before);
  BestAssociation after(const MultiBernoulliMixtureTracker& tracker, double time_s) const;

 private:
  std::vector<TrackPtr> held_;  // sorted by address
  int first_new_id_ = 0;        // ids are handed out in increasing order
};

}  // namespace infosched
