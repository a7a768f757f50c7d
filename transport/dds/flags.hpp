// Command-line flags the process mains (swarm-world, swarm-agent, swarm-depot) share.
#pragma once

#include <CLI/CLI.hpp>

namespace swarm::transport::dds {

// --repair-ms: PortSpec::repair_period. swarm launch chooses it for the network it builds.
inline void add_repair_flag(CLI::App& app, int& repair_ms) {
  app.add_option("--repair-ms", repair_ms,
                 "longest wait of a lost DDS sample for its repair, ms (Fast DDS heartbeat period; swarm launch "
                 "passes 1000 on loopback, 100 across namespaces)")
      ->check(CLI::Range(1, 60000))
      ->capture_default_str();
}

}  // namespace swarm::transport::dds
