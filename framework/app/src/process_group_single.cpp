// A build without MPI: one process, and a clear refusal of a launcher's job
// of several.

#include <cstdlib>
#include <string>

#include "infosched/errors.hpp"
#include "infosched/app/process_group.hpp"

namespace infosched::app {

ProcessGroup::ProcessGroup() {
  const int job = launcher_job_size();
  if (job > 1) {
    throw ParameterError("started as one of " + std::to_string(job) +
                      " processes by an MPI launcher, but this infosched was built without MPI (configure with "
                      "Open MPI installed, INFOSCHED_WITH_MPI=ON); run it as a single process");
  }
}

ProcessGroup::~ProcessGroup() = default;

ProcessGroup& ProcessGroup::world() {
  static ProcessGroup group;
  return group;
}

std::vector<std::size_t> ProcessGroup::broadcast(std::vector<std::size_t> values) { return values; }
void ProcessGroup::send_record(std::size_t, const std::string&) {}
void ProcessGroup::send_failure(const std::string&) {}
void ProcessGroup::send_done() {}
std::optional<ProcessGroup::Message> ProcessGroup::poll() { return std::nullopt; }
void ProcessGroup::abort(int status) { std::exit(status); }

}  // namespace infosched::app
