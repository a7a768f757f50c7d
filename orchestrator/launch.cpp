// Process lifecycle of a distributed run: one process group, parent-death signals, reaping,
// memory sampling, and a teardown that leaves no process and no /dev/shm file behind.
#include "orchestrator/launch.hpp"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <spdlog/spdlog.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <thread>

#include "core/faults.hpp"
#include "core/layout.hpp"
#include "core/messages.hpp"
#include "orchestrator/checker.hpp"
#include "orchestrator/netns.hpp"
#include "orchestrator/shm.hpp"
#include "transport/dds/config.hpp"
#include "transport/dds/node_exit.hpp"
#include "transport/dds/process_args.hpp"
#include "transport/dds/process_records.hpp"

namespace swarm::orchestrator {
namespace fs = std::filesystem;
namespace {

using SteadyClock = std::chrono::steady_clock;

std::atomic<bool> g_stop{false};

struct Child {
  std::string name;  // world, robot-3, depot-1
  std::string vendor;
  pid_t pid = -1;
  bool running = false;
  int status = 0;  // from waitpid
  double max_rss_mib = 0;
  std::vector<std::string> argv;  // to restart it
  bool faulted = false;           // killed by the fault schedule: its death is no crash
  bool stopped = false;           // SIGSTOPped by the fault schedule
  int restarts = 0;
  int host = -1;                 // --netns: the host (namespace) it runs in
  std::vector<std::string> env;  // NAME=VALUE: its DDS configuration
};

std::string self_dir() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) throw std::runtime_error("cannot find this executable's folder");
  buf[n] = '\0';
  return fs::path(buf).parent_path().string();
}

double rss_mib(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string key;
  while (in >> key) {
    if (key == "VmRSS:") {
      double kib = 0;
      in >> kib;
      return kib / 1024.0;
    }
    std::string rest;
    std::getline(in, rest);
  }
  return 0;
}

// Domains up to 24 keep every port below Linux's ephemeral range (32768 by default). Another swarm
// on the machine holds its domain's fixed ports: the default steps past such a domain, and one
// asked for with --domain is refused naming the port. Network namespaces have ports of their own.
int choose_domain(const LaunchOptions& o, const transport::dds::NetworkConfig& net, int processes) {
  const int top = transport::dds::max_domain(net);
  if (o.domain > top) throw ScenarioError({"--domain: at most " + std::to_string(top)});
  const auto taken = [&](int d) {
    return o.netns_hosts > 0 ? 0 : transport::dds::taken_port(net, d, processes);
  };
  if (o.domain >= 0) {
    if (const int port = taken(o.domain))
      throw ScenarioError({"--domain " + std::to_string(o.domain) + ": UDP port " +
                           std::to_string(port) + " on " + net.interface_address +
                           " is taken (another swarm on this domain?): choose another "
                           "or leave --domain out"});
    return o.domain;
  }
  const int first = static_cast<int>(getpid() % 24);
  for (int k = 0; k < top; ++k) {
    const int d = 1 + (first + k) % top;
    if (!taken(d)) return d;
  }
  throw ScenarioError({"no DDS domain from 1 to " + std::to_string(top) +
                       " has its ports free on " + net.interface_address});
}

// SIGKILL, SIGTERM, SIGINT and SIGHUP are what kill(1), docker kill and chaos tools send: a death
// the run survives (a body that caught TERM or INT left in order with NodeExit::kStopped). Any
// other end (a crash signal, another exit status) is a failure of the program.
bool killed_from_outside(int status) {
  if (WIFEXITED(status))
    return WEXITSTATUS(status) == static_cast<int>(transport::dds::NodeExit::kStopped);
  if (!WIFSIGNALED(status)) return false;
  const int sig = WTERMSIG(status);
  return sig == SIGKILL || sig == SIGTERM || sig == SIGINT || sig == SIGHUP;
}

// What is known of a run whose world was killed before it wrote its result: the scenario, the
// last simulated second it reported; the history and its check are added as for a whole run.
nlohmann::json partial_result(const Scenario& s, std::uint32_t ticks, double hz) {
  return {{"scenario", s.name()},
          {"algorithm", algorithm_name(s.algorithm())},
          {"distribution", distribution_name(s.resources().distribution())},
          {"seed", s.seed()},
          {"ticks", ticks},
          {"sim_seconds", ticks / hz},
          {"stopped", true}};
}

std::string shortest_seconds(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", s);
  return b;
}

// The last `n` non-empty lines of a file (none if it cannot be read).
std::vector<std::string> last_lines(const std::string& path, std::size_t n) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  if (lines.size() > n) lines.erase(lines.begin(), lines.end() - static_cast<std::ptrdiff_t>(n));
  return lines;
}

std::string describe(int status) {
  if (WIFEXITED(status)) return "exit " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("signal ") + strsignal(WTERMSIG(status));
  return "status " + std::to_string(status);
}

// fork + exec into the launch's process group, dying with the launcher (no orphans even if the
// launcher is killed), output to a log file in the run folder.
// `ns_fd` >= 0: the child joins that network namespace; `env`: NAME=VALUE set in the child.
pid_t spawn(const std::vector<std::string>& argv, pid_t group, const std::string& log,
            int clock_fd = -1, int ns_fd = -1, const std::vector<std::string>& env = {}) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) {
    setpgid(0, group);
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);  // the launcher died before we could arm the signal
    signal(SIGINT, SIG_IGN);  // Ctrl-C is the launcher's to handle: it tears down in order
    FILE* f = std::freopen(log.c_str(), "a", stdout);
    if (f != nullptr) dup2(fileno(stdout), fileno(stderr));
    if (clock_fd >= 0) dup2(clock_fd, 3);  // the world's clock pipe (dup2 clears close-on-exec)
    if (ns_fd >= 0 && setns(ns_fd, CLONE_NEWNET) != 0) _exit(126);
    for (const auto& e : env) putenv(const_cast<char*>(e.c_str()));
    execv(args[0], args.data());
    _exit(127);
  }
  setpgid(pid, group == 0 ? pid : group);  // both sides, so there is no race
  return pid;
}

}  // namespace

void request_launch_stop() {
  g_stop.store(true);
}

const std::map<std::string, VendorMix>& vendor_mix_names() {
  static const std::map<std::string, VendorMix> names{
      {"fast", VendorMix::kFast}, {"cyclone", VendorMix::kCyclone}, {"mixed", VendorMix::kMixed}};
  return names;
}

const char* vendor_mix_name(VendorMix m) {
  for (const auto& [name, mix] : vendor_mix_names())
    if (mix == m) return name.c_str();
  return "?";
}

const std::map<std::string, Discovery>& discovery_names() {
  static const std::map<std::string, Discovery> names{{"roles", Discovery::kRoles},
                                                      {"all", Discovery::kAll}};
  return names;
}

transport::dds::Vendor vendor_of(VendorMix mix, std::size_t k) {
  using transport::dds::Vendor;
  if (mix == VendorMix::kMixed) return k % 2 == 0 ? Vendor::kFast : Vendor::kCyclone;
  return mix == VendorMix::kFast ? Vendor::kFast : Vendor::kCyclone;
}

double run_timeout_s(const Scenario& s, const LaunchOptions& o) {
  const double sim_s = s.stop().duration_s();
  const double run_s = o.mode == transport::dds::Mode::kRealtime
                           ? 1.5 * sim_s
                           : sim_s * s.timing().tick_rate_hz() / 2.0;
  return o.ready_timeout_s + run_s + 60;
}

nlohmann::json launch(const Scenario& scenario, const LaunchOptions& o) {
  check(scenario);
  const Layout layout = make_layout(scenario);
  const std::vector<FaultEvent> faults = fault_schedule(scenario);
  {
    std::vector<std::string> problems;
    for (const auto& f : faults) {
      if (!is_process_fault(f.action) && o.netns_hosts == 0)
        problems.push_back("--fault " + f.describe() +
                           ": network faults need swarm launch --netns");
      else if (f.target.kind == FaultTarget::kWorld && !is_process_fault(f.action))
        problems.push_back("--fault " + f.describe() + ": name the host by a body on it, or all");
      else if (o.mode == transport::dds::Mode::kLockstep && is_process_fault(f.action) &&
               f.action != FaultAction::kKill)
        problems.push_back(
            "--fault " + f.describe() +
            ": stop, cont and restart need --mode realtime (in "
            "lock-step a body that comes back cannot catch up with the tick it missed)");
    }
    if (!problems.empty()) throw ScenarioError(problems);
  }
  const double hz = scenario.timing().tick_rate_hz();
  const std::string bin = self_dir();
  transport::dds::NetworkConfig net;
  net.participants_per_host = static_cast<int>(layout.robots.size() + layout.depots.size() + 8);
  net.multicast_data = o.vendor == VendorMix::kCyclone && o.multicast_data;
  const int processes = static_cast<int>(layout.robots.size() + layout.depots.size() + 1);
  net.participants = processes;
  if (o.repair_ms < 0 || o.repair_ms > 60000)
    throw ScenarioError({"--repair-ms: between 1 and 60000 (0: chosen by the network), got " +
                         std::to_string(o.repair_ms)});
  if (o.netns_hosts == 1 || o.netns_hosts < 0 || o.netns_hosts > 200)
    throw ScenarioError({"--netns-hosts: between 2 and 200, got " + std::to_string(o.netns_hosts)});
  if (processes > transport::dds::max_participants(net))
    throw ScenarioError({"robots.count: " + std::to_string(processes) + " processes exceed the " +
                         std::to_string(transport::dds::max_participants(net)) +
                         " DDS participants one domain can host on one address"});
  const int domain = choose_domain(o, net, processes);
  const int repair_ms = o.repair_ms > 0 ? o.repair_ms : o.netns_hosts > 0 ? 20 : 1000;
  const double timeout_s = o.timeout_s > 0 ? o.timeout_s : run_timeout_s(scenario, o);

  std::string tmpl = o.run_root + "/swarm-launch-XXXXXX";
  if (mkdtemp(tmpl.data()) == nullptr)
    throw std::runtime_error("cannot create a run folder in " + o.run_root);
  const std::string dir = tmpl;
  {
    std::ofstream out(dir + "/scenario.yaml");
    out << to_yaml(scenario);
  }
  // Role-scoped discovery: one configuration per process (its participant index and its peers).
  const bool scoped = o.netns_hosts == 0 && o.discovery == Discovery::kRoles && !net.multicast_data;
  std::map<std::string, std::vector<std::string>> scoped_env;
  if (scoped) {
    // Fixed ports cannot step aside: one that another socket took at random fails its process.
    const int top = transport::dds::discovery_port(net, domain, processes) + 1;
    int low = 32768, high = 60999;
    std::ifstream("/proc/sys/net/ipv4/ip_local_port_range") >> low >> high;
    if (top >= low)
      spdlog::warn(
          "domain {} uses UDP ports up to {}, inside the ephemeral range ({}-{}): a process "
          "whose port another socket holds will fail; domains up to {} stay below",
          domain, top, low, high,
          (low - 1 - (transport::dds::discovery_port(net, 0, processes) + 1)) / net.domain_gain);
  }
  // Hosts: loopback, or network namespaces each with its own address and DDS configuration.
  std::unique_ptr<Netns> hosts;
  std::vector<std::vector<std::string>> host_env;
  auto host_of = [&](std::size_t k) {
    return o.netns_hosts > 0 ? static_cast<int>(k % o.netns_hosts) : -1;
  };
  if (o.netns_hosts > 0) {
    try {
      hosts = std::make_unique<Netns>(
          o.netns_hosts, std::to_string(getpid()) + "x" + std::to_string(domain), scenario.seed());
    } catch (...) {
      fs::remove_all(dir);
      throw;
    }
    std::vector<std::string> peers;
    for (int h = 0; h < o.netns_hosts; ++h) peers.push_back(hosts->address(h));
    for (int h = 0; h < o.netns_hosts; ++h) {
      transport::dds::NetworkConfig cfg = net;
      cfg.interface_address = hosts->address(h);
      cfg.multicast = false;
      cfg.multicast_data = false;
      cfg.unicast_peers = peers;
      cfg.participants_per_host = processes / o.netns_hosts + 8;
      cfg.repair_ms = repair_ms;  // across emulated hosts, where packets are lost
      const std::string sub = dir + "/dds-h" + std::to_string(h);
      fs::create_directories(sub);
      host_env.push_back(transport::dds::config_env(transport::dds::write_config_files(sub, cfg)));
    }
  } else if (scoped) {
    // Participant indices: the world 0, depots 1..D (the hubs), robots after them, a rogue last.
    // Robots announce themselves only to the hubs, the hubs to everyone: two participants meet when
    // either does. Fast DDS hubs name only hubs and learn of robots from the robots (config.hpp).
    enum class Role { kHub, kRobot, kRogue };
    const int depots = static_cast<int>(layout.depots.size());
    auto write = [&](const std::string& name, int index, Role role) {
      transport::dds::NetworkConfig cfg = net;
      cfg.multicast = false;
      cfg.participant_index = index;
      cfg.domain = domain;
      for (int i = 0; i <= (role == Role::kRobot ? depots : processes); ++i)
        if (i != index) cfg.peer_indices.push_back(i);
      if (role == Role::kHub) {
        cfg.fast_peer_indices.emplace();
        for (int i = 0; i <= depots; ++i)
          if (i != index) cfg.fast_peer_indices->push_back(i);
      }
      const std::string sub = dir + "/dds/" + name;
      fs::create_directories(sub);
      scoped_env[name] = transport::dds::config_env(transport::dds::write_config_files(sub, cfg));
    };
    write("world", 0, Role::kHub);
    for (int j = 0; j < depots; ++j) write(body_name(depot_key(j)), 1 + j, Role::kHub);
    for (std::size_t i = 0; i < layout.robots.size(); ++i)
      write(body_name(robot_key(static_cast<std::uint32_t>(i))), 1 + depots + static_cast<int>(i),
            Role::kRobot);
    write("rogue", processes, Role::kRogue);
  } else {
    transport::dds::export_config(transport::dds::write_config_files(dir, net));
  }
  shm::Ledger shm_ledger;  // what is in /dev/shm now is not the swarm's

  std::vector<Child> children;
  // The world tells its simulated clock on a pipe: faults are scheduled in simulated seconds.
  int clock_pipe[2] = {-1, -1};
  if (pipe2(clock_pipe, O_CLOEXEC) != 0) throw std::runtime_error("cannot create the clock pipe");
  transport::dds::ClockReader clock(clock_pipe[0]);
  fcntl(clock.fd(), F_SETFL, fcntl(clock.fd(), F_GETFL) | O_NONBLOCK);
  // What a child starts with: the run's shared settings, then its role's own.
  namespace dds = transport::dds;
  auto process_args = [&](dds::Role role, const std::string& name, std::size_t slot) {
    auto a = dds::ProcessArgs::of(role);
    a.vendor = role == dds::Role::kRogue ? *o.rogue_vendor : vendor_of(o.vendor, slot);
    a.mode = o.mode;
    a.scenario = dir + "/scenario.yaml";
    a.domain = domain;
    a.repair_ms = repair_ms;
    a.ready_timeout_s = role == dds::Role::kWorld ? o.ready_timeout_s : o.ready_timeout_s + 30;
    if (role != dds::Role::kWorld) a.counters = dir + "/" + name + ".counters.json";
    a.log_level = o.log_level;
    a.log_file = dir + "/" + name + ".log";
    return a;
  };
  // `slot`: the process's place in the order world, robots, depots, which fixes its vendor in a
  // mixed swarm and its host with --netns, whatever order the processes start in.
  auto start = [&](const dds::ProcessArgs& a, const std::string& name, std::size_t slot,
                   pid_t group) {
    std::vector<std::string> argv{bin + "/" + dds::executable_of(a.role)};
    for (auto& x : a.to_argv()) argv.push_back(x);
    Child c;
    c.name = name;
    c.vendor = dds::vendor_name(a.vendor);
    c.running = true;
    c.argv = argv;
    const int h = host_of(slot);
    c.host = h;
    c.env = h >= 0 ? host_env[h] : scoped ? scoped_env.at(name) : std::vector<std::string>{};
    c.pid = spawn(argv, group, dir + "/" + name + ".stderr", name == "world" ? clock_pipe[1] : -1,
                  h >= 0 ? hosts->fd(h) : -1, c.env);
    children.push_back(c);
    return c.pid;
  };
  auto child = [&](const std::string& name) -> Child* {
    for (auto& c : children)
      if (c.name == name) return &c;
    return nullptr;
  };

  const auto t0 = SteadyClock::now();
  std::string failure;
  std::string world_death;  // the world was killed: the run ends with what the history holds
  nlohmann::json result;
  pid_t group = 0;
  try {
    auto world = process_args(dds::Role::kWorld, "world", 0);
    world.result = dir + "/result.json";
    world.events = dir + "/events.log";
    world.clock_fd = 3;  // spawn() puts the clock pipe there
    world.realtime_priority = o.world_fifo_priority;
    group = start(world, "world", 0, 0);
    close(clock_pipe[1]);
    clock_pipe[1] = -1;
    const auto gap = std::chrono::duration<double>(1.0 / std::max(1.0, o.start_rate));
    auto pace = [&, next = SteadyClock::now()]() mutable {
      next += std::chrono::duration_cast<SteadyClock::duration>(gap);
      std::this_thread::sleep_until(next);
    };
    // Depots before robots: the world and the depots discover everyone, so each robot that starts
    // then adds its own few pairings to a settled swarm, instead of every depot meeting every robot
    // at once when the depots come last.
    for (std::uint32_t j = 0; j < layout.depots.size(); ++j, pace()) {
      const std::string name = body_name(depot_key(j));
      auto depot = process_args(dds::Role::kDepot, name, 1 + layout.robots.size() + j);
      depot.index = j;
      start(depot, name, 1 + layout.robots.size() + j, group);
    }
    for (std::uint32_t i = 0; i < layout.robots.size(); ++i, pace()) {
      const std::string name = body_name(robot_key(i));
      auto robot = process_args(dds::Role::kRobot, name, 1 + i);
      robot.index = i;
      start(robot, name, 1 + i, group);
    }
  } catch (const std::exception& e) {
    failure = e.what();
  }
  if (clock_pipe[1] >= 0) close(clock_pipe[1]);

  // The fault schedule, in simulated time. While the world itself is stopped its clock is
  // frozen: the schedule goes on at the nominal rate from where it stopped.
  struct Applied {
    FaultEvent fault;
    std::string target;  // robot-carrying resolved
    std::uint32_t tick = 0;
    double wall_s = 0;
    pid_t pid = -1;
    std::string note;
  };
  std::vector<Applied> applied;
  std::size_t next_fault = 0;
  std::optional<std::pair<std::uint32_t, SteadyClock::time_point>> world_stopped;
  auto sim_tick = [&]() -> double {
    if (world_stopped)
      return world_stopped->first +
             hz * std::chrono::duration<double>(SteadyClock::now() - world_stopped->second).count();
    return clock.latest().tick;
  };
  auto apply_fault = [&](const FaultEvent& f) -> bool {  // false: not yet (no robot carries)
    std::string name = f.target.name();
    if (f.target.kind == FaultTarget::kRobot && f.target.index == FaultTarget::kCarrying) {
      const auto carrier = resolve_carrying(clock.latest().carrying, [&](std::uint32_t i) {
        const Child* c = child(body_name(robot_key(i)));
        return c != nullptr && c->running && !c->faulted && !c->stopped;
      });
      if (!carrier) return false;
      name = body_name(robot_key(*carrier));
    }
    Child* c = child(name);
    Applied a{f,
              name,
              static_cast<std::uint32_t>(sim_tick()),
              std::chrono::duration<double>(SteadyClock::now() - t0).count(),
              c ? c->pid : -1,
              ""};
    if (!is_process_fault(f.action)) {
      // Between hosts: the host that runs the target, or all of them.
      const int h = f.target.kind == FaultTarget::kAll ? -1 : (c != nullptr ? c->host : -1);
      if (f.action == FaultAction::kNetem) hosts->set_netem(h, f.netem);
      if (f.action == FaultAction::kPartition) hosts->set_partition(h, true);
      if (f.action == FaultAction::kHeal) hosts->set_partition(h, false);
      a.note = h < 0 ? "all hosts" : hosts->name(h);
    } else if (c == nullptr || (!c->running && f.action != FaultAction::kRestart)) {
      a.note = "target not running";
    } else {
      switch (f.action) {
        case FaultAction::kKill:
          c->faulted = true;
          kill(c->pid, SIGKILL);
          break;
        case FaultAction::kStop:
          c->stopped = true;
          kill(c->pid, SIGSTOP);
          if (name == "world") world_stopped = {clock.latest().tick, SteadyClock::now()};
          break;
        case FaultAction::kCont:
          c->stopped = false;
          kill(c->pid, SIGCONT);
          if (name == "world") world_stopped.reset();
          break;
        case FaultAction::kRestart: {  // of a live process, or of one killed before: a new one
          if (c->running) {
            kill(c->pid, SIGKILL);
            waitpid(c->pid, nullptr, 0);
          }
          c->running = true;
          ++c->restarts;
          c->stopped = false;
          c->faulted = false;
          c->pid = spawn(c->argv, group, dir + "/" + c->name + ".stderr", -1,
                         c->host >= 0 ? hosts->fd(c->host) : -1, c->env);
          a.note = "new pid " + std::to_string(c->pid);
          break;
        }
        default:
          break;
      }
    }
    spdlog::info("fault {}:{} at {:.2f} s simulated ({:.2f} s wall){}{}",
                 fault_action_name(f.action), name, a.tick / hz, a.wall_s,
                 a.note.empty() ? "" : ": ", a.note);
    applied.push_back(a);
    return true;
  };

  // A user's own chaos tool: the run goes on as after --fault kill, and the history says so.
  auto record_external_kill = [&](Child& c, int status) {
    c.faulted = true;
    FaultEvent f;
    f.action = FaultAction::kKill;
    if (auto t = parse_fault_target(c.name)) f.target = *t;
    f.at_s = clock.latest().tick / hz;
    applied.push_back({f, c.name, clock.latest().tick,
                       std::chrono::duration<double>(SteadyClock::now() - t0).count(), c.pid,
                       "external: " + describe(status)});
    spdlog::warn("{} was killed from outside ({}) at {:.2f} s simulated{}", c.name,
                 describe(status), f.at_s, c.name == "world" ? "" : ": the run goes on");
  };
  bool rogue_started = false;
  // Watch: reap, sample memory, apply faults; the run ends when the world exits.
  std::optional<SteadyClock::time_point> world_done;
  auto last_sample = SteadyClock::now() - std::chrono::seconds(1);
  int samples = 0;
  const auto observe_shm = [&] {
    for (const auto& c : children)
      if (c.running) shm_ledger.observe(c.pid);
  };
  while (failure.empty()) {
    int status = 0;
    pid_t pid;
    while ((pid = waitpid(-group, &status, WNOHANG)) > 0) {
      for (auto& c : children) {
        if (c.pid != pid) continue;
        c.running = false;
        c.status = status;
        const bool clean = WIFEXITED(status) && WEXITSTATUS(status) == 0;
        const bool outside = !clean && !world_done && !c.faulted && killed_from_outside(status);
        if (outside) record_external_kill(c, status);
        if (c.name == "world") {
          world_done = SteadyClock::now();
          if (!clean && c.faulted)
            world_death =
                std::string(outside ? "killed from outside: " : "killed by the fault schedule: ") +
                describe(status) + " at " + shortest_seconds(clock.latest().tick / hz) +
                " s simulated";
          else if (!clean)
            failure = "the world stopped: " + describe(status) + " (see its log)";
        } else if (!clean && !world_done && !c.faulted) {
          failure = c.name + " crashed: " + describe(status);
        }
      }
    }
    if (!failure.empty() || !world_death.empty()) break;
    clock.read();
    if (o.rogue_vendor && !rogue_started && clock.latest().tick > 0) {
      rogue_started = true;  // after discovery, so that it cannot be first to claim an id
      const std::size_t slot = 1 + layout.robots.size() + layout.depots.size();
      auto rogue = process_args(dds::Role::kRogue, "rogue", slot);
      rogue.robots = static_cast<std::uint32_t>(layout.robots.size());
      rogue.depots = static_cast<std::uint32_t>(layout.depots.size());
      rogue.seconds = o.rogue_seconds;
      start(rogue, "rogue", slot, group);
    }
    while (!world_done && next_fault < faults.size() &&
           faults[next_fault].at_s * hz <= sim_tick() + 1e-9) {
      if (!apply_fault(faults[next_fault])) break;
      ++next_fault;
    }
    const bool any_body = std::any_of(children.begin(), children.end(), [](const Child& c) {
      return c.running && c.name != "world";
    });
    if (world_done && (!any_body || SteadyClock::now() - *world_done > std::chrono::seconds(10)))
      break;
    if (g_stop.load()) {
      failure = "stopped by a signal";
      break;
    }
    if (SteadyClock::now() - t0 > std::chrono::duration<double>(timeout_s)) {
      failure = "timed out after " + shortest_seconds(timeout_s) + " s (--timeout)";
      break;
    }
    if (SteadyClock::now() - last_sample > std::chrono::milliseconds(500)) {
      last_sample = SteadyClock::now();
      for (auto& c : children)
        if (c.running) c.max_rss_mib = std::max(c.max_rss_mib, rss_mib(c.pid));
      if (samples++ % 4 == 0)
        observe_shm();  // every 2 s: a shared segment lives as long as its participant
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  observe_shm();

  // Teardown: TERM (each process deletes its participant), then KILL whatever is left.
  clock.close();
  if (group > 0) {
    kill(-group, SIGCONT);  // a stopped process cannot hear TERM
    kill(-group, SIGTERM);
    const auto term_deadline = SteadyClock::now() + std::chrono::seconds(5);
    while (SteadyClock::now() < term_deadline) {
      int status;
      const pid_t pid = waitpid(-group, &status, WNOHANG);
      if (pid > 0) {
        for (auto& c : children)
          if (c.pid == pid) {
            c.running = false;
            c.status = status;
          }
        continue;
      }
      if (pid < 0 && errno == ECHILD) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    kill(-group, SIGKILL);
    while (waitpid(-group, nullptr, 0) > 0) {
    }
  }
  const bool orphans = group > 0 && kill(-group, 0) == 0;
  const auto shm_cleanup = shm_ledger.clean(group);  // removes the swarm's, and says so below

  if (failure.empty()) {
    std::ifstream in(dir + "/result.json");
    if (!in && !world_death.empty()) {
      result = partial_result(scenario, clock.latest().tick, hz);  // a killed world writes none
    } else if (!in) {
      failure = "the world wrote no result";
    } else {
      try {
        in >> result;
      } catch (const std::exception& e) {
        failure = std::string("the world's result is not JSON: ") + e.what();
      }
    }
  }
  if (failure.empty()) {
    // The history: the world's events with the faults merged in at their ticks (a fault before
    // the world's events of its tick), checked resource by resource.
    std::vector<std::string> events, history;
    {
      std::ifstream ev(dir + "/events.log");
      for (std::string line; std::getline(ev, line);) events.push_back(line);
    }
    nlohmann::json fault_history = nlohmann::json::array();
    std::vector<std::pair<std::uint32_t, std::string>> fault_lines;
    for (const auto& a : applied) {
      char line[256];
      std::snprintf(line, sizeof line,
                    "%u fault %s %s scheduled_s=%g sim_s=%.3f wall_s=%.3f pid=%d", a.tick,
                    fault_action_name(a.fault.action), a.target.c_str(), a.fault.at_s, a.tick / hz,
                    a.wall_s, static_cast<int>(a.pid));
      fault_lines.emplace_back(a.tick, line);
      fault_history.push_back({{"action", fault_action_name(a.fault.action)},
                               {"target", a.target},
                               {"scheduled_s", a.fault.at_s},
                               {"sim_s", a.tick / hz},
                               {"wall_s", a.wall_s},
                               {"pid", a.pid},
                               {"note", a.note}});
    }
    std::size_t k = 0;
    for (const auto& line : events) {
      const auto tick = static_cast<std::uint32_t>(std::strtoul(line.c_str(), nullptr, 10));
      while (k < fault_lines.size() && fault_lines[k].first <= tick)
        history.push_back(fault_lines[k++].second);
      history.push_back(line);
    }
    while (k < fault_lines.size()) history.push_back(fault_lines[k++].second);
    {
      std::ofstream out(dir + "/history.log");
      for (const auto& line : history) out << line << "\n";
    }
    if (!o.history_path.empty())
      fs::copy_file(dir + "/history.log", o.history_path, fs::copy_options::overwrite_existing);
    add_check(result, check_history(history, hz), faults);
    // What the bodies refused and what the rogue sent: the counters each wrote as it left (a
    // process killed outright writes none).
    transport::dds::Rejections by_bodies;
    for (const auto& c : children) {
      std::ifstream in(dir + "/" + c.name + ".counters.json");
      if (c.name == "world" || !in) continue;
      const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
      const auto counters = transport::dds::body_counters(text);
      if (c.name == "rogue")
        result["rogue"] = {{"sent", counters.sent}, {"rounds", counters.rounds}};
      by_bodies += counters.rejected;
    }
    result["rejected_by_bodies"] = transport::dds::rejections_json(by_bodies);
    result["fault_history"] = fault_history;
    result["faults_pending"] = faults.size() - next_fault;  // scheduled after the run ended
    if (!world_death.empty()) result["world_died"] = world_death;
  }
  const double wall_s = std::chrono::duration<double>(SteadyClock::now() - t0).count();
  if (!failure.empty()) {
    // What each process said last on stderr (its warnings and errors, and what else printed
    // there: a crash, a vendor library).
    std::string logs;
    for (const auto& c : children)
      for (const auto& line : last_lines(dir + "/" + c.name + ".stderr", 3))
        logs += "\n  " + c.name + ": " + line;
    if (!o.keep) fs::remove_all(dir);
    throw std::runtime_error("launch failed: " + failure +
                             (o.keep ? " (run folder " + dir + ")" : "") + logs);
  }

  std::map<std::string, int> per_vendor;
  double world_mib = 0, body_max = 0, body_sum = 0;
  std::vector<double> bodies_mib;
  for (const auto& c : children) {
    ++per_vendor[c.vendor];
    if (c.name == "world") {
      world_mib = c.max_rss_mib;
    } else {
      bodies_mib.push_back(c.max_rss_mib);
      body_max = std::max(body_max, c.max_rss_mib);
      body_sum += c.max_rss_mib;
    }
  }
  std::sort(bodies_mib.begin(), bodies_mib.end());
  result["processes"] = children.size();
  result["vendor_mix"] = vendor_mix_name(o.vendor);
  result["discovery"] = scoped ? "roles" : o.netns_hosts > 0 ? "unicast, all" : "multicast, all";
  result["repair_ms"] = repair_ms;
  result["processes_per_vendor"] = per_vendor;
  result["launch_wall_s"] = wall_s;
  result["wall_s"] = wall_s;
  result["domain"] = domain;
  result["timeout_s"] = timeout_s;
  result["memory_mib"] = {
      {"world", world_mib},
      {"body_median", bodies_mib.empty() ? 0 : bodies_mib[bodies_mib.size() / 2]},
      {"body_max", body_max},
      {"total", world_mib + body_sum}};
  result["orphans"] = orphans;
  if (hosts) {
    nlohmann::json placement;
    for (const auto& c : children) placement[c.name] = hosts->name(c.host);
    result["netns"] = {
        {"hosts", o.netns_hosts}, {"router", hosts->stats()}, {"placement", placement}};
  }
  result["shm_leftovers"] = shm_cleanup.removed;
  result["shm_left_alone"] = shm_cleanup.left_alone;
  if (o.keep)
    result["run_folder"] = dir;
  else
    fs::remove_all(dir);
  return result;
}

}  // namespace swarm::orchestrator
