#pragma once
// The record of one finished realisation (every policy's evaluation), written
// atomically as records/rNNNNNN.json under a run's output directory so that an
// interrupted run can resume. Numbers round-trip exactly, so a resumed run
// aggregates to the same figures as an uninterrupted one.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "infosched/metrics/policy_evaluation.hpp"

namespace infosched {

struct RealisationRecord {
  std::string fingerprint;  // of the config and seed the record belongs to
  std::vector<PolicyEvaluation> policies;
};

std::filesystem::path record_path(const std::filesystem::path& output_dir, std::size_t realisation);

// The record as the text written to its file (one JSON object), and back:
// parse_record throws Error naming `where` if the text is not a record or
// belongs to another run. An MPI rank sends its records to rank 0 as text.
std::string record_text(const RealisationRecord& record);
RealisationRecord parse_record(const std::string& text, const std::string& fingerprint, const std::string& where);

void write_record(const std::filesystem::path& output_dir, std::size_t realisation, const RealisationRecord& record);

// The record if it exists, is whole and carries `fingerprint`; nullopt if it
// does not exist. Throws Error naming the file if it is unreadable or belongs
// to another config (so a resume never mixes runs).
std::optional<RealisationRecord> read_record(const std::filesystem::path& output_dir, std::size_t realisation,
                                             const std::string& fingerprint);

}  // namespace infosched
