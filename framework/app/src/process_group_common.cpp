#include <cstdlib>
#include <string>

#include "infosched/app/process_group.hpp"

namespace infosched::app {

int launcher_job_size() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "SLURM_STEP_NUM_TASKS"}) {
    if (const char* value = std::getenv(name)) {
      char* end = nullptr;
      const long n = std::strtol(value, &end, 10);
      if (end != value && n > 0) return static_cast<int>(n);
    }
  }
  // PMIx launchers that do not export a size still mark their processes.
  return std::getenv("PMIX_RANK") != nullptr ? 1 : 0;
}

}  // namespace infosched::app
