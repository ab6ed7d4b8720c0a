#pragma once
// How the realisations still to run are shared out over the processes of an
// MPI job: round robin over the pending list, so that every rank gets early
// and late realisations alike and the counts differ by at most one.

#include <cstddef>
#include <vector>

namespace infosched {

// The pending realisations rank `rank` of `ranks` runs: pending[i] for every
// i with i mod ranks == rank, in order. Over all ranks each pending
// realisation is run exactly once; a rank beyond the pending count gets none.
// Throws ParameterError unless 0 <= rank < ranks.
std::vector<std::size_t> realisations_for_rank(const std::vector<std::size_t>& pending, int rank, int ranks);

}  // namespace infosched
