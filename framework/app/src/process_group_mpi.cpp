// The MPI implementation. Threads: workers send from the realisation pool's
// serialised hand-over and rank 0 calls MPI from its main thread only, so
// MPI_THREAD_SERIALIZED is all that is asked for.

#include <mpi.h>

#include <cstdint>
#include <cstring>
#include <string>

#include "infosched/errors.hpp"
#include "infosched/app/process_group.hpp"

namespace infosched::app {

namespace {

constexpr int kRecordTag = 1;
constexpr int kFailureTag = 2;
constexpr int kDoneTag = 3;

void check(int status, const char* what) {
  if (status != MPI_SUCCESS) throw Error(std::string("MPI: ") + what + " failed");
}

}  // namespace

ProcessGroup::ProcessGroup() {
  if (launcher_job_size() == 0) return;  // not started by a launcher: one process, no MPI
  int provided = 0;
  check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided), "MPI_Init_thread");
  started_mpi_ = true;
  if (provided < MPI_THREAD_SERIALIZED) {
    throw Error("MPI: this MPI library does not support MPI_THREAD_SERIALIZED, which a threaded rank needs");
  }
  check(MPI_Comm_rank(MPI_COMM_WORLD, &rank_), "MPI_Comm_rank");
  check(MPI_Comm_size(MPI_COMM_WORLD, &size_), "MPI_Comm_size");
}

ProcessGroup::~ProcessGroup() {
  int finalised = 0;
  MPI_Finalized(&finalised);
  if (started_mpi_ && !finalised) MPI_Finalize();
}

ProcessGroup& ProcessGroup::world() {
  static ProcessGroup group;
  return group;
}

std::vector<std::size_t> ProcessGroup::broadcast(std::vector<std::size_t> values) {
  if (!distributed()) return values;
  std::uint64_t n = values.size();
  check(MPI_Bcast(&n, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD), "MPI_Bcast");
  std::vector<std::uint64_t> wire(values.begin(), values.end());
  wire.resize(n);
  if (n > 0) check(MPI_Bcast(wire.data(), static_cast<int>(n), MPI_UINT64_T, 0, MPI_COMM_WORLD), "MPI_Bcast");
  return {wire.begin(), wire.end()};
}

void ProcessGroup::send_record(std::size_t realisation, const std::string& text) {
  // The realisation number, then the record text.
  std::string message(sizeof(std::uint64_t), '\0');
  const std::uint64_t r = realisation;
  std::memcpy(message.data(), &r, sizeof r);
  message += text;
  check(MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, kRecordTag, MPI_COMM_WORLD),
        "MPI_Send");
}

void ProcessGroup::send_failure(const std::string& message) {
  MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, kFailureTag, MPI_COMM_WORLD);
}

void ProcessGroup::send_done() {
  check(MPI_Send(nullptr, 0, MPI_CHAR, 0, kDoneTag, MPI_COMM_WORLD), "MPI_Send");
}

std::optional<ProcessGroup::Message> ProcessGroup::poll() {
  int waiting = 0;
  MPI_Status status;
  check(MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &waiting, &status), "MPI_Iprobe");
  if (!waiting) return std::nullopt;
  int count = 0;
  check(MPI_Get_count(&status, MPI_CHAR, &count), "MPI_Get_count");
  std::string buffer(static_cast<std::size_t>(count), '\0');
  check(MPI_Recv(buffer.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
        "MPI_Recv");
  Message m;
  m.from = status.MPI_SOURCE;
  if (status.MPI_TAG == kFailureTag) {
    m.kind = Message::Kind::kFailure;
    m.text = std::move(buffer);
    return m;
  }
  if (status.MPI_TAG == kDoneTag) {
    m.kind = Message::Kind::kDone;
    return m;
  }
  if (buffer.size() < sizeof(std::uint64_t)) throw Error("MPI: a record message from rank " + std::to_string(m.from) + " is truncated");
  std::uint64_t r = 0;
  std::memcpy(&r, buffer.data(), sizeof r);
  m.realisation = r;
  m.text = buffer.substr(sizeof r);
  return m;
}

void ProcessGroup::abort(int status) {
  MPI_Abort(MPI_COMM_WORLD, status);
  std::exit(status);  // not reached
}

}  // namespace infosched::app
