// The realisations of an MPI job shared out over its ranks: every pending
// realisation exactly once, for awkward rank counts.

#include <gtest/gtest.h>

#include <map>
#include <numeric>

#include "infosched/errors.hpp"
#include "infosched/sim/rank_partition.hpp"

namespace infosched {
namespace {

void expect_exact_cover(const std::vector<std::size_t>& pending, int ranks) {
  std::map<std::size_t, int> times_run;
  std::size_t smallest = pending.size(), largest = 0;
  for (int rank = 0; rank < ranks; ++rank) {
    const auto mine = realisations_for_rank(pending, rank, ranks);
    smallest = std::min(smallest, mine.size());
    largest = std::max(largest, mine.size());
    for (std::size_t i = 1; i < mine.size(); ++i) EXPECT_LT(mine[i - 1], mine[i]) << "in order";
    for (std::size_t r : mine) ++times_run[r];
  }
  EXPECT_EQ(times_run.size(), pending.size()) << ranks << " ranks";
  for (std::size_t r : pending) EXPECT_EQ(times_run[r], 1) << "realisation " << r << ", " << ranks << " ranks";
  EXPECT_LE(largest - smallest, 1u) << "balanced";
}

TEST(RankPartition, CoversEveryRealisationOnceForAwkwardRankCounts) {
  std::vector<std::size_t> all(40);
  std::iota(all.begin(), all.end(), 0);
  for (int ranks : {1, 2, 3, 7, 39, 40, 41, 64}) expect_exact_cover(all, ranks);
  // A resume: only some are pending, with gaps.
  const std::vector<std::size_t> pending{2, 3, 5, 11, 12, 13, 30, 39};
  for (int ranks : {1, 2, 3, 5, 8, 9, 100}) expect_exact_cover(pending, ranks);
  expect_exact_cover({}, 4);
}

TEST(RankPartition, GivesRanksBeyondThePendingCountNothing) {
  const std::vector<std::size_t> pending{4, 9};
  EXPECT_EQ(realisations_for_rank(pending, 0, 5), (std::vector<std::size_t>{4}));
  EXPECT_EQ(realisations_for_rank(pending, 1, 5), (std::vector<std::size_t>{9}));
  EXPECT_TRUE(realisations_for_rank(pending, 4, 5).empty());
}

TEST(RankPartition, RefusesARankOutsideTheJob) {
  EXPECT_THROW(realisations_for_rank({1}, 2, 2), ParameterError);
  EXPECT_THROW(realisations_for_rank({1}, -1, 2), ParameterError);
  EXPECT_THROW(realisations_for_rank({1}, 0, 0), ParameterError);
}

}  // namespace
}  // namespace infosched
