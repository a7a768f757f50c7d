// What a launch will start, decided before anything starts: the options checked, the domain and
// its ports, every process's flags, participant index, peers and DDS configuration. Pure: what
// it needs from the machine comes in a Machine, so a test can plan any swarm.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/faults.hpp"
#include "core/scenario.hpp"
#include "orchestrator/launch.hpp"
#include "transport/dds/config.hpp"
#include "transport/dds/process_args.hpp"

namespace swarm::orchestrator {

// What plan_launch reads from the machine.
struct Machine {
  std::string run_dir;  // the run folder: every path a process is given is inside it
  int pid = 0;          // the default domain is chosen from it
  // A UDP port of `domain` that another socket holds on loopback (0: all free).
  std::function<int(const transport::dds::NetworkConfig&, int domain, int processes)> taken_port;
  int ephemeral_low = 32768;  // /proc/sys/net/ipv4/ip_local_port_range
};

// One DDS configuration, written to `dir` and named to its processes by their environment.
struct DdsConfig {
  std::string dir;
  transport::dds::NetworkConfig net;
};

struct ChildPlan {
  std::string name;  // world, depot-0, robot-3, rogue
  // Its place in the order world, robots, depots (the rogue last): it fixes the vendor in a
  // mixed swarm and the host with --netns, whatever order the processes start in.
  std::size_t slot = 0;
  transport::dds::ProcessArgs args;
  std::size_t config = 0;  // index into LaunchPlan::configs
  int host = -1;           // --netns: the host (namespace) it runs in
  int nice = 0;            // how much nicer than the launcher it starts (robot_nice)
};

struct LaunchPlan {
  std::string run_dir;
  int domain = 0;
  int repair_ms = 0;
  double timeout_s = 0;
  double tick_rate_hz = 0;
  bool scoped = false;    // Discovery::kRoles on loopback: a configuration per process
  std::string discovery;  // as the result names it: roles, unicast all, multicast all
  std::vector<DdsConfig> configs;
  std::vector<ChildPlan> children;  // in start order: the world, depots, robots
  std::optional<ChildPlan> rogue;   // started once the world's clock runs
  std::vector<FaultEvent> faults;
  std::vector<std::string> warnings;  // to log: allowed, but likely to hurt

  // The child named `name` (the rogue's too), or nullptr.
  const ChildPlan* find(const std::string& name) const;
};

// Throws ScenarioError naming every option or fault that cannot be launched.
LaunchPlan plan_launch(const Scenario& s, const LaunchOptions& o, const Machine& m);

}  // namespace swarm::orchestrator
