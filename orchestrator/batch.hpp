// Many runs on a few threads: results come back in input order whatever the thread count.
#pragma once

#include <functional>
#include <vector>

#include "orchestrator/engine.hpp"

namespace swarm::orchestrator {

struct BatchOptions {
  unsigned threads = 1;
  RunOptions run;             // progress is managed by the batch
  bool progress_bar = false;  // on stderr: a bar on a terminal, else a line every 30 s
};

// Runs every scenario; `on_result(index, result)` is called in index order as soon as a run and
// all runs before it are done. The first exception of any run is rethrown after the others end.
void run_batch(const std::vector<Scenario>& runs, const BatchOptions& options,
               const std::function<void(std::size_t, RunResult&)>& on_result);

// The replicates of one scenario: seeds seed, seed + 1, ..., seed + replicates - 1.
std::vector<Scenario> replicate(const Scenario& s);

}  // namespace swarm::orchestrator
