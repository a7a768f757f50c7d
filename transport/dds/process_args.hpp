// What a world, robot, depot or rogue process is started with: the one place its command-line
// flags are spelled. The mains parse it (add_to), the launcher, compose and netns write it
// (to_argv); parse(to_argv(a)) == a for every role.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/scenario.hpp"
#include "transport/dds/links.hpp"
#include "transport/dds/port.hpp"

namespace swarm::transport::dds {

enum class Role : std::uint8_t { kWorld, kRobot, kDepot, kRogue };
// swarm-world, swarm-agent, swarm-depot, swarm-rogue: the executable of a role.
const char* executable_of(Role r);

enum class LogLevel { kTrace, kDebug, kInfo, kWarn, kError, kOff };
// The names of vendors and modes on every command line.
const std::map<std::string, Vendor>& vendor_names();  // "fast", "cyclone"
const std::map<std::string, Mode>& mode_names();      // "lockstep", "realtime"
// A flag that takes one of `names` (its type shown as "a|b|c" in --help).
template <class T>
CLI::Option* add_choice(CLI::App& app, const std::string& flag, T& value,
                        const std::map<std::string, T>& names, const std::string& help) {
  std::string type;
  for (const auto& [name, v] : names) type += (type.empty() ? "" : "|") + name;
  // The word becomes the enum's number, which CLI11 then reads; anything else is refused by name.
  auto to_number = [names, type](std::string& s) -> std::string {
    const auto it = names.find(s);
    if (it == names.end()) return "'" + s + "' is not one of " + type;
    s = std::to_string(static_cast<int>(it->second));
    return "";
  };
  return app.add_option(flag, value, help)
      ->transform(CLI::Validator(to_number, ""))
      ->type_name(type);
}

// --log-level, as every process and every `swarm` subcommand takes it.
CLI::Option* add_log_level_flag(CLI::App& app, LogLevel& level);

struct ProcessArgs {
  Role role = Role::kRobot;
  // Every role but the rogue.
  std::string scenario;  // the scenario file as run (written by the launcher)
  Vendor vendor = Vendor::kCyclone;
  Mode mode = Mode::kLockstep;
  int domain = 0;
  int repair_ms = 100;       // PortSpec::repair_period; the launcher picks it for its network
  int ready_timeout_s = 60;  // discovery limit (the world's counts every body; 120 by default)
  LogLevel log_level = LogLevel::kInfo;
  std::string log_file;      // "": stderr only
  std::string security_dir;  // DDS Security: the folder of security_files_in ("": off)
  // Robots, depots and the rogue: write a BodyCounters record here as it leaves ("": none).
  std::string counters;
  // Robots, depots and the world: rewrite a LiveRecord here twice a second ("": none).
  std::string live;
  // Robots, depots and the world: a NamedNetwork file (named_network.hpp) to find this process's
  // address and its peers' at start, instead of the DDS configuration in the environment.
  std::string network;
  // Robots and depots.
  std::uint32_t index = 0;  // robot-N, depot-N
  // The world.
  std::string result;           // its summary (JSON)
  std::string events;           // the event log, as the run goes ("": none)
  int clock_fd = -1;            // ClockRecord lines to the launcher on this descriptor
  bool live_frames = false;     // and the live view's frames (world/frame.hpp), a few a second
  std::string frames;           // the replay's frames, every frame period ("": none)
  int realtime_priority = 0;    // real time: SCHED_FIFO from tick 0 where permitted (0: never)
  double stall_timeout_s = 20;  // lock-step: a body silent this long is declared dead
  // The rogue.
  std::uint32_t robots = 1, depots = 1;  // ids it forges
  double seconds = 10;                   // how long it sends (wall clock)
  double rate = 200;                     // rounds per second
  // The robot whose files (--security-dir) it holds: it then tries what that robot's permissions
  // do not grant instead of forging (-1: it forges on every topic).
  int stolen_robot = -1;

  // The defaults of a role (the world waits 120 s for discovery, the bodies 60).
  static ProcessArgs of(Role r);
  // Declares this role's flags on `app`, bound to this object's fields.
  void add_to(CLI::App& app);
  // The flags that start this process (not the executable), defaults included.
  std::vector<std::string> to_argv() const;
  // For tests and tools: `argv` (without the executable) parsed as add_to would; throws
  // CLI::ParseError.
  static ProcessArgs parse(Role r, const std::vector<std::string>& argv);

  bool operator==(const ProcessArgs&) const = default;
};

// A link's settings from the scenario and the process's flags (or the launcher's plan of them).
LinkConfig link_config(const Scenario& s, Vendor vendor, int domain, Mode mode,
                       std::chrono::milliseconds repair_period);
LinkConfig link_config(const Scenario& s, const ProcessArgs& a);

// The endpoints a process of `a` creates (what its DDS Security permissions must grant);
// `bodies` are the world's, robots then depots.
PortSpec port_spec_of(const Scenario& s, const ProcessArgs& a, const std::vector<BodyKey>& bodies);

// The governance of a secure swarm in `domain` from the scenario's `security` block; throws
// ScenarioError naming a topic that is not the swarm's, or one named twice.
GovernanceRules governance_rules(const Scenario& s, int domain);

}  // namespace swarm::transport::dds
