// `swarm launch`: the world, every robot and every depot as their own OS processes over DDS,
// on this machine; discovery proven by data; everything torn down at the end, on Ctrl-C, or
// when a child crashes.
#pragma once

#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/scenario.hpp"
#include "transport/dds/links.hpp"
#include "transport/dds/process_args.hpp"

namespace swarm::orchestrator {

// The vendors of a swarm's processes: all one, or alternating (mixed: process k, in the order
// world, robots, depots, is Fast DDS when k is even).
enum class VendorMix { kFast, kCyclone, kMixed };
const std::map<std::string, VendorMix>& vendor_mix_names();  // "fast", "cyclone", "mixed"
const char* vendor_mix_name(VendorMix m);
// The vendor of process k (0: the world, then robots, then depots) for a vendor mix.
transport::dds::Vendor vendor_of(VendorMix mix, std::size_t k);

// On loopback: kRoles, each participant announces itself only to those it has topics with
// (robots to the world and the depots; they never talk to each other), by unicast at fixed
// participant indices; kAll, everyone discovers everyone by multicast; kServer (Fast DDS only),
// at the same indices, every participant learns of the others from a Discovery Server (the world).
enum class Discovery { kRoles, kAll, kServer };
const std::map<std::string, Discovery>& discovery_names();  // "roles", "all", "server"

enum class RogueIdentity { kNone, kForeignCa, kStolenRobotKey };
inline constexpr std::uint32_t kStolenRobot =
    3;  // whose files --rogue-identity stolen-robot-key uses

struct LaunchOptions {
  VendorMix vendor = VendorMix::kCyclone;
  transport::dds::Mode mode = transport::dds::Mode::kLockstep;
  int domain = -1;            // -1: chosen from the process id
  double timeout_s = 0;       // wall-clock limit for the whole run; 0: run_timeout_s
  int ready_timeout_s = 120;  // discovery limit
  bool keep = false;          // keep the run folder (logs, configs, result)
  // Processes started per second after the world: hundreds of participants discovering each
  // other at once starve the CPU (every endpoint is announced to every participant).
  double start_rate = 25;
  // Real-time mode: from tick 0 the world runs SCHED_FIFO at this priority where it may (root,
  // CAP_SYS_NICE; 0: never), so its Senses go out on time however many bodies compete.
  int world_fifo_priority = 10;
  // Robots start this much nicer than the launcher (0-19), so that the world and the depots, each
  // serving hundreds of them, and the launcher starting them get the CPU first; at tick 0 they are
  // brought back where permitted (docs/distributed.md, "Who waits in a start").
  int robot_nice = 10;
  bool multicast_data = false;  // Cyclone-only swarms: data and endpoint discovery by multicast
  Discovery discovery = Discovery::kRoles;
  std::string run_root = "/tmp";
  std::string history_path;  // also write the merged history (events and faults) here
  // A hostile participant (swarm-rogue) of this vendor joins once the run has started.
  std::optional<transport::dds::Vendor> rogue_vendor;
  double rogue_seconds = 20;
  // What the rogue holds: no certificate (it forges on every topic); a certificate and
  // permissions from CAs of its own, which the swarm does not trust (needs `secure`); or robot-3's
  // genuine files, with which it tries what robot-3 may not (without `secure`: the same attempts,
  // unauthenticated, which the swarm then hears).
  RogueIdentity rogue_identity = RogueIdentity::kNone;
  // Hosts emulated by network namespaces (0: all on loopback). The world is on host 0, bodies
  // round-robin; DDS discovers by unicast; network faults (netem, partition, heal) act between
  // them.
  int netns_hosts = 0;
  // PortSpec::repair_period of every process (and NetworkConfig::repair_ms of Cyclone's), ms; 0:
  // 1000 on loopback (a datagram is lost only when a receive buffer overflows), 20 across
  // namespaces, where faults emulate loss (docs/distributed.md has the measured trade-off).
  int repair_ms = 0;
  // Every process logs at this level to NAME.log in the run folder (--keep keeps it); what it
  // prints on stderr (warnings, errors, a crash) goes to NAME.stderr beside it.
  transport::dds::LogLevel log_level = transport::dds::LogLevel::kInfo;
  // DDS Security (docs/security.md): the launcher makes a PKI in the run folder, and every
  // process authenticates, is granted only its role's topics, and encrypts.
  bool secure = false;
  // The live view (swarm launch --view): the world's frames (world/frame.hpp) as they come, and
  // the process table every half second. Either set: the world also writes frames.jsonl in the
  // run folder (with --keep too), for `swarm view RUN_FOLDER`.
  std::function<void(const std::string& line)> on_frame;
  std::function<void(nlohmann::json rows)> on_processes;
};

// Runs one scenario (its seed) as processes, with its fault schedule (docs/faults.md); returns
// the world's summary with launch fields added (processes, vendor_mix, discovery_s, memory,
// faults, checker, max_reroute_s, ...). Throws on failure, after teardown.
// The default wall-clock limit: discovery, then the simulated duration at the pace the mode
// cannot fall below without something being wrong (real time: the clock itself, with half as
// much again; lock-step: 2 ticks a second, the pace of ch5-small under 20% loss and 30 ms delay
// was 2.25), and a minute to end.
double run_timeout_s(const Scenario& s, const LaunchOptions& options);

nlohmann::json launch(const Scenario& s, const LaunchOptions& options);

// Set from a SIGINT/SIGTERM handler: launches stop and tear down.
void request_launch_stop();

}  // namespace swarm::orchestrator
