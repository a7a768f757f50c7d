// `swarm run --view`: one run in process, its frames drawn live as it goes.
#pragma once

#include "orchestrator/engine.hpp"
#include "orchestrator/view_server.hpp"

namespace swarm::orchestrator {

// Runs `s` at `speed` times real time (0: as fast as it goes), publishing the scene and a frame
// at most every 40 ms of wall clock to `view`, and the run's summary when it ends.
RunResult run_in_view(const Scenario& s, RunOptions options, ViewServer& view, double speed);

}  // namespace swarm::orchestrator
