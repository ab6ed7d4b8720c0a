// `infosched serve CONFIG`: a live loop of the config's tracker and one of
// its policies over standard input and output, JSON Lines
// (app/live_loop.hpp, docs/serve.md). With --journal every accepted line
// is appended and flushed to disk before it is applied; --restore replays a
// journal first, so a loop killed at any point comes back to the state it
// had.

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "commands.hpp"
#include "infosched/app/live_loop.hpp"

namespace infosched::cli {

namespace {

struct ServeCommandOptions {
  std::string config;
  app::LiveLoopOptions loop;
  std::string journal;
  std::string restore;
};

// An append-only file each line of which is on disk before append returns.
class Journal {
 public:
  explicit Journal(const std::string& path) : file_(path.empty() ? nullptr : std::fopen(path.c_str(), "a")) {
    if (!path.empty() && file_ == nullptr)
      throw ParameterError("serve: cannot open the journal " + path + " to append");
  }
  ~Journal() {
    if (file_ != nullptr) std::fclose(file_);
  }
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;
  void append(std::string_view line) {
    if (file_ == nullptr) return;
    if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fputc('\n', file_) == EOF ||
        std::fflush(file_) != 0 || ::fsync(::fileno(file_)) != 0) {
      throw Error("serve: cannot write the journal");
    }
  }

 private:
  std::FILE* file_;
};

int serve(const ServeCommandOptions& o) {
  const app::LoadedExperiment experiment(o.config);
  app::LiveLoop loop(experiment, o.loop);
  if (!o.restore.empty()) {
    std::ifstream in(o.restore);
    if (!in) throw ParameterError("serve: cannot read the journal " + o.restore);
    std::size_t n = 0;
    for (std::string line; std::getline(in, line);) {
      if (line.empty()) continue;
      const std::string reply = loop.handle(line, ++n);
      if (reply.rfind("{\"type\":\"error\"", 0) == 0) {
        throw ParameterError("serve: " + o.restore + " line " + std::to_string(n) +
                             " is not a journal of this config: " + reply);
      }
    }
    std::cerr << "infosched serve: restored " << n << " line(s) from " << o.restore << "\n";
  }
  Journal journal(o.journal);
  std::cerr << "infosched serve: policy '" << loop.policy_name() << "', JSON Lines on standard input\n";
  std::size_t n = 0;
  for (std::string line; std::getline(std::cin, line);) {
    ++n;
    if (line.empty()) continue;
    const std::string reply = loop.handle(line, n, [&](std::string_view accepted) { journal.append(accepted); });
    if (!reply.empty()) std::cout << reply << '\n' << std::flush;
  }
  return 0;
}

}  // namespace

void add_serve_command(CLI::App& app, Command& selected) {
  auto* cmd = app.add_subcommand("serve", "a live loop: measurements and telemetry in, actions out (JSON Lines)");
  auto o = std::make_shared<ServeCommandOptions>();
  cmd->add_option("CONFIG", o->config, "experiment config (YAML): platforms, sensors, tracker, policies")->required();
  cmd->add_option("--policy", o->loop.policy, "the policy that decides (default: the config's first)");
  cmd->add_option("--realisation", o->loop.realisation,
                  "keys the decisions' random stream as this realisation of a run of the config (default 0)");
  cmd->add_option("--reorder-window", o->loop.reorder_window_s,
                  "seconds a measurement may arrive late; it is held until the stream is that far past it")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--journal", o->journal, "append every accepted line to this file, on disk before it is applied");
  cmd->add_option("--restore", o->restore, "replay this journal before reading standard input");
  cmd->callback([&selected, o] { selected = [o] { return serve(*o); }; });
}

}  // namespace infosched::cli
