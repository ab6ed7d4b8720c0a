#pragma once
// What a run's records depend on, as 16 hex digits: the config's text, the
// seed, the policies run, every plugin the config names (its name, declared
// version and the bytes of its library), the core library (its version and
// bytes) and the record format. `--resume` reuses a record only under the
// same fingerprint, so a record of another config, seed or build is never
// mixed in.

#include <cstdint>
#include <span>
#include <string>

#include "infosched/config/experiment_config.hpp"

namespace infosched {

std::string run_fingerprint(const std::string& config_text, std::uint64_t seed,
                            std::span<const std::string> policies_run, const ExperimentConfig& config);

}  // namespace infosched
