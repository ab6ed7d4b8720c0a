#pragma once
// `infosched run` over the ranks of an MPI job. Rank 0 finds the realisations
// not yet recorded (all of them without --resume) and shares them out round
// robin (sim/rank_partition.hpp); every rank runs its share on its threads;
// the other ranks send each finished record to rank 0, which writes it
// (atomically, as a single-process run does). Afterwards rank 0 aggregates
// the records in realisation order exactly as a resumed run does, so every
// output is the single-process run's, for any rank and thread count.
//
// A failure ends the job: the rank that fails sends its message (naming the
// realisation) to rank 0, which prints it and aborts every rank. The records
// written so far stay, whole, for --resume; no output file is written. A rank
// that is killed ends the job through the launcher.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "infosched/metrics/policy_evaluation.hpp"
#include "infosched/app/process_group.hpp"

namespace infosched::app {

// Runs the unrecorded realisations of [0, runs) over `group`; on rank 0 it
// returns once all `runs` records are written, with how many were recorded
// before (the resumed ones). On the other ranks it returns 0 once their share
// is sent.
std::size_t run_over_ranks(ProcessGroup& group, std::size_t runs, bool resume, const std::filesystem::path& out,
                           const std::string& fingerprint, int threads,
                           const std::function<std::vector<PolicyEvaluation>(std::size_t)>& compute);

}  // namespace infosched::app
