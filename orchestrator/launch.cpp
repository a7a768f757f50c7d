// A distributed run from its plan: the run folder, the processes started, watched through the
// fault schedule, torn down, and the result harvested.
#include "orchestrator/launch.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <thread>

#include "core/fault_driver.hpp"
#include "core/faults.hpp"
#include "core/messages.hpp"
#include "orchestrator/harvest.hpp"
#include "orchestrator/launch_plan.hpp"
#include "orchestrator/live_records.hpp"
#include "orchestrator/netns.hpp"
#include "orchestrator/shm.hpp"
#include "orchestrator/supervisor.hpp"
#include "transport/dds/config.hpp"
#include "transport/dds/node_exit.hpp"
#include "transport/dds/process_args.hpp"
#include "transport/dds/process_records.hpp"
#include "transport/dds/security.hpp"

namespace swarm::orchestrator {
namespace fs = std::filesystem;
namespace dds = transport::dds;
namespace {

using SteadyClock = std::chrono::steady_clock;

std::atomic<bool> g_stop{false};
constexpr const char* kStoppedBySignal = "stopped by a signal";

double seconds_since(SteadyClock::time_point t) {
  return std::chrono::duration<double>(SteadyClock::now() - t).count();
}

// SIGKILL, SIGTERM, SIGINT and SIGHUP are what kill(1), docker kill and chaos tools send: a death
// the run survives (a body that caught TERM or INT left in order with NodeExit::kStopped). Any
// other end (a crash signal, another exit status) is a failure of the program.
bool killed_from_outside(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status) == static_cast<int>(dds::NodeExit::kStopped);
  if (!WIFSIGNALED(status)) return false;
  const int sig = WTERMSIG(status);
  return sig == SIGKILL || sig == SIGTERM || sig == SIGINT || sig == SIGHUP;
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

// The run folder: removed when the launch ends, unless kept.
struct RunFolder {
  explicit RunFolder(const std::string& root) {
    std::string tmpl = root + "/swarm-launch-XXXXXX";
    if (mkdtemp(tmpl.data()) == nullptr)
      throw std::runtime_error("cannot create a run folder in " + root);
    path = tmpl;
  }
  ~RunFolder() {
    if (!keep) fs::remove_all(path);
  }
  std::string path;
  bool keep = false;
};

Machine this_machine(const std::string& run_dir) {
  Machine m;
  m.run_dir = run_dir;
  m.pid = static_cast<int>(getpid());
  m.taken_port = dds::taken_port;
  int high = 0;
  std::ifstream("/proc/sys/net/ipv4/ip_local_port_range") >> m.ephemeral_low >> high;
  return m;
}

// The bodies' keys in the world's order: robots, then depots.
std::vector<BodyKey> body_keys(const LaunchPlan& p) {
  std::vector<BodyKey> robots, depots;
  for (const auto& c : p.children)
    if (c.args.role == dds::Role::kRobot)
      robots.push_back(robot_key(c.args.index));
    else if (c.args.role == dds::Role::kDepot)
      depots.push_back(depot_key(c.args.index));
  robots.insert(robots.end(), depots.begin(), depots.end());
  return robots;
}

// --secure: the PKI, and each process's files granting the topics its links create.
void write_security(const Scenario& s, const LaunchPlan& p) {
  const dds::GovernanceRules rules = dds::governance_rules(s, p.domain);
  const dds::Pki pki(p.run_dir + "/security", rules);
  const auto bodies = body_keys(p);
  for (const auto& c : p.children)
    if (!c.args.security_dir.empty())
      pki.issue(c.name, c.args.vendor, dds::grants_of(dds::port_spec_of(s, c.args, bodies)));
  // A rogue with robot-3's stolen files uses those just issued.
  if (!p.rogue || p.rogue->args.security_dir.empty() || p.rogue->args.stolen_robot >= 0) return;
  // A rogue with CAs of its own, which grant it every topic of the swarm.
  const dds::Pki foreign(p.run_dir + "/security-foreign", rules);
  dds::LinkConfig link = dds::link_config(s, p.children.front().args);
  dds::Grants all;
  for (const auto& spec :
       {dds::world_port_spec(link, bodies), dds::body_port_spec(robot_key(0), link),
        dds::body_port_spec(depot_key(0), link)}) {
    const dds::Grants g = dds::grants_of(spec);
    all.publish.insert(all.publish.end(), g.publish.begin(), g.publish.end());
    all.publish.insert(all.publish.end(), g.subscribe.begin(), g.subscribe.end());
  }
  std::sort(all.publish.begin(), all.publish.end());
  all.publish.erase(std::unique(all.publish.begin(), all.publish.end()), all.publish.end());
  all.subscribe = all.publish;
  foreign.issue("rogue", p.rogue->args.vendor, all);
}

// The scenario as run and every DDS configuration; returns each configuration's environment.
std::vector<std::vector<std::string>> write_run_folder(const Scenario& s, const LaunchPlan& p) {
  std::ofstream(p.run_dir + "/scenario.yaml") << to_yaml(s);
  if (!p.children.empty() && !p.children.front().args.security_dir.empty()) write_security(s, p);
  std::vector<std::vector<std::string>> envs;
  for (const auto& c : p.configs) {
    fs::create_directories(c.dir);
    envs.push_back(dds::config_env(dds::write_config_files(c.dir, c.net)));
  }
  return envs;
}

// The launcher's processes as a fault's subject: signals to processes, netem and partitions
// between hosts. While the world itself is stopped its clock is frozen: the schedule goes on at
// the nominal rate from where it stopped.
class ProcessFaults final : public FaultSubject {
 public:
  ProcessFaults(const LaunchPlan& plan, Supervisor& sup, Netns* hosts,
                const dds::ClockReader& clock, SteadyClock::time_point t0)
      : plan_(plan), sup_(sup), hosts_(hosts), clock_(clock), t0_(t0) {}

  std::vector<std::uint32_t> carrying() const override { return clock_.latest().carrying; }
  bool may_fault(std::uint32_t i) const override {
    const std::string name = body_name(robot_key(i));
    const Process* p = sup_.find(name);
    return p != nullptr && p->running && !faulted(name) && !stopped_.count(name);
  }
  void apply(const FaultEvent& f, double tick) override;
  // A user's own chaos tool: the run goes on as after a scheduled kill, and the history says so.
  void external_kill(const std::string& name, int status);

  bool faulted(const std::string& name) const { return faulted_.count(name) > 0; }
  // The simulated tick now: the world's clock, or counted on while the world is stopped.
  double sim_tick() const {
    if (world_stopped_)
      return world_stopped_->first + plan_.tick_rate_hz * seconds_since(world_stopped_->second);
    return clock_.latest().tick;
  }
  const std::vector<FaultRecord>& records() const { return records_; }

 private:
  std::string on_network(const FaultEvent& f, const std::string& name);
  std::string on_process(const FaultEvent& f, const std::string& name);
  int host_of(const std::string& name) const {
    const ChildPlan* c = plan_.find(name);
    return c != nullptr ? c->host : -1;
  }

  const LaunchPlan& plan_;
  Supervisor& sup_;
  Netns* hosts_;
  const dds::ClockReader& clock_;
  SteadyClock::time_point t0_;
  std::set<std::string> faulted_;  // killed by the schedule or from outside: no crash
  std::set<std::string> stopped_;  // SIGSTOPped by the schedule
  std::optional<std::pair<std::uint32_t, SteadyClock::time_point>> world_stopped_;
  std::vector<FaultRecord> records_;
};

void ProcessFaults::apply(const FaultEvent& f, double tick) {
  const std::string name = f.target.name();
  const Process* p = sup_.find(name);
  FaultRecord r{
      f, name, static_cast<std::uint32_t>(tick), seconds_since(t0_), p != nullptr ? p->pid : -1,
      ""};
  r.note = is_process_fault(f.action) ? on_process(f, name) : on_network(f, name);
  spdlog::info("fault {}:{} at {:.2f} s simulated ({:.2f} s wall){}{}", fault_action_name(f.action),
               name, r.tick / plan_.tick_rate_hz, r.wall_s, r.note.empty() ? "" : ": ", r.note);
  records_.push_back(r);
}

// Between hosts: the host that runs the target, or all of them.
std::string ProcessFaults::on_network(const FaultEvent& f, const std::string& name) {
  const int h = f.target.kind == FaultTarget::kAll ? -1 : host_of(name);
  if (f.action == FaultAction::kNetem) hosts_->set_netem(h, f.netem);
  if (f.action == FaultAction::kPartition) hosts_->set_partition(h, true);
  if (f.action == FaultAction::kHeal) hosts_->set_partition(h, false);
  return h < 0 ? "all hosts" : hosts_->name(h);
}

std::string ProcessFaults::on_process(const FaultEvent& f, const std::string& name) {
  const Process* p = sup_.find(name);
  if (p == nullptr || (!p->running && f.action != FaultAction::kRestart))
    return "target not running";
  switch (f.action) {
    case FaultAction::kKill:
      faulted_.insert(name);
      sup_.signal(name, SIGKILL);
      return "";
    case FaultAction::kStop:
      stopped_.insert(name);
      sup_.signal(name, SIGSTOP);
      if (name == "world") world_stopped_ = {clock_.latest().tick, SteadyClock::now()};
      return "";
    case FaultAction::kCont:
      stopped_.erase(name);
      sup_.signal(name, SIGCONT);
      if (name == "world") world_stopped_.reset();
      return "";
    default:  // restart: of a live process, or of one killed before; a new one either way
      stopped_.erase(name);
      faulted_.erase(name);
      return "new pid " + std::to_string(sup_.restart(name).pid);
  }
}

void ProcessFaults::external_kill(const std::string& name, int status) {
  faulted_.insert(name);
  FaultEvent f;
  f.action = FaultAction::kKill;
  if (auto t = parse_fault_target(name)) f.target = *t;
  f.at_s = clock_.latest().tick / plan_.tick_rate_hz;
  const Process* p = sup_.find(name);
  records_.push_back({f, name, clock_.latest().tick, seconds_since(t0_), p != nullptr ? p->pid : -1,
                      "external: " + describe_status(status)});
  spdlog::warn("{} was killed from outside ({}) at {:.2f} s simulated{}", name,
               describe_status(status), f.at_s, name == "world" ? "" : ": the run goes on");
}

// One launch from its plan: start, watch until the world ends (or a failure, a signal, the
// timeout), tear down, harvest.
class LaunchRun {
 public:
  LaunchRun(const Scenario& s, const LaunchOptions& o, const LaunchPlan& plan,
            std::vector<std::vector<std::string>> envs, Netns* hosts);
  ~LaunchRun() { clock_.close(); }
  void start();
  void watch();
  void stop();
  nlohmann::json result();

 private:
  ProcessSpec spec(const ChildPlan& c) const;
  void on_exit(const std::string& name, int status);
  bool ended();  // the world is done and its bodies have left (or had 10 s to)
  void sample();
  void show_faults();
  void read_live();
  nlohmann::json process_rows();
  std::string vendor_of_process(const std::string& name) const;
  void observe_shm();

  const Scenario& s_;
  const LaunchOptions& o_;
  const LaunchPlan& plan_;
  std::vector<std::vector<std::string>> envs_;
  Netns* hosts_;
  std::string bin_ = fs::path(this_executable()).parent_path().string();
  Supervisor sup_;
  shm::Ledger shm_;  // what is in /dev/shm now is not the swarm's
  int clock_write_ = -1;
  dds::ClockReader clock_{-1};
  SteadyClock::time_point t0_ = SteadyClock::now();
  ProcessFaults subject_{plan_, sup_, hosts_, clock_, t0_};
  FaultDriver driver_{plan_.faults, plan_.tick_rate_hz};
  std::string failure_;
  std::string world_death_;  // the world was killed: the run ends with what the history holds
  std::optional<SteadyClock::time_point> world_done_;
  bool rogue_started_ = false;
  // How much nicer than the launcher the robots run once the run started: 0 where the launcher
  // may lower them (root, CAP_SYS_NICE), else still LaunchOptions::robot_nice.
  std::optional<int> run_nice_;
  int samples_ = 0;
  std::size_t faults_shown_ = 0;            // fault records the live view has had
  LiveRecords live_;                        // the processes' live records (--live)
  std::vector<ViewNote> view_notes_;        // the depots' pheromone lines, for the replay
  std::map<std::string, double> cpu_seen_;  // CPU seconds at the last process table
  double last_rows_s_ = 0;
  bool orphans_ = false;
  shm::Ledger::Cleanup shm_cleanup_;
};

LaunchRun::LaunchRun(const Scenario& s, const LaunchOptions& o, const LaunchPlan& plan,
                     std::vector<std::vector<std::string>> envs, Netns* hosts)
    : s_(s), o_(o), plan_(plan), envs_(std::move(envs)), hosts_(hosts) {
  // The world tells its simulated clock on a pipe: faults are scheduled in simulated seconds.
  int fds[2] = {-1, -1};
  if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("cannot create the clock pipe");
  clock_ = dds::ClockReader(fds[0], o_.on_frame);
  fcntl(fds[0], F_SETFL, fcntl(fds[0], F_GETFL) | O_NONBLOCK);
  clock_write_ = fds[1];
}

ProcessSpec LaunchRun::spec(const ChildPlan& c) const {
  ProcessSpec p;
  p.name = c.name;
  p.argv = {bin_ + "/" + dds::executable_of(c.args.role)};
  for (auto& a : c.args.to_argv()) p.argv.push_back(a);
  p.env = envs_.at(c.config);
  p.output = plan_.run_dir + "/" + c.name + ".stderr";
  p.ns_fd = c.host >= 0 ? hosts_->fd(c.host) : -1;
  p.fd3 = c.args.role == dds::Role::kWorld ? clock_write_ : -1;
  p.nice = c.nice;
  return p;
}

// Processes started at o.start_rate per second after the world: hundreds of participants
// discovering each other at once starve the CPU.
void LaunchRun::start() {
  const auto gap = std::chrono::duration_cast<SteadyClock::duration>(
      std::chrono::duration<double>(1.0 / std::max(1.0, o_.start_rate)));
  auto next = SteadyClock::now();
  try {
    for (const auto& c : plan_.children) {
      if (g_stop.load()) {  // Ctrl-C while hundreds are still to start: stop starting them
        failure_ = kStoppedBySignal;
        return;
      }
      sup_.start(spec(c));
      if (c.args.role == dds::Role::kWorld) {
        close(clock_write_);
        clock_write_ = -1;
        continue;
      }
      std::this_thread::sleep_until(next += gap);
    }
  } catch (const std::exception& e) {
    failure_ = e.what();
  }
  if (clock_write_ >= 0) close(clock_write_);
}

void LaunchRun::on_exit(const std::string& name, int status) {
  const bool clean = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  const bool outside =
      !clean && !world_done_ && !subject_.faulted(name) && killed_from_outside(status);
  if (outside) subject_.external_kill(name, status);
  if (name == "world") {
    world_done_ = SteadyClock::now();
    if (!clean && subject_.faulted(name))
      world_death_ =
          std::string(outside ? "killed from outside: " : "killed by the fault schedule: ") +
          describe_status(status) + " at " +
          shortest_seconds(clock_.latest().tick / plan_.tick_rate_hz) + " s simulated";
    else if (!clean)
      failure_ = "the world stopped: " + describe_status(status) + " (see its log)";
  } else if (!clean && !world_done_ && !subject_.faulted(name)) {
    failure_ = name + " crashed: " + describe_status(status);
  }
}

bool LaunchRun::ended() {
  return world_done_ && (!sup_.any_running_but("world") ||
                         SteadyClock::now() - *world_done_ > std::chrono::seconds(10));
}

void LaunchRun::sample() {
  sup_.sample_memory();
  if (samples_++ % 4 == 0) observe_shm();  // every 2 s: a segment lives as its participant
  read_live();
  if (o_.on_processes) o_.on_processes(process_rows());
}

// The processes' live records: their rates for the table, the depots' pheromone waypoints for
// the view and its replay (the world never sees them).
void LaunchRun::read_live() {
  std::vector<bool> depot_running;
  for (const auto& c : plan_.children) {
    if (c.args.live.empty()) continue;
    if (auto r = dds::read_live(c.args.live)) live_.observe(c.name, *r);
    const Process* p = sup_.find(c.name);
    if (c.args.role == dds::Role::kDepot) depot_running.push_back(p != nullptr && p->running);
  }
  if (depot_running.empty()) return;
  const std::uint32_t tick = clock_.latest().tick;
  const std::string line = live_.pheromone_line(depot_running, tick, plan_.tick_rate_hz);
  if (line.empty()) return;
  if (o_.on_frame) o_.on_frame(line);
  if (!plan_.find("world")->args.frames.empty()) view_notes_.push_back({tick, line});
}

// The live view's timeline: each fault as the launcher applies it (the world never sees them).
void LaunchRun::show_faults() {
  if (!o_.on_frame) return;
  for (; faults_shown_ < subject_.records().size(); ++faults_shown_)
    o_.on_frame(fault_note(subject_.records()[faults_shown_], plan_.tick_rate_hz));
}

// The view's process table: each process's vendor, state (/proc: R, S, T when stopped), memory
// and CPU since the last sample.
nlohmann::json LaunchRun::process_rows() {
  nlohmann::json rows = nlohmann::json::array();
  const double now = seconds_since(t0_);
  const std::int64_t now_ms = dds::monotonic_ms();
  for (const auto& p : sup_.processes()) {
    const ProcStat st = p.running ? proc_stat(p.pid) : ProcStat{};
    double& last = cpu_seen_[p.spec.name];
    const double cpu =
        now > last_rows_s_ && last > 0 ? (st.cpu_s - last) / (now - last_rows_s_) : 0;
    last = st.cpu_s;
    rows.push_back({{"name", p.spec.name},
                    {"vendor", vendor_of_process(p.spec.name)},
                    {"pid", p.pid},
                    {"running", p.running},
                    {"state", std::string(1, st.state)},
                    {"rss_mib", st.rss_mib},
                    {"cpu_percent", 100 * std::max(0.0, cpu)},
                    {"sent_per_s", nullptr},
                    {"received_per_s", nullptr},
                    {"restarts", p.restarts}});
    if (auto r = p.running ? live_.rates(p.spec.name, now_ms) : std::nullopt) {
      rows.back()["sent_per_s"] = std::round(r->sent);
      rows.back()["received_per_s"] = std::round(r->received);
    }
  }
  last_rows_s_ = now;
  return rows;
}

std::string LaunchRun::vendor_of_process(const std::string& name) const {
  for (const auto& c : plan_.children)
    if (c.name == name) return dds::vendor_name(c.args.vendor);
  if (plan_.rogue && plan_.rogue->name == name) return dds::vendor_name(plan_.rogue->args.vendor);
  return "";
}

// What /dev/shm entries the swarm's running processes hold now are the swarm's.
void LaunchRun::observe_shm() {
  for (const auto& p : sup_.processes())
    if (p.running) shm_.observe(p.pid);
}

// Reap, start the rogue once the clock runs, apply what faults are due, sample memory.
void LaunchRun::watch() {
  auto last_sample = SteadyClock::now() - std::chrono::seconds(1);
  while (failure_.empty()) {
    for (const auto& exit : sup_.reap()) on_exit(exit.name, exit.status);
    if (!failure_.empty() || !world_death_.empty()) break;
    clock_.read();
    if (plan_.rogue && !rogue_started_ && clock_.latest().tick > 0) {
      rogue_started_ = true;  // after discovery, so that it cannot be first to claim an id
      sup_.start(spec(*plan_.rogue));
    }
    if (!run_nice_ && clock_.latest().tick > 0)
      run_nice_ = sup_.renice_as_ours() ? 0 : o_.robot_nice;
    if (!world_done_) driver_.apply_due(subject_.sim_tick(), subject_);
    show_faults();
    if (ended()) break;
    if (g_stop.load()) {
      failure_ = kStoppedBySignal;
    } else if (seconds_since(t0_) > plan_.timeout_s) {
      failure_ = "timed out after " + shortest_seconds(plan_.timeout_s) + " s (--timeout)";
    } else if (SteadyClock::now() - last_sample > std::chrono::milliseconds(500)) {
      last_sample = SteadyClock::now();
      sample();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

// TERM (each process deletes its participant), then KILL whatever is left; then the swarm's
// shared memory, and only the swarm's.
void LaunchRun::stop() {
  observe_shm();
  clock_.close();
  sup_.teardown(std::chrono::seconds(5));
  orphans_ = sup_.orphans();
  shm_cleanup_ = shm_.clean(sup_.group());
}

// Memory, vendors, network and clean-up: what the launch itself adds to the world's result.
void add_launch_fields(nlohmann::json& result, const LaunchPlan& plan, const LaunchOptions& o,
                       const Supervisor& sup) {
  std::map<std::string, int> per_vendor;
  double world_mib = 0, body_sum = 0;
  std::vector<double> bodies_mib;
  for (const auto& p : sup.processes()) {
    ++per_vendor[dds::vendor_name(plan.find(p.spec.name)->args.vendor)];
    if (p.spec.name == "world") {
      world_mib = p.max_rss_mib;
    } else {
      bodies_mib.push_back(p.max_rss_mib);
      body_sum += p.max_rss_mib;
    }
  }
  std::sort(bodies_mib.begin(), bodies_mib.end());
  result["processes"] = sup.processes().size();
  result["vendor_mix"] = vendor_mix_name(o.vendor);
  result["discovery"] = plan.discovery;
  result["secure"] = o.secure;  // DDS Security (docs/security.md)
  result["repair_ms"] = plan.repair_ms;
  result["processes_per_vendor"] = per_vendor;
  result["domain"] = plan.domain;
  result["timeout_s"] = plan.timeout_s;
  result["memory_mib"] = {
      {"world", world_mib},
      {"body_median", bodies_mib.empty() ? 0 : bodies_mib[bodies_mib.size() / 2]},
      {"body_max", bodies_mib.empty() ? 0 : bodies_mib.back()},
      {"total", world_mib + body_sum}};
}

nlohmann::json LaunchRun::result() {
  nlohmann::json result;
  if (failure_.empty()) try {
      Harvest h{s_,
                plan_.run_dir,
                {},
                subject_.records(),
                driver_.pending(),
                world_death_,
                clock_.latest().tick,
                o_.history_path,
                view_notes_};
      for (const auto& p : sup_.processes())
        if (p.spec.name != "world") h.bodies.push_back(p.spec.name);
      result = harvest(h);
    } catch (const std::runtime_error& e) {
      failure_ = e.what();
    }
  if (!failure_.empty()) {
    // What each process said last on stderr (its warnings and errors, and what else printed
    // there: a crash, a vendor library).
    std::string logs;
    for (const auto& p : sup_.processes())
      for (const auto& line : last_lines(p.spec.output, 3))
        logs += "\n  " + p.spec.name + ": " + line;
    throw std::runtime_error("launch failed: " + failure_ +
                             (o_.keep ? " (run folder " + plan_.run_dir + ")" : "") + logs);
  }
  add_launch_fields(result, plan_, o_, sup_);
  result["robot_nice"] = {{"discovery", o_.robot_nice}, {"run", run_nice_.value_or(o_.robot_nice)}};
  result["launch_wall_s"] = result["wall_s"] = seconds_since(t0_);
  result["orphans"] = orphans_;
  if (hosts_ != nullptr) {
    nlohmann::json placement;
    for (const auto& c : plan_.children) placement[c.name] = hosts_->name(c.host);
    if (rogue_started_) placement["rogue"] = hosts_->name(plan_.rogue->host);
    result["netns"] = {
        {"hosts", o_.netns_hosts}, {"router", hosts_->stats()}, {"placement", placement}};
  }
  result["shm_leftovers"] = shm_cleanup_.removed;
  result["shm_left_alone"] = shm_cleanup_.left_alone;
  return result;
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
  static const std::map<std::string, Discovery> names{
      {"roles", Discovery::kRoles}, {"all", Discovery::kAll}, {"server", Discovery::kServer}};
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
  RunFolder folder(o.run_root);
  const LaunchPlan plan = plan_launch(scenario, o, this_machine(folder.path));
  folder.keep = o.keep;
  for (const auto& w : plan.warnings) spdlog::warn("{}", w);
  auto envs = write_run_folder(scenario, plan);
  std::unique_ptr<Netns> hosts;  // hosts emulated by network namespaces
  if (o.netns_hosts > 0)
    hosts = std::make_unique<Netns>(o.netns_hosts,
                                    std::to_string(getpid()) + "x" + std::to_string(plan.domain),
                                    scenario.seed());
  LaunchRun run(scenario, o, plan, std::move(envs), hosts.get());
  run.start();
  run.watch();
  run.stop();
  nlohmann::json result = run.result();
  if (o.keep) result["run_folder"] = plan.run_dir;
  return result;
}

}  // namespace swarm::orchestrator
