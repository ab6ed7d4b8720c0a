#include "infosched/app/distributed_run.hpp"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>

#include "infosched/errors.hpp"
#include "infosched/io/atomic_file.hpp"
#include "infosched/io/realisation_record.hpp"
#include "infosched/sim/parallel_runner.hpp"
#include "infosched/sim/rank_partition.hpp"

namespace infosched::app {

namespace {

// Broadcast instead of the pending list when rank 0 cannot go on.
constexpr std::size_t kStop = std::numeric_limits<std::size_t>::max();

std::string message_of(std::exception_ptr error) {
  try {
    std::rethrow_exception(error);
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "unknown error";
  }
}

// Runs `mine` on `threads` threads, calling `finished(r, text)` in order.
// A failure names its realisation.
void run_share(const std::vector<std::size_t>& mine, int threads, const std::string& fingerprint,
               const std::function<std::vector<PolicyEvaluation>(std::size_t)>& compute,
               const std::function<void(std::size_t, std::string&&)>& finished) {
  run_realisations_in_order<std::string>(
      mine.size(), threads,
      [&](std::size_t i) {
        try {
          return record_text(RealisationRecord{fingerprint, compute(mine[i])});
        } catch (const std::exception& e) {
          throw Error("realisation " + std::to_string(mine[i]) + ": " + e.what());
        }
      },
      [&](std::size_t i, std::string&& text) { finished(mine[i], std::move(text)); });
}

}  // namespace

std::size_t run_over_ranks(ProcessGroup& group, std::size_t runs, bool resume, const std::filesystem::path& out,
                           const std::string& fingerprint, int threads,
                           const std::function<std::vector<PolicyEvaluation>(std::size_t)>& compute) {
  std::vector<std::size_t> pending;
  std::exception_ptr setup_error;
  if (group.rank() == 0) {
    try {
      for (std::size_t r = 0; r < runs; ++r) {
        if (!resume || !read_record(out, r, fingerprint)) pending.push_back(r);
      }
    } catch (...) {
      setup_error = std::current_exception();  // e.g. a record of another run: every rank must stop
      pending = {kStop};
    }
  }
  pending = group.broadcast(std::move(pending));
  if (setup_error) std::rethrow_exception(setup_error);
  if (pending.size() == 1 && pending[0] == kStop) return 0;  // rank 0 reports why
  const std::vector<std::size_t> mine = realisations_for_rank(pending, group.rank(), group.size());

  if (group.rank() != 0) {
    try {
      run_share(mine, threads, fingerprint, compute,
                [&](std::size_t r, std::string&& text) { group.send_record(r, text); });
      group.send_done();
    } catch (const std::exception& e) {
      group.send_failure("rank " + std::to_string(group.rank()) + ": " + e.what());
    }
    return 0;
  }

  // Rank 0: its own share on a thread of its own, while this thread writes
  // what the others send.
  std::atomic<std::size_t> own_done{0};
  std::atomic<bool> own_finished{false};
  std::exception_ptr own_error;
  // Held while a record is written: a failure takes it before the abort, so
  // the job never dies between a record's temporary file and its rename.
  std::mutex writing;
  std::thread own([&] {
    try {
      run_share(mine, threads, fingerprint, compute, [&](std::size_t r, std::string&& text) {
        const std::lock_guard<std::mutex> lock(writing);
        write_file_atomically(record_path(out, r), text);
        ++own_done;
      });
    } catch (...) {
      own_error = std::current_exception();
    }
    own_finished = true;
  });
  // Until every other rank says its share is done (not until a count of
  // records arrives: a share that came up short must not leave rank 0 waiting).
  int ranks_done = 1;
  std::size_t received = 0, reported = 0;
  const auto start = std::chrono::steady_clock::now();
  const auto fail = [&](const std::string& message) {
    std::fprintf(stderr, "infosched: failure: %s; the job stops (records written so far are kept for --resume)\n",
                 message.c_str());
    std::fflush(stderr);
    const std::lock_guard<std::mutex> lock(writing);  // never released: the abort ends the process
    group.abort(1);
  };
  while (ranks_done < group.size() || !own_finished) {
    if (own_finished && own_error) fail("rank 0: " + message_of(own_error));
    std::optional<ProcessGroup::Message> m;
    try {
      m = group.poll();
      if (m && m->kind == ProcessGroup::Message::Kind::kDone) ++ranks_done;
      if (m && m->kind == ProcessGroup::Message::Kind::kRecord) {
        if (m->realisation >= runs) throw Error("rank " + std::to_string(m->from) + " sent realisation " +
                                                std::to_string(m->realisation) + " of a run of " + std::to_string(runs));
        // Checked whole before it is written: a resume must find only records.
        parse_record(m->text, fingerprint,
                     "realisation " + std::to_string(m->realisation) + " from rank " + std::to_string(m->from));
        write_file_atomically(record_path(out, m->realisation), m->text);
        ++received;
      }
    } catch (const std::exception& e) {
      fail(std::string("rank 0: ") + e.what());
    }
    if (m && m->kind == ProcessGroup::Message::Kind::kFailure) fail(m->text);
    const std::size_t done = received + own_done;
    if (done * 10 / std::max<std::size_t>(1, pending.size()) != reported * 10 / std::max<std::size_t>(1, pending.size())) {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::fprintf(stderr, "%zu/%zu realisations done on %d ranks (%.1f s)\n", done, pending.size(), group.size(),
                   elapsed);
      reported = done;
    }
    if (!m) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  own.join();
  if (own_error) fail("rank 0: " + message_of(own_error));
  return runs - pending.size();
}

}  // namespace infosched::app
