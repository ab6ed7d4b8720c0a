#include "infosched/sim/rank_partition.hpp"

#include <string>

#include "infosched/errors.hpp"

namespace infosched {

std::vector<std::size_t> realisations_for_rank(const std::vector<std::size_t>& pending, int rank, int ranks) {
  if (ranks < 1 || rank < 0 || rank >= ranks) {
    throw ParameterError("rank " + std::to_string(rank) + " of " + std::to_string(ranks) +
                         ": a rank must be in [0, ranks) and ranks >= 1");
  }
  std::vector<std::size_t> mine;
  for (std::size_t i = static_cast<std::size_t>(rank); i < pending.size(); i += static_cast<std::size_t>(ranks)) {
    mine.push_back(pending[i]);
  }
  return mine;
}

}  // namespace infosched
