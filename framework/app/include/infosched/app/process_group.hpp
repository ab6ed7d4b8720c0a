#pragma once
// The processes a run is spread over: this process alone, or the ranks of an
// MPI job when an MPI launcher (mpirun, srun) started it and the program was
// built with MPI (INFOSCHED_WITH_MPI). Only `run` distributes work; the rest
// of the program never needs to know.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace infosched::app {

class ProcessGroup {
 public:
  // The group of this process. MPI starts on the first call when a launcher
  // started the process (and stops at exit). A launcher's job of several
  // processes with a program built without MPI is refused (ParameterError, exit status 2):
  // every process would run every realisation into the same files.
  static ProcessGroup& world();

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool distributed() const { return size_ > 1; }

  // Rank 0's `values` on every rank (collective).
  std::vector<std::size_t> broadcast(std::vector<std::size_t> values);

  // To rank 0: a finished realisation's record text, a failure that ends
  // the run, or that this rank's share is done.
  void send_record(std::size_t realisation, const std::string& text);
  void send_failure(const std::string& message);
  void send_done();

  // On rank 0: the next message another rank sent, if one is waiting.
  struct Message {
    enum class Kind { kRecord, kFailure, kDone } kind = Kind::kRecord;
    int from = 0;
    std::size_t realisation = 0;  // of a record
    std::string text;             // the record, or the failure's message
  };
  std::optional<Message> poll();

  // Ends every process of the job with `status` (no rank is left waiting).
  [[noreturn]] void abort(int status);

  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

 private:
  ProcessGroup();
  int rank_ = 0;
  int size_ = 1;
  bool started_mpi_ = false;
};

// The rank count a launcher announced in the environment (Open MPI,
// PMI/Slurm), or 0 if none did.
int launcher_job_size();

}  // namespace infosched::app
