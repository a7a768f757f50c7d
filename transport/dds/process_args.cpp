#include "transport/dds/process_args.hpp"

#include <algorithm>
#include <charconv>
#include <map>

namespace swarm::transport::dds {
namespace {

// The words are vendor_name's and mode_name's: spelled there only.
const std::map<std::string, Vendor> kVendors{{vendor_name(Vendor::kFast), Vendor::kFast},
                                             {vendor_name(Vendor::kCyclone), Vendor::kCyclone}};
const std::map<std::string, Mode> kModes{{mode_name(Mode::kLockstep), Mode::kLockstep},
                                         {mode_name(Mode::kRealtime), Mode::kRealtime}};
const std::map<std::string, LogLevel> kLogLevels{
    {"trace", LogLevel::kTrace}, {"debug", LogLevel::kDebug}, {"info", LogLevel::kInfo},
    {"warn", LogLevel::kWarn},   {"error", LogLevel::kError}, {"off", LogLevel::kOff}};

template <class Map, class Value>
std::string name_in(const Map& names, Value v) {
  for (const auto& [name, value] : names)
    if (value == v) return name;
  return "?";
}

// The shortest text that reads back as the same double.
std::string exact(double v) {
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, v);
  return std::string(b, r.ptr);
}

bool is_body(Role r) {
  return r == Role::kRobot || r == Role::kDepot;
}

}  // namespace

const std::map<std::string, Vendor>& vendor_names() {
  return kVendors;
}

const std::map<std::string, Mode>& mode_names() {
  return kModes;
}

const char* executable_of(Role r) {
  switch (r) {
    case Role::kWorld:
      return "swarm-world";
    case Role::kRobot:
      return "swarm-agent";
    case Role::kDepot:
      return "swarm-depot";
    case Role::kRogue:
      return "swarm-rogue";
  }
  return "?";
}

CLI::Option* add_log_level_flag(CLI::App& app, LogLevel& level) {
  return add_choice(app, "--log-level", level, kLogLevels, "how much is logged (default info)")
      ->type_name("trace|debug|info|warn|error|off");
}

ProcessArgs ProcessArgs::of(Role r) {
  ProcessArgs a;
  a.role = r;
  if (r == Role::kWorld) a.ready_timeout_s = 120;
  return a;
}

void ProcessArgs::add_to(CLI::App& app) {
  add_choice(app, "--vendor", vendor, kVendors, "DDS vendor of this process (default cyclone)");
  app.add_option("--domain", domain, "DDS domain id")->check(CLI::Range(0, 232));
  add_log_level_flag(app, log_level);
  app.add_option("--log-file", log_file,
                 "also log to this file (rotated at 8 MiB; warnings and errors always go to "
                 "stderr too)");
  app.add_option("--security-dir", security_dir,
                 "DDS Security on: this process's identity CA, permissions CA, governance, "
                 "certificate, key and permissions (the file names swarm launch --secure writes)");
  if (role != Role::kWorld)
    app.add_option("--counters", counters,
                   "write this process's counters (JSON, transport/dds/process_records.hpp) here "
                   "as it leaves");
  if (role == Role::kRogue) {
    app.get_option("--domain")->required();
    app.add_option("--robots", robots, "robots in the swarm (ids to forge)");
    app.add_option("--depots", depots, "depots in the swarm (ids to forge)");
    app.add_option("--seconds", seconds, "how long to keep sending (wall clock)");
    app.add_option("--rate", rate, "rounds per second; each round sends one of every kind");
    app.add_option("--stolen-robot", stolen_robot,
                   "hold this robot's files (--security-dir) and try what its permissions do not "
                   "grant: read robot-(N+2)'s Sense, write a Sense to it, write a depot status "
                   "(-1: forge on every topic instead)")
        ->check(CLI::Range(-1, 1 << 20));
    return;
  }
  app.add_option("--scenario", scenario, "scenario file as run (written by swarm launch)")
      ->required();
  add_choice(app, "--mode", mode, kModes, "lock-step or real time (default lockstep)");
  app.add_option("--repair-ms", repair_ms,
                 "longest wait of a lost DDS sample for its repair, ms (writers heartbeat this "
                 "often; swarm launch passes 1000 on loopback, 20 across namespaces)")
      ->check(CLI::Range(1, 60000))
      ->capture_default_str();
  app.add_option("--ready-timeout", ready_timeout_s,
                 role == Role::kWorld ? "seconds to wait for every body to be discovered"
                                      : "seconds to wait for the world")
      ->capture_default_str();
  app.add_option("--live", live,
                 "rewrite this process's live record (traffic so far; a depot's pheromone "
                 "waypoints: LiveRecord, transport/dds/process_records.hpp) here twice a second, "
                 "for the live view");
  app.add_option("--dds-network", network,
                 "find this process's address and its peers' at start from this file (the "
                 "subnet and the peers' host names: swarm compose --stack writes it) instead of "
                 "the DDS configuration in the environment");
  if (is_body(role)) {
    app.add_option("--index", index,
                   role == Role::kRobot ? "robot index (robot-N)" : "depot index (depot-N)")
        ->required();
    return;
  }
  app.add_option("--result", result, "write the run's summary (JSON) here")->required();
  app.add_option("--events", events, "write the event log here, as the run goes");
  app.add_option("--clock-fd", clock_fd,
                 "write the simulated clock (ClockRecord lines, transport/dds/process_records.hpp) "
                 "to this file descriptor (the launcher's fault clock)");
  app.add_flag("--live-frames", live_frames,
               "also write the live view's frames (world/frame.hpp) to --clock-fd, at most 25 a "
               "second of wall clock");
  app.add_option("--frames", frames,
                 "write the replay's frames (world/frame.hpp) here, a few a simulated second");
  app.add_option("--realtime-priority", realtime_priority,
                 "real-time mode: from tick 0 on, run SCHED_FIFO at this priority where "
                 "permitted (0: never)");
  app.add_option("--stall-timeout", stall_timeout_s,
                 "lock-step: seconds without a live body's Command before it is declared dead");
}

std::vector<std::string> ProcessArgs::to_argv() const {
  std::vector<std::string> a{"--vendor",    vendor_name(vendor),
                             "--domain",    std::to_string(domain),
                             "--log-level", name_in(kLogLevels, log_level)};
  auto add = [&a](const char* flag, const std::string& value) {
    a.push_back(flag);
    a.push_back(value);
  };
  if (!log_file.empty()) add("--log-file", log_file);
  if (!security_dir.empty()) add("--security-dir", security_dir);
  if (role != Role::kWorld && !counters.empty()) add("--counters", counters);
  if (role == Role::kRogue) {
    add("--robots", std::to_string(robots));
    add("--depots", std::to_string(depots));
    add("--seconds", exact(seconds));
    add("--rate", exact(rate));
    add("--stolen-robot", std::to_string(stolen_robot));
    return a;
  }
  add("--scenario", scenario);
  add("--mode", mode_name(mode));
  add("--repair-ms", std::to_string(repair_ms));
  add("--ready-timeout", std::to_string(ready_timeout_s));
  if (!live.empty()) add("--live", live);
  if (!network.empty()) add("--dds-network", network);
  if (is_body(role)) {
    add("--index", std::to_string(index));
    return a;
  }
  add("--result", result);
  if (!events.empty()) add("--events", events);
  if (clock_fd >= 0) add("--clock-fd", std::to_string(clock_fd));
  if (live_frames) a.push_back("--live-frames");
  if (!frames.empty()) add("--frames", frames);
  add("--realtime-priority", std::to_string(realtime_priority));
  add("--stall-timeout", exact(stall_timeout_s));
  return a;
}

ProcessArgs ProcessArgs::parse(Role r, const std::vector<std::string>& argv) {
  ProcessArgs a = of(r);
  CLI::App app;
  a.add_to(app);
  std::vector<std::string> reversed(argv.rbegin(), argv.rend());  // CLI11 takes them backwards
  app.parse(reversed);
  return a;
}

LinkConfig link_config(const Scenario& s, Vendor vendor, int domain, Mode mode,
                       std::chrono::milliseconds repair_period) {
  LinkConfig c;
  c.vendor = vendor;
  c.domain = domain;
  c.mode = mode;
  c.repair_period = repair_period;
  c.communication_radius = s.radio().communication_radius_m();
  c.arena_half_extent = std::max(s.arena().width_m(), s.arena().height_m()) / 2;
  c.liveliness_lease =
      std::chrono::milliseconds(std::llround(1000 * s.radio().liveliness_lease_s()));
  const double hz = s.timing().tick_rate_hz();
  c.pose_period_ticks =
      static_cast<std::uint32_t>(std::max(1.0, std::round(hz)));  // 1 Hz telemetry
  // Discovery probes: the radio and Sense topics are transient local, so a probe reaches readers
  // that match later; repeats only cover losses, less often when there are many participants.
  const auto bodies = s.robots().count() + s.depots().count();
  c.probe_period = std::chrono::milliseconds(std::clamp<std::uint32_t>(15 * bodies, 300, 1000));
  return c;
}

LinkConfig link_config(const Scenario& s, const ProcessArgs& a) {
  LinkConfig c = link_config(s, a.vendor, a.domain, a.mode, std::chrono::milliseconds(a.repair_ms));
  if (!a.security_dir.empty()) c.security = security_files_in(a.security_dir);
  return c;
}

namespace {

Protection protection_of(scenario::Protection p) {
  return p == scenario::SIGN   ? Protection::kSign
         : p == scenario::NONE ? Protection::kNone
                               : Protection::kEncrypt;
}

// The swarm's topic names a scenario may set a protection for; Sense topics by prefix.
bool is_swarm_topic(const std::string& t) {
  static const std::vector<std::string> fixed{kCommandTopic,     kVisitTopic, kReplyTopic,
                                              kDepotStatusTopic, kPoseTopic,  kClockTopic,
                                              kAliveTopic};
  return std::find(fixed.begin(), fixed.end(), t) != fixed.end() ||
         (t.rfind("swarm_sense_", 0) == 0 && t.size() > 12);
}

}  // namespace

PortSpec port_spec_of(const Scenario& s, const ProcessArgs& a, const std::vector<BodyKey>& bodies) {
  const LinkConfig link = link_config(s, a);
  switch (a.role) {
    case Role::kWorld:
      return world_port_spec(link, bodies);
    case Role::kRobot:
      return body_port_spec(robot_key(a.index), link);
    case Role::kDepot:
      return body_port_spec(depot_key(a.index), link);
    case Role::kRogue:
      break;
  }
  throw std::logic_error("port_spec_of: the rogue's endpoints are its own (rogue_main.cpp)");
}

GovernanceRules governance_rules(const Scenario& s, int domain) {
  GovernanceRules g;
  g.domain = domain;
  g.data = protection_of(s.security().data_protection());
  std::vector<std::string> problems;
  for (int i = 0; i < s.security().topics_size(); ++i) {
    const auto& t = s.security().topics(i);
    const std::string field = "security.topics[" + std::to_string(i) + "].topic: ";
    const bool named_before = std::any_of(g.topics.begin(), g.topics.end(),
                                          [&](const auto& r) { return r.first == t.topic(); });
    if (!is_swarm_topic(t.topic()))
      problems.push_back(field + "'" + t.topic() + "' is not a topic of the swarm (" +
                         kCommandTopic + ", " + kVisitTopic + ", " + kReplyTopic + ", " +
                         kDepotStatusTopic + ", " + kPoseTopic + ", " + kClockTopic + ", " +
                         kAliveTopic +
                         ", swarm_sense_robot_N, swarm_sense_depot_N, swarm_sense_*)");
    else if (named_before)
      problems.push_back(field + "'" + t.topic() + "' is named twice");
    g.topics.emplace_back(t.topic(), protection_of(t.protection()));
  }
  if (!problems.empty()) throw ScenarioError(problems);
  return g;
}

}  // namespace swarm::transport::dds
