// `infosched serve CONFIG`: a live loop of the config's tracker and one of
// its policies over standard input and output or TCP (Boost.Asio), JSON Lines
// (app/live_loop.hpp, docs/serve.md). With --journal every accepted line
// is appended and flushed to disk before it is applied; --restore replays a
// journal first, so a loop killed at any point comes back to the state it
// had.

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <utility>

// clang-format off
// After <utility>: Boost.Asio 1.74's awaitable.hpp uses std::exchange.
#include <boost/asio.hpp>
// clang-format on

#include "commands.hpp"
#include "infosched/app/live_loop.hpp"

namespace infosched::cli {

namespace {

struct ServeCommandOptions {
  std::string config;
  app::LiveLoopOptions loop;
  std::string journal;
  std::string restore;
  std::string listen;  // HOST:PORT; empty: standard input and output
  int clients = 0;     // with listen: stop after this many connections (0: never)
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

// Each line of `in` to the loop, each reply to `out`, until `in` ends; line
// numbers count from 1 for each stream.
void serve_lines(std::istream& in, std::ostream& out, app::LiveLoop& loop, Journal& journal) {
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::string reply = loop.handle(line, n, [&](std::string_view accepted) { journal.append(accepted); });
    if (!reply.empty()) out << reply << '\n' << std::flush;
  }
}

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
  if (o.listen.empty()) {
    // Lines are read with iostreams only: no need to keep C stdio in step.
    std::ios::sync_with_stdio(false);
    std::cin.tie(nullptr);
    std::cerr << "infosched serve: policy '" << loop.policy_name() << "', JSON Lines on standard input\n";
    serve_lines(std::cin, std::cout, loop, journal);
    return 0;
  }
  namespace asio = boost::asio;
  using asio::ip::tcp;
  const auto colon = o.listen.rfind(':');
  if (colon == std::string::npos) throw ParameterError("serve: --listen takes HOST:PORT, got '" + o.listen + "'");
  boost::system::error_code bad;
  const asio::ip::address host = asio::ip::make_address(o.listen.substr(0, colon), bad);
  int port = -1;
  try {
    port = std::stoi(o.listen.substr(colon + 1));
  } catch (const std::exception&) {
  }
  if (bad || port < 0 || port > 65535) {
    throw ParameterError("serve: --listen takes HOST:PORT (an IP address and a port in [0, 65535]), got '" + o.listen +
                         "'");
  }
  asio::io_context io;
  tcp::acceptor acceptor(io, tcp::endpoint(host, static_cast<unsigned short>(port)));
  // The port as bound (an ephemeral one for port 0), for the client to read.
  std::cerr << "infosched serve: policy '" << loop.policy_name() << "', listening on " << host.to_string() << ":"
            << acceptor.local_endpoint().port() << std::endl;
  for (int served = 0; o.clients == 0 || served < o.clients; ++served) {
    tcp::iostream client;
    acceptor.accept(client.socket());
    // A reply goes out when it is written, not when Nagle's algorithm has
    // gathered enough to fill a packet.
    client.socket().set_option(tcp::no_delay(true));
    // The loop outlives the connection: a client that comes back finds it
    // where it left it.
    serve_lines(client, client, loop, journal);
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
  cmd->add_option("--listen", o->listen,
                  "HOST:PORT: take clients over TCP instead of standard input, one at a time, the loop kept between "
                  "them (port 0: any free port, printed on standard error)");
  cmd->add_option("--clients", o->clients, "with --listen: stop after this many clients have come and gone (0: never)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([&selected, o] { selected = [o] { return serve(*o); }; });
}

}  // namespace infosched::cli
