// `swarm compose`: a docker-compose.yml for a scenario (one service per robot, depot and the
// world, a vendor per service, unicast discovery between fixed addresses on one bridge).
#pragma once

#include <string>

#include "core/scenario.hpp"
#include "orchestrator/launch.hpp"

namespace swarm::orchestrator {

struct ComposeOptions {
  VendorMix vendor = VendorMix::kCyclone;
  transport::dds::Mode mode = transport::dds::Mode::kRealtime;
  // compose: a /24, world .10, depots .20+, robots .100+; a stack: the overlay's, any size.
  std::string subnet = "172.28.0.0/24";
  std::string image = "swarm-emulator:latest";
  int domain = 0;
  int ready_timeout_s =
      90;  // must cover the time `docker-compose up` takes to start every container
  // DDS Security: a PKI in `dir`/security/; each container mounts its own folder of it only.
  bool secure = false;
  // A Docker Swarm stack (stack.yml) instead: an overlay network, one service per body placed by
  // the swarm's scheduler, discovery by host name (--dds-network), the world on the manager.
  bool stack = false;
  std::string hub_constraint;  // stack: a placement constraint for the world and the depots
};
inline constexpr const char* kStackSubnet = "10.213.0.0/16";  // a stack's default overlay

// Writes `dir`/docker-compose.yml and `dir`/run/ (scenario.yaml, dds/<service>/ configs; the
// world's result.json and events.log appear there), and with `secure` `dir`/security/<service>/
// (mounted read-only at /run/security in that service's container alone). Returns the compose
// file's path.
// With `stack`, writes `dir`/stack.yml and `dir`/run/ (scenario.yaml, network.json; the world's
// result.json and events.log appear there) instead.
// Throws ScenarioError for options or sizes that cannot work.
std::string write_compose(const Scenario& s, const ComposeOptions& o, const std::string& dir);

}  // namespace swarm::orchestrator
