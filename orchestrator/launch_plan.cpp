#include "orchestrator/launch_plan.hpp"

#include <spdlog/fmt/fmt.h>

#include "core/layout.hpp"
#include "core/messages.hpp"
#include "orchestrator/netns.hpp"

namespace swarm::orchestrator {
namespace {

namespace dds = transport::dds;

void check_faults(const std::vector<FaultEvent>& faults, const LaunchOptions& o) {
  std::vector<std::string> problems;
  for (const auto& f : faults) {
    if (!is_process_fault(f.action) && o.netns_hosts == 0)
      problems.push_back("--fault " + f.describe() + ": network faults need swarm launch --netns");
    else if (f.target.kind == FaultTarget::kWorld && !is_process_fault(f.action))
      problems.push_back("--fault " + f.describe() + ": name the host by a body on it, or all");
    else if (o.mode == dds::Mode::kLockstep && is_process_fault(f.action) &&
             f.action != FaultAction::kKill)
      problems.push_back("--fault " + f.describe() +
                         ": stop, cont and restart need --mode realtime (in "
                         "lock-step a body that comes back cannot catch up with the tick it "
                         "missed)");
  }
  if (!problems.empty()) throw ScenarioError(problems);
}

void check_options(const LaunchOptions& o, const dds::NetworkConfig& net, int processes) {
  if (o.repair_ms < 0 || o.repair_ms > 60000)
    throw ScenarioError({"--repair-ms: between 1 and 60000 (0: chosen by the network), got " +
                         std::to_string(o.repair_ms)});
  if (o.netns_hosts == 1 || o.netns_hosts < 0 || o.netns_hosts > 200)
    throw ScenarioError({"--netns-hosts: between 2 and 200, got " + std::to_string(o.netns_hosts)});
  if (processes > dds::max_participants(net))
    throw ScenarioError({"robots.count: " + std::to_string(processes) + " processes exceed the " +
                         std::to_string(dds::max_participants(net)) +
                         " DDS participants one domain can host on one address"});
}

// A Discovery Server is Fast DDS's own protocol: every participant must be Fast DDS, on loopback.
void check_server(const LaunchOptions& o) {
  if (o.discovery != Discovery::kServer) return;
  const auto refuse = [](const std::string& why) {
    throw ScenarioError({"--discovery server: " + why});
  };
  if (o.vendor != VendorMix::kFast)
    refuse("needs --vendor fast (Cyclone DDS does not speak Fast DDS's discovery server protocol)");
  if (o.rogue_vendor && *o.rogue_vendor != dds::Vendor::kFast) refuse("needs --rogue fast");
  if (o.netns_hosts > 0) refuse("on loopback only, not with --netns");
  if (o.secure) refuse("not with --secure (not tested with DDS Security)");
}

// Domains up to 24 keep every port below Linux's ephemeral range (32768 by default). Another
// swarm on the machine holds its domain's fixed ports: the default steps past such a domain, and
// one asked for with --domain is refused naming the port. Network namespaces have ports of their
// own.
int choose_domain(const LaunchOptions& o, const dds::NetworkConfig& net, int processes,
                  const Machine& m) {
  const int top = dds::max_domain(net);
  if (o.domain > top) throw ScenarioError({"--domain: at most " + std::to_string(top)});
  const auto taken = [&](int d) {
    return o.netns_hosts > 0 || !m.taken_port ? 0 : m.taken_port(net, d, processes);
  };
  if (o.domain >= 0) {
    if (const int port = taken(o.domain))
      throw ScenarioError({"--domain " + std::to_string(o.domain) + ": UDP port " +
                           std::to_string(port) + " on " + net.interface_address +
                           " is taken (another swarm on this domain?): choose another "
                           "or leave --domain out"});
    return o.domain;
  }
  const int first = m.pid % 24;
  for (int k = 0; k < top; ++k) {
    const int d = 1 + (first + k) % top;
    if (!taken(d)) return d;
  }
  throw ScenarioError({"no DDS domain from 1 to " + std::to_string(top) +
                       " has its ports free on " + net.interface_address});
}

// Fixed ports cannot step aside: one that another socket took at random fails its process.
std::optional<std::string> ephemeral_warning(const LaunchPlan& p, const dds::NetworkConfig& net,
                                             int processes, int low) {
  const int top = dds::discovery_port(net, p.domain, processes) + 1;
  if (top < low) return std::nullopt;
  return fmt::format(
      "domain {} uses UDP ports up to {}, inside the ephemeral range (from {}): a process whose "
      "port another socket holds will fail; domains up to {} stay below",
      p.domain, top, low,
      (low - 1 - (dds::discovery_port(net, 0, processes) + 1)) / net.domain_gain);
}

// Hosts emulated by namespaces: one configuration per host, every host a unicast peer.
std::vector<DdsConfig> host_configs(const LaunchPlan& p, const dds::NetworkConfig& net, int hosts,
                                    int processes) {
  std::vector<std::string> peers;
  for (int h = 0; h < hosts; ++h) peers.push_back(Netns::address_of(h));
  std::vector<DdsConfig> out;
  for (int h = 0; h < hosts; ++h) {
    dds::NetworkConfig cfg = net;
    cfg.interface_address = Netns::address_of(h);
    cfg.multicast = false;
    cfg.multicast_data = false;
    cfg.unicast_peers = peers;
    cfg.participants_per_host = processes / hosts + 8;
    cfg.repair_ms = p.repair_ms;  // across emulated hosts, where packets are lost
    out.push_back({p.run_dir + "/dds-h" + std::to_string(h), cfg});
  }
  return out;
}

// Role-scoped discovery. Participant indices: the world 0, depots 1..D (the hubs), robots after
// them, a rogue last. Robots announce themselves only to the hubs, the hubs to everyone: two
// participants meet when either does. Fast DDS hubs name only hubs and learn of robots from the
// robots (config.hpp).
DdsConfig scoped_config(const LaunchPlan& p, const dds::NetworkConfig& net, const ChildPlan& c,
                        int index, int depots, int processes) {
  const bool hub = c.args.role == dds::Role::kWorld || c.args.role == dds::Role::kDepot;
  dds::NetworkConfig cfg = net;
  cfg.multicast = false;
  cfg.participant_index = index;
  cfg.domain = p.domain;
  const int last = c.args.role == dds::Role::kRobot ? depots : processes;
  for (int i = 0; i <= last; ++i)
    if (i != index) cfg.peer_indices.push_back(i);
  if (hub) {
    cfg.fast_peer_indices.emplace();
    for (int i = 0; i <= depots; ++i)
      if (i != index) cfg.fast_peer_indices->push_back(i);
  } else {
    cfg.announce_s = dds::leaf_announce_s(processes);  // no hub announces to it: it repeats
  }
  return {p.run_dir + "/dds/" + c.name, cfg};
}

// What every child starts with: the run's shared settings, then its role's own.
ChildPlan child(const LaunchPlan& p, const LaunchOptions& o, dds::Role role,
                const std::string& name, std::size_t slot) {
  ChildPlan c{name, slot, dds::ProcessArgs::of(role), 0, -1};
  auto& a = c.args;
  a.vendor = role == dds::Role::kRogue ? *o.rogue_vendor : vendor_of(o.vendor, slot);
  a.mode = o.mode;
  a.scenario = p.run_dir + "/scenario.yaml";
  a.domain = p.domain;
  a.repair_ms = p.repair_ms;
  a.ready_timeout_s = role == dds::Role::kWorld ? o.ready_timeout_s : o.ready_timeout_s + 30;
  if (role != dds::Role::kWorld) a.counters = p.run_dir + "/" + name + ".counters.json";
  // The live view's records, kept for its replay too.
  if (role != dds::Role::kRogue && (o.on_frame || o.keep))
    a.live = p.run_dir + "/" + name + ".live.json";
  a.log_level = o.log_level;
  a.log_file = p.run_dir + "/" + name + ".log";
  if (o.secure) a.security_dir = p.run_dir + "/security/" + name;
  if (o.netns_hosts > 0) c.host = static_cast<int>(slot % o.netns_hosts);
  return c;
}

// The world first (it leads the process group), then depots before robots: the world and the
// depots discover everyone, so each robot that starts then adds its own few pairings to a
// settled swarm, instead of every depot meeting every robot at once when the depots come last.
void plan_children(LaunchPlan& p, const LaunchOptions& o, const Layout& layout) {
  const std::size_t robots = layout.robots.size(), depots = layout.depots.size();
  ChildPlan world = child(p, o, dds::Role::kWorld, "world", 0);
  world.args.result = p.run_dir + "/result.json";
  world.args.events = p.run_dir + "/events.log";
  world.args.clock_fd = 3;  // where the Supervisor puts the clock pipe
  world.args.live_frames = static_cast<bool>(o.on_frame);
  if (o.on_frame || o.keep) world.args.frames = p.run_dir + "/frames.jsonl";
  world.args.realtime_priority = o.world_fifo_priority;
  p.children.push_back(world);
  for (std::uint32_t j = 0; j < depots; ++j) {
    p.children.push_back(child(p, o, dds::Role::kDepot, body_name(depot_key(j)), 1 + robots + j));
    p.children.back().args.index = j;
  }
  for (std::uint32_t i = 0; i < robots; ++i) {
    p.children.push_back(child(p, o, dds::Role::kRobot, body_name(robot_key(i)), 1 + i));
    p.children.back().args.index = i;
    p.children.back().nice = o.robot_nice;
  }
  if (!o.rogue_vendor) return;
  p.rogue = child(p, o, dds::Role::kRogue, "rogue", 1 + robots + depots);
  p.rogue->args.robots = static_cast<std::uint32_t>(robots);
  p.rogue->args.depots = static_cast<std::uint32_t>(depots);
  p.rogue->args.seconds = o.rogue_seconds;
  // --secure: a rogue without any certificate, with one from another CA (write_security), or
  // with robot-3's.
  auto& a = p.rogue->args;
  a.security_dir.clear();
  if (o.rogue_identity == RogueIdentity::kForeignCa)
    a.security_dir = p.run_dir + "/security-foreign/rogue";
  if (o.rogue_identity != RogueIdentity::kStolenRobotKey) return;
  a.stolen_robot = static_cast<int>(kStolenRobot);
  if (o.secure) a.security_dir = p.run_dir + "/security/" + body_name(robot_key(kStolenRobot));
}

// Secure swarms with Fast DDS in them were seen to work up to 29 processes; at 67 a Fast DDS
// swarm took 280 s to discover and stayed saturated, at 117 it did not discover in 600 s
// (docs/security.md: Fast DDS 2.9.1's handshakes go to every matched peer; Cyclone 0.10.2
// crashes on handshake timeouts in mixed ones).
std::optional<std::string> secure_scale_warning(const LaunchOptions& o, int processes) {
  constexpr int kSeenToWork = 29;
  if (!o.secure || o.vendor == VendorMix::kCyclone || processes <= kSeenToWork) return {};
  return fmt::format(
      "--secure with Fast DDS: {} processes; secure swarms with Fast DDS in them were seen to "
      "work up to {}, and at 67 to take minutes to discover on 2 cores (docs/security.md); "
      "--vendor cyclone holds 117",
      processes, kSeenToWork);
}

// A large Fast DDS-only swarm discovers faster through a Discovery Server: said, not imposed.
std::optional<std::string> server_hint(const LaunchOptions& o, const LaunchPlan& p, int processes) {
  if (o.vendor != VendorMix::kFast || !p.scoped || o.discovery == Discovery::kServer || o.secure ||
      processes <= dds::kSlowHeartbeatParticipants)
    return {};
  return fmt::format(
      "{} Fast DDS processes: --discovery server (the world as a Fast DDS Discovery Server) "
      "discovered 200 robots in 48 s where role-scoped discovery took 139-156 s "
      "(docs/distributed.md)",
      processes);
}

// What the rogue is to hold must exist: another CA's files only beside the swarm's, robot-3's
// only where there is a robot-3 (and a victim beside it).
void check_rogue(const LaunchOptions& o, std::size_t robots) {
  if (o.rogue_identity == RogueIdentity::kNone) return;
  if (!o.rogue_vendor) throw ScenarioError({"--rogue-identity: needs --rogue VENDOR"});
  if (o.rogue_identity == RogueIdentity::kForeignCa && !o.secure)
    throw ScenarioError(
        {"--rogue-identity foreign-ca: needs --secure (without it no CA is "
         "checked)"});
  if (o.rogue_identity == RogueIdentity::kStolenRobotKey && robots <= kStolenRobot)
    throw ScenarioError({"--rogue-identity stolen-robot-key: needs robot-" +
                         std::to_string(kStolenRobot) + ", the scenario has " +
                         std::to_string(robots) + " robots"});
}

// One configuration per host, per process (scoped) or one for all; each child names its own.
void plan_configs(LaunchPlan& p, const LaunchOptions& o, const dds::NetworkConfig& net, int depots,
                  int processes) {
  if (o.netns_hosts > 0) {
    p.configs = host_configs(p, net, o.netns_hosts, processes);
    for (auto& c : p.children) c.config = static_cast<std::size_t>(c.host);
    if (p.rogue) p.rogue->config = static_cast<std::size_t>(p.rogue->host);
  } else if (p.scoped) {
    auto scope = [&](ChildPlan& c) {
      const int index = c.args.role == dds::Role::kWorld   ? 0
                        : c.args.role == dds::Role::kDepot ? 1 + static_cast<int>(c.args.index)
                        : c.args.role == dds::Role::kRobot
                            ? 1 + depots + static_cast<int>(c.args.index)
                            : processes;
      c.config = p.configs.size();
      p.configs.push_back(scoped_config(p, net, c, index, depots, processes));
      if (o.discovery == Discovery::kServer)
        p.configs.back().net.fast_server_index = 0;  // the world
    };
    for (auto& c : p.children) scope(c);
    if (p.rogue) scope(*p.rogue);
  } else {
    p.configs.push_back({p.run_dir, net});
  }
}

}  // namespace

const ChildPlan* LaunchPlan::find(const std::string& name) const {
  for (const auto& c : children)
    if (c.name == name) return &c;
  return rogue && rogue->name == name ? &*rogue : nullptr;
}

LaunchPlan plan_launch(const Scenario& s, const LaunchOptions& o, const Machine& m) {
  check(s);
  const Layout layout = make_layout(s);
  LaunchPlan p;
  p.faults = fault_schedule(s);
  check_faults(p.faults, o);
  const int depots = static_cast<int>(layout.depots.size());
  const int processes = static_cast<int>(layout.robots.size()) + depots + 1;
  dds::NetworkConfig net;
  net.participants_per_host = processes + 8;
  net.multicast_data = o.vendor == VendorMix::kCyclone && o.multicast_data;
  net.participants = processes;
  net.secure = o.secure;
  check_options(o, net, processes);
  check_rogue(o, layout.robots.size());
  dds::governance_rules(s, 0);  // the security block names only the swarm's topics
  p.run_dir = m.run_dir;
  p.domain = choose_domain(o, net, processes, m);
  p.repair_ms = o.repair_ms > 0 ? o.repair_ms : o.netns_hosts > 0 ? 20 : 1000;
  p.timeout_s = o.timeout_s > 0 ? o.timeout_s : run_timeout_s(s, o);
  p.tick_rate_hz = s.timing().tick_rate_hz();
  check_server(o);
  p.scoped = o.netns_hosts == 0 && o.discovery != Discovery::kAll && !net.multicast_data;
  p.discovery = !p.scoped ? o.netns_hosts > 0 ? "unicast, all" : "multicast, all"
                : o.discovery == Discovery::kServer ? "server"
                                                    : "roles";
  if (p.scoped)
    if (auto w = ephemeral_warning(p, net, processes, m.ephemeral_low)) p.warnings.push_back(*w);
  if (auto w = secure_scale_warning(o, processes)) p.warnings.push_back(*w);
  if (auto w = server_hint(o, p, processes)) p.warnings.push_back(*w);
  plan_children(p, o, layout);
  plan_configs(p, o, net, depots, processes);
  return p;
}

}  // namespace swarm::orchestrator
