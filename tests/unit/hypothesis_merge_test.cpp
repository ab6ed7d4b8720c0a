// Merging hypotheses that say the same thing (tracking/hypothesis_merge.hpp):
// copies merge with their weights summed and each track the mixture of its
// versions; hypotheses that differ, in a track's place, existence or ids, stay
// apart; tracks every member shares stay the same object.

#include <gtest/gtest.h>

#include <cmath>

#include "infosched/tracking/hypothesis_merge.hpp"
#include "support/gaussian_track.hpp"

namespace infosched {
namespace {

using test_support::gaussian_track;

Hypothesis hypothesis(double probability, std::vector<TrackPtr> tracks) {
  return Hypothesis{std::log(probability), std::move(tracks)};
}

const auto kKeepEveryComponent = [](GaussianMixture& density) { density.normalise(); };

TEST(HypothesisMerge, ACloseCopyMergesIntoTheHeavierWithTheMixtureOfItsTracks) {
  // Track 1 at x = 0 (std 10 m) and at x = 5 m: squared distance 0.25, within 1.
  const TrackPtr shared = gaussian_track(2, 500.0, 0.0);
  std::vector<Hypothesis> h{hypothesis(0.6, {gaussian_track(1, 0.0, 0.0, 10.0, 1.0), shared}),
                            hypothesis(0.4, {shared, gaussian_track(1, 5.0, 0.0, 10.0, 0.95)})};
  EXPECT_EQ(merge_similar_hypotheses(h, 1.0, 0.1, kKeepEveryComponent), 1u);
  ASSERT_EQ(h.size(), 1u);
  EXPECT_NEAR(std::exp(h[0].log_weight), 1.0, 1e-12);
  ASSERT_EQ(h[0].tracks.size(), 2u);
  // The heavier hypothesis' order; the shared track is the same object.
  EXPECT_EQ(h[0].tracks[1], shared);
  const Track& merged = *h[0].tracks[0];
  EXPECT_EQ(merged.id, 1);
  // Existence: the weighted mean 0.6 x 1 + 0.4 x 0.95; density: the versions
  // weighted by hypothesis weight times existence, so the mean is at
  // 0.4 x 0.95 x 5 / 0.98.
  EXPECT_NEAR(merged.existence, 0.98, 1e-12);
  ASSERT_EQ(merged.density.size(), 2u);
  EXPECT_NEAR(merged.density.mean()[kX], 0.4 * 0.95 * 5.0 / 0.98, 1e-12);
  // Its covariance holds the spread between the versions.
  const double w = 0.4 * 0.95 / 0.98;
  EXPECT_NEAR(merged.density.covariance()(kX, kX), 100.0 + w * (1.0 - w) * 25.0, 1e-9);
}

TEST(HypothesisMerge, HypothesesThatDifferStayApart) {
  const TrackPtr shared = gaussian_track(2, 500.0, 0.0);
  // 15 m apart at std 10 m: squared distance 2.25 > 1.
  std::vector<Hypothesis> far{hypothesis(0.6, {gaussian_track(1, 0.0, 0.0), shared}),
                              hypothesis(0.4, {gaussian_track(1, 15.0, 0.0), shared})};
  EXPECT_EQ(merge_similar_hypotheses(far, 1.0, 0.1, kKeepEveryComponent), 0u);
  EXPECT_EQ(far.size(), 2u);
  // The same place, existence 1 against 0.8.
  std::vector<Hypothesis> unsure{hypothesis(0.6, {gaussian_track(1, 0.0, 0.0, 10.0, 1.0)}),
                                 hypothesis(0.4, {gaussian_track(1, 0.0, 0.0, 10.0, 0.8)})};
  EXPECT_EQ(merge_similar_hypotheses(unsure, 1.0, 0.1, kKeepEveryComponent), 0u);
  // A track more in one than in the other, and a different id.
  std::vector<Hypothesis> more{hypothesis(0.6, {gaussian_track(1, 0.0, 0.0), shared}),
                               hypothesis(0.4, {gaussian_track(1, 0.0, 0.0)})};
  EXPECT_EQ(merge_similar_hypotheses(more, 1.0, 0.1, kKeepEveryComponent), 0u);
  std::vector<Hypothesis> other{hypothesis(0.6, {gaussian_track(1, 0.0, 0.0)}),
                                hypothesis(0.4, {gaussian_track(3, 0.0, 0.0)})};
  EXPECT_EQ(merge_similar_hypotheses(other, 1.0, 0.1, kKeepEveryComponent), 0u);
  // Distance 0 switches merging off, even for copies.
  std::vector<Hypothesis> copies{hypothesis(0.6, {gaussian_track(1, 0.0, 0.0)}),
                                 hypothesis(0.4, {gaussian_track(1, 0.0, 0.0)})};
  EXPECT_EQ(merge_similar_hypotheses(copies, 0.0, 0.1, kKeepEveryComponent), 0u);
}

TEST(HypothesisMerge, EachMergesIntoTheHeaviestItMatchesAndTheResultStaysSorted) {
  // Hypotheses 0.3 (at 0 m), 0.25 (at 30 m), 0.2 (at 2 m: into the first),
  // 0.15 (at 31 m: into the second), 0.1 (at 60 m: alone).
  std::vector<Hypothesis> h{hypothesis(0.3, {gaussian_track(1, 0.0, 0.0)}),
                            hypothesis(0.25, {gaussian_track(1, 30.0, 0.0)}),
                            hypothesis(0.2, {gaussian_track(1, 2.0, 0.0)}),
                            hypothesis(0.15, {gaussian_track(1, 31.0, 0.0)}),
                            hypothesis(0.1, {gaussian_track(1, 60.0, 0.0)})};
  EXPECT_EQ(merge_similar_hypotheses(h, 1.0, 0.1, kKeepEveryComponent), 2u);
  ASSERT_EQ(h.size(), 3u);
  EXPECT_NEAR(std::exp(h[0].log_weight), 0.5, 1e-12);
  EXPECT_NEAR(std::exp(h[1].log_weight), 0.4, 1e-12);
  EXPECT_NEAR(std::exp(h[2].log_weight), 0.1, 1e-12);
  EXPECT_NEAR(h[0].tracks[0]->density.mean()[kX], 0.2 * 2.0 / 0.5, 1e-9);
  EXPECT_NEAR(h[1].tracks[0]->density.mean()[kX], (0.25 * 30.0 + 0.15 * 31.0) / 0.4, 1e-9);
  EXPECT_NEAR(h[2].tracks[0]->density.mean()[kX], 60.0, 1e-12);
}

}  // namespace
}  // namespace infosched
