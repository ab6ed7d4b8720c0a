#pragma once
// A simulated realisation as the stream `infosched serve` reads
// (docs/serve.md): a decision at 0, then each measurement the loop got
// followed by the decision it took after it; and the actions that run took,
// one line per decision in the format of serve's `actions` reply (without
// line and latency), so a stream can be checked against its run
// (`simulate --stream`; python/infosched_tools/serve_check.py).

#include <string>

#include "infosched/sim/engine.hpp"
#include "infosched/sim/scenario.hpp"

namespace infosched::app {

// JSON Lines: `decide` and `measurement` messages, with each measurement's
// platform position.
std::string serve_stream(const Scenario& scenario, const RunRecord& record);

// JSON Lines: per decision {type: actions, time_s, actions: [{platform,
// sensor, setting, velocity}]}.
std::string served_actions(const Scenario& scenario, const RunRecord& record);

}  // namespace infosched::app
