// Counterparts of reported tracks in another hypothesis: by id first, else
// the nearest statistically indistinguishable track, each used once.

#include <gtest/gtest.h>

#include "infosched/tracking/same_target.hpp"
#include "support/gaussian_track.hpp"

namespace infosched {
namespace {

TrackPtr track(int id, double x, double y, double position_std = 10.0, double existence = 1.0) {
  return test_support::gaussian_track(id, x, y, position_std, existence);
}

TEST(SameTarget, MatchesByIdWhereverTheTrackIs) {
  const std::vector<TrackPtr> reported{track(1, 0, 0, 10)};
  const std::vector<TrackPtr> held{track(7, 0, 0, 10), track(1, 5000, 0, 10)};
  EXPECT_EQ(same_target_counterparts(reported, held), (std::vector<int>{1}));
}

TEST(SameTarget, TakesTheNearestIndistinguishableTrackUnderAnotherId) {
  // Summed position variance 2 * 10^2: 40 m apart in x is d^2 = 8, below the
  // chi-square(4) 99.9% point 18.47; 70 m apart is 24.5, above it.
  const std::vector<TrackPtr> reported{track(1, 0, 0, 10)};
  EXPECT_EQ(same_target_counterparts(reported, {track(2, 70, 0, 10), track(3, 40, 0, 10)}), (std::vector<int>{1}));
  EXPECT_EQ(same_target_counterparts(reported, {track(2, 70, 0, 10)}), (std::vector<int>{-1}));
  // Just either side of the threshold: sqrt(18.47 * 200) = 60.78 m.
  EXPECT_EQ(same_target_counterparts(reported, {track(2, 60.7, 0, 10)}), (std::vector<int>{0}));
  EXPECT_EQ(same_target_counterparts(reported, {track(2, 60.9, 0, 10)}), (std::vector<int>{-1}));
}

TEST(SameTarget, UsesEachHeldTrackOnceAndIdsFirst) {
  // Reported 1 and 2 both near held 5; 2 keeps its own id elsewhere, so 1
  // takes 5. A third reported track near the same place finds nothing left.
  const std::vector<TrackPtr> reported{track(1, 0, 0, 10), track(2, 10, 0, 10), track(3, 5, 0, 10)};
  const std::vector<TrackPtr> held{track(5, 2, 0, 10), track(2, 3000, 0, 10)};
  EXPECT_EQ(same_target_counterparts(reported, held), (std::vector<int>{0, 1, -1}));
}

}  // namespace
}  // namespace infosched
