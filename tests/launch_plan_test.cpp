// The launch, decided before anything starts (orchestrator/launch_plan.hpp), and the Supervisor
// that starts, signals and reaps real processes (orchestrator/supervisor.hpp).
#include "orchestrator/launch_plan.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "core/faults.hpp"
#include "orchestrator/compose.hpp"
#include "orchestrator/harvest.hpp"
#include "orchestrator/live_records.hpp"
#include "orchestrator/supervisor.hpp"
#include "transport/dds/named_network.hpp"

namespace swarm::orchestrator {
namespace {

namespace dds = transport::dds;

// ch5-small: 8 robots, 2 depots, the world: 11 processes.
Scenario small(const std::vector<std::string>& faults = {}) {
  Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/ch5-small.yaml");
  for (const auto& f : faults) *s.add_faults() = parse_fault_flag(f);
  return s;
}

Machine machine() {
  Machine m;
  m.run_dir = "/run/x";
  m.pid = 5;
  m.taken_port = [](const dds::NetworkConfig&, int, int) { return 0; };
  return m;
}

const ChildPlan& named(const LaunchPlan& p, const std::string& name) {
  if (const ChildPlan* c = p.find(name)) return *c;
  throw std::runtime_error("no child " + name);
}

const dds::NetworkConfig& net_of(const LaunchPlan& p, const std::string& name) {
  return p.configs.at(named(p, name).config).net;
}

// Whether planning `s` with `o` warns with a line holding `text`.
bool warns(const Scenario& s, const LaunchOptions& o, const std::string& text) {
  for (const auto& w : plan_launch(s, o, machine()).warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

std::string problem(const Scenario& s, const LaunchOptions& o, Machine m = machine()) {
  try {
    plan_launch(s, o, m);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(LaunchPlan, StartsTheWorldThenDepotsThenRobotsEachWithItsOwnFiles) {
  const LaunchPlan p = plan_launch(small(), LaunchOptions{}, machine());
  ASSERT_EQ(p.children.size(), 11u);
  EXPECT_EQ(p.children[0].name, "world");
  EXPECT_EQ(p.children[1].name, "depot-0");
  EXPECT_EQ(p.children[3].name, "robot-0");
  const auto& world = p.children[0].args;
  EXPECT_EQ(world.result, "/run/x/result.json");
  EXPECT_EQ(world.clock_fd, 3);
  EXPECT_TRUE(world.counters.empty());
  const auto& robot = named(p, "robot-7").args;
  EXPECT_EQ(robot.index, 7u);
  EXPECT_EQ(robot.scenario, "/run/x/scenario.yaml");
  EXPECT_EQ(robot.counters, "/run/x/robot-7.counters.json");
  EXPECT_EQ(robot.ready_timeout_s, world.ready_timeout_s + 30);  // the world gives up first
  EXPECT_EQ(p.repair_ms, 1000);                                  // loopback loses nothing
  EXPECT_FALSE(p.rogue);
}

// Only robots start nicer: the world and the depots each serve hundreds of them.
TEST(LaunchPlan, RobotsStartAtTheirNicenessTheHubsAtTheLaunchers) {
  LaunchOptions o;
  o.robot_nice = 6;
  const LaunchPlan p = plan_launch(small(), o, machine());
  EXPECT_EQ(named(p, "world").nice, 0);
  EXPECT_EQ(named(p, "depot-1").nice, 0);
  for (const auto& c : p.children) {
    if (c.args.role == dds::Role::kRobot) {
      EXPECT_EQ(c.nice, 6) << c.name;
    }
  }
}

// A secure swarm with Fast DDS in it beyond what was seen to discover is warned of.
TEST(LaunchPlan, WarnsOfSecureSwarmsWithFastDdsBeyondWhatWasSeenToWork) {
  Scenario big = small();
  big.mutable_robots()->set_count(40);
  LaunchOptions o;
  o.secure = true;
  o.domain = 1;
  o.vendor = VendorMix::kMixed;
  const auto has_warning = [&](const Scenario& s) { return warns(s, o, "--secure with Fast DDS"); };
  EXPECT_TRUE(has_warning(big));
  EXPECT_FALSE(has_warning(small()));
  o.vendor = VendorMix::kCyclone;
  EXPECT_FALSE(has_warning(big));
}

// What the rogue holds: nothing, another CA's files, or robot-3's own; and what cannot be.
TEST(LaunchPlan, TheRogueHoldsNoFilesAnotherCasOrRobot3s) {
  LaunchOptions o;
  o.rogue_vendor = dds::Vendor::kCyclone;
  o.secure = true;
  EXPECT_EQ(plan_launch(small(), o, machine()).rogue->args.security_dir, "");
  o.rogue_identity = RogueIdentity::kForeignCa;
  EXPECT_EQ(plan_launch(small(), o, machine()).rogue->args.security_dir,
            "/run/x/security-foreign/rogue");
  o.rogue_identity = RogueIdentity::kStolenRobotKey;
  const auto stolen = plan_launch(small(), o, machine()).rogue->args;
  EXPECT_EQ(stolen.security_dir, "/run/x/security/robot-3");
  EXPECT_EQ(stolen.stolen_robot, 3);
  o.secure = false;  // the control: the same attempts, unauthenticated
  EXPECT_EQ(plan_launch(small(), o, machine()).rogue->args.security_dir, "");
  o.rogue_identity = RogueIdentity::kForeignCa;
  EXPECT_NE(problem(small(), o).find("needs --secure"), std::string::npos);
  o.rogue_vendor.reset();
  EXPECT_NE(problem(small(), o).find("needs --rogue"), std::string::npos);
  Scenario three = small();
  three.mutable_robots()->set_count(3);
  o.rogue_vendor = dds::Vendor::kFast;
  o.rogue_identity = RogueIdentity::kStolenRobotKey;
  EXPECT_NE(problem(three, o).find("needs robot-3"), std::string::npos) << problem(three, o);
}

// Participant indices: the world 0, depots 1..2, robots 3..10, the rogue 11. Robots name only
// the hubs; the hubs name everyone, and for Fast DDS only the hubs.
TEST(LaunchPlan, RoleScopedPeersAndHubOnlyFastDdsPeerLists) {
  LaunchOptions o;
  o.rogue_vendor = dds::Vendor::kFast;
  const LaunchPlan p = plan_launch(small(), o, machine());
  EXPECT_TRUE(p.scoped);
  EXPECT_EQ(p.configs.size(), 12u);  // one per process, the rogue's too
  EXPECT_EQ(net_of(p, "world").participant_index, 0);
  EXPECT_EQ(net_of(p, "depot-1").participant_index, 2);
  EXPECT_EQ(net_of(p, "robot-0").participant_index, 3);
  EXPECT_EQ(net_of(p, "rogue").participant_index, 11);
  EXPECT_EQ(net_of(p, "robot-0").peer_indices, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(net_of(p, "depot-0").peer_indices.size(), 11u);  // 0..11 but itself
  for (const char* hub : {"world", "depot-0", "depot-1"}) {
    ASSERT_TRUE(net_of(p, hub).fast_peer_indices) << hub;
    for (int i : *net_of(p, hub).fast_peer_indices) EXPECT_LE(i, 2) << hub;
  }
  EXPECT_EQ(*net_of(p, "depot-0").fast_peer_indices, (std::vector<int>{0, 2}));
  for (const char* leaf : {"robot-0", "robot-7", "rogue"}) {
    EXPECT_FALSE(net_of(p, leaf).fast_peer_indices) << leaf;
    // No hub announces to a leaf: it repeats itself often, in case its first went unheard.
    EXPECT_EQ(net_of(p, leaf).announce_s, 2) << leaf;
  }
  EXPECT_EQ(net_of(p, "world").announce_s, 0);
  EXPECT_EQ(named(p, "robot-3").args.domain, p.domain);
  EXPECT_EQ(net_of(p, "robot-3").domain, p.domain);
}

// Mixed: process k in the order world, robots, depots is Fast DDS when k is even, whatever
// order they start in.
TEST(LaunchPlan, MixedVendorsAlternateBySlot) {
  LaunchOptions o;
  o.vendor = VendorMix::kMixed;
  const LaunchPlan p = plan_launch(small(), o, machine());
  EXPECT_EQ(named(p, "world").args.vendor, dds::Vendor::kFast);
  EXPECT_EQ(named(p, "robot-0").args.vendor, dds::Vendor::kCyclone);  // slot 1
  EXPECT_EQ(named(p, "robot-1").args.vendor, dds::Vendor::kFast);
  EXPECT_EQ(named(p, "depot-0").args.vendor, dds::Vendor::kCyclone);  // slot 9
  EXPECT_EQ(named(p, "depot-1").args.vendor, dds::Vendor::kFast);
}

TEST(LaunchPlan, NamespacesGetAConfigurationPerHostAndBodiesRoundRobin) {
  LaunchOptions o;
  o.netns_hosts = 3;
  const LaunchPlan p = plan_launch(small(), o, machine());
  EXPECT_FALSE(p.scoped);
  ASSERT_EQ(p.configs.size(), 3u);
  EXPECT_EQ(p.repair_ms, 20);  // faults emulate loss there
  EXPECT_EQ(named(p, "world").host, 0);
  EXPECT_EQ(named(p, "robot-1").host, 2);  // slot 2
  EXPECT_EQ(net_of(p, "robot-1").interface_address, "10.231.0.3");
  EXPECT_EQ(net_of(p, "robot-1").unicast_peers.size(), 3u);
  EXPECT_FALSE(net_of(p, "robot-1").multicast);
}

TEST(LaunchPlan, MulticastDiscoverySharesOneConfiguration) {
  LaunchOptions o;
  o.discovery = Discovery::kAll;
  const LaunchPlan p = plan_launch(small(), o, machine());
  ASSERT_EQ(p.configs.size(), 1u);
  EXPECT_EQ(p.configs[0].dir, "/run/x");
  EXPECT_EQ(p.discovery, "multicast, all");
}

// --discovery server: the role-scoped indices, the world serves and everyone else is its client;
// only where every participant is Fast DDS, on loopback, without DDS Security.
TEST(LaunchPlan, ADiscoveryServerSwarmIsFastDdsOnlyWithTheWorldServing) {
  LaunchOptions o;
  o.vendor = VendorMix::kFast;
  o.discovery = Discovery::kServer;
  o.rogue_vendor = dds::Vendor::kFast;
  const LaunchPlan p = plan_launch(small(), o, machine());
  EXPECT_TRUE(p.scoped);
  EXPECT_EQ(p.discovery, "server");
  for (const char* name : {"world", "depot-1", "robot-7", "rogue"})
    EXPECT_EQ(net_of(p, name).fast_server_index, 0) << name;
  EXPECT_EQ(net_of(p, "robot-7").participant_index, 10);
  o.rogue_vendor = dds::Vendor::kCyclone;
  EXPECT_NE(problem(small(), o).find("--discovery server: needs --rogue fast"), std::string::npos);
  o.rogue_vendor.reset();
  for (VendorMix v : {VendorMix::kCyclone, VendorMix::kMixed}) {
    o.vendor = v;
    EXPECT_NE(problem(small(), o).find("needs --vendor fast (Cyclone DDS does not speak"),
              std::string::npos);
  }
  o.vendor = VendorMix::kFast;
  o.netns_hosts = 3;
  EXPECT_NE(problem(small(), o).find("not with --netns"), std::string::npos);
  o.netns_hosts = 0;
  o.secure = true;
  EXPECT_NE(problem(small(), o).find("not with --secure"), std::string::npos);
  o = {};  // role-scoped: no server
  EXPECT_EQ(net_of(plan_launch(small(), o, machine()), "robot-7").fast_server_index, -1);
  // A large Fast DDS swarm without it is told of it; a small one, or one with it, is not.
  Scenario big = small();
  big.mutable_robots()->set_count(100);
  o.vendor = VendorMix::kFast;
  o.domain = 1;
  const auto hinted = [&](const Scenario& s) {
    return warns(s, o, "--discovery server (the world");
  };
  EXPECT_TRUE(hinted(big));
  EXPECT_FALSE(hinted(small()));
  o.discovery = Discovery::kServer;
  EXPECT_FALSE(hinted(big));
}

TEST(LaunchPlan, RefusesWhatCannotBeLaunchedNamingIt) {
  EXPECT_NE(problem(small({"netem:loss=10%:all@1"}), {}).find("network faults need"),
            std::string::npos);
  EXPECT_NE(problem(small({"stop:robot-1@1"}), {}).find("stop, cont and restart need --mode"),
            std::string::npos);
  LaunchOptions o;
  o.repair_ms = 70000;
  EXPECT_NE(problem(small(), o).find("--repair-ms"), std::string::npos);
  o = {};
  o.netns_hosts = 1;
  EXPECT_NE(problem(small(), o).find("--netns-hosts: between 2 and 200, got 1"), std::string::npos);
  Scenario big = small();
  big.mutable_robots()->set_count(500);  // 503 processes; one domain has ports for 494
  big.mutable_arena()->set_width_m(100);
  big.mutable_arena()->set_height_m(100);
  EXPECT_NE(problem(big, {}).find("DDS participants one domain can host"), std::string::npos)
      << problem(big, {});
}

// Another swarm holds domain 6's ports: the default steps past it; asked for, it is refused.
TEST(LaunchPlan, DomainsWhosePortsAreTakenAreSteppedPastOrRefused) {
  Machine m = machine();  // pid 5: the default tries domain 6 first
  m.taken_port = [](const dds::NetworkConfig&, int d, int) { return d == 6 ? 13400 : 0; };
  EXPECT_EQ(plan_launch(small(), {}, m).domain, 7);
  LaunchOptions o;
  o.domain = 6;
  EXPECT_NE(problem(small(), o, m).find("--domain 6: UDP port 13400"), std::string::npos);
  o.domain = 41;  // free, but its ports reach into the ephemeral range: said, not refused
  EXPECT_EQ(plan_launch(small(), o, machine()).warnings.size(), 1u);
}

ProcessSpec shell(const std::string& name, const std::string& script) {
  return {name, {"/bin/sh", "-c", script}, {"SWARM_TEST_VAR=here"}, "/dev/null", -1, -1};
}

// Waits (at most 5 s) for the named processes to end; returns how each did.
std::vector<Supervisor::Exit> reap_all(Supervisor& sup, std::size_t n) {
  std::vector<Supervisor::Exit> out;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (out.size() < n && std::chrono::steady_clock::now() < deadline) {
    for (auto& e : sup.reap()) out.push_back(e);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return out;
}

TEST(Supervisor, StartsSignalsReapsAndRestartsRealProcesses) {
  Supervisor sup;
  const pid_t leader = sup.start(shell("a", "test \"$SWARM_TEST_VAR\" = here && exit 7")).pid;
  sup.start(shell("b", "exec sleep 30"));
  EXPECT_EQ(sup.group(), leader);  // the first process leads the group
  auto exits = reap_all(sup, 1);
  ASSERT_EQ(exits.size(), 1u);
  EXPECT_EQ(exits[0].name, "a");
  EXPECT_EQ(describe_status(exits[0].status), "exit 7");  // its environment arrived
  const pid_t first = sup.find("b")->pid;
  EXPECT_NE(sup.restart("b").pid, first);
  EXPECT_EQ(sup.find("b")->restarts, 1);
  EXPECT_TRUE(sup.signal("b", SIGKILL));
  exits = reap_all(sup, 1);
  ASSERT_EQ(exits.size(), 1u);
  EXPECT_EQ(describe_status(exits[0].status), "signal Killed");
  EXPECT_FALSE(sup.signal("b", SIGKILL));  // not running: nothing sent
  EXPECT_FALSE(sup.any_running_but("nobody"));
}

// Its niceness once it runs `sleep` (the child sets it between fork and exec): at most 2 s.
int niceness(pid_t pid) {
  const std::string dir = "/proc/" + std::to_string(pid);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  for (std::string comm; std::chrono::steady_clock::now() < deadline;) {
    std::ifstream(dir + "/comm") >> comm;
    if (comm == "sleep") break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return proc_stat(pid).nice;
}

// CAP_SYS_NICE (bit 23) among this process's effective capabilities.
bool may_lower_niceness() {
  std::ifstream in("/proc/self/status");
  std::string key, hex;
  while (in >> key)
    if (key == "CapEff:" && in >> hex) return (std::stoull(hex, nullptr, 16) >> 23) & 1u;
  return false;
}

// A process starts its spec's niceness above ours; renice_as_ours() brings it back where permitted
// (root, CAP_SYS_NICE), and then a restart starts at ours too; where not, it says so and nothing
// changes.
TEST(Supervisor, StartsAtItsNicenessAndIsRenicedWherePermitted) {
  const int ours = getpriority(PRIO_PROCESS, 0);
  if (ours + 5 > 19) GTEST_SKIP() << "this test runs at niceness " << ours;
  Supervisor sup;
  ProcessSpec spec = shell("nicer", "exec sleep 30");
  spec.nice = 5;
  const pid_t pid = sup.start(spec).pid;
  EXPECT_EQ(niceness(pid), ours + 5);
  const bool lowered = sup.renice_as_ours();
  EXPECT_EQ(niceness(pid), lowered ? ours : ours + 5);
  EXPECT_EQ(niceness(sup.restart("nicer").pid), lowered ? ours : ours + 5);
  EXPECT_EQ(lowered, may_lower_niceness());
}

// A stopped process and one that ignores TERM are both gone after teardown.
TEST(Supervisor, TeardownLeavesNothingBehind) {
  Supervisor sup;
  sup.start(shell("leader", "exec sleep 30"));
  sup.start(shell("stubborn", "trap '' TERM; exec sleep 30"));
  sup.start(shell("stopped", "exec sleep 30"));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the trap is set
  sup.signal("stopped", SIGSTOP);
  const auto t0 = std::chrono::steady_clock::now();
  sup.teardown(std::chrono::milliseconds(300));
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(3));
  EXPECT_FALSE(sup.orphans());
  EXPECT_FALSE(sup.any_running_but(""));
}

}  // namespace
}  // namespace swarm::orchestrator

namespace swarm::orchestrator {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// swarm compose --secure: each container mounts its own folder of the PKI, read-only, and no
// key is in the folder every container shares.
TEST(Compose, SecureMountsEachContainersOwnFilesOnly) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("compose-secure-" + std::to_string(getpid()));
  ComposeOptions o;
  o.secure = true;
  o.vendor = VendorMix::kMixed;
  const YAML::Node y = YAML::LoadFile(write_compose(small(), o, dir.string()));
  ASSERT_EQ(y["services"].size(), 11u);
  for (const auto& kv : y["services"]) {
    const std::string name = kv.first.as<std::string>();
    const YAML::Node v = kv.second["volumes"];
    ASSERT_EQ(v.size(), 2u) << name;
    EXPECT_EQ(v[0].as<std::string>(), "./run:/run/swarm") << name;
    EXPECT_EQ(v[1].as<std::string>(), "./security/" + name + ":/run/security:ro") << name;
    const auto cmd = kv.second["command"].as<std::vector<std::string>>();
    const auto at = std::find(cmd.begin(), cmd.end(), "--security-dir");
    ASSERT_NE(at, cmd.end()) << name;
    EXPECT_EQ(*(at + 1), "/run/security") << name;
    EXPECT_TRUE(fs::exists(dir / "security" / name / "key.pem")) << name;
    EXPECT_TRUE(fs::exists(dir / "security" / name / "permissions.p7s")) << name;
  }
  for (const auto& e : fs::recursive_directory_iterator(dir / "run"))
    EXPECT_NE(e.path().filename(), "key.pem") << e.path();
  const std::string robot3 = slurp(dir / "security/robot-3/permissions.xml");
  EXPECT_NE(robot3.find("<topic>swarm_sense_robot_3</topic>"), std::string::npos);
  EXPECT_EQ(robot3.find("swarm_sense_robot_5"), std::string::npos);
  EXPECT_NE(slurp(dir / "run/dds/robot-3/cyclonedds.xml").find("PreEmptiveAckDelay"),
            std::string::npos);
  fs::remove_all(dir);
}

// swarm compose --stack: every task reads the scenario and the named network as Docker configs,
// finds its peers by name (--dds-network), and only the world, on the manager, mounts a folder.
TEST(Compose, AStackNamesPeersByHostAndPinsTheWorldAndTheHubs) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("compose-stack-" + std::to_string(getpid()));
  ComposeOptions o;
  o.stack = true;
  o.subnet = kStackSubnet;
  o.hub_constraint = "node.labels.hubs == true";
  const YAML::Node y = YAML::LoadFile(write_compose(small(), o, dir.string()));
  EXPECT_EQ(y["networks"]["swarm"]["driver"].as<std::string>(), "overlay");
  ASSERT_EQ(y["services"].size(), 11u);
  for (const auto& kv : y["services"]) {
    const std::string name = kv.first.as<std::string>();
    const auto& v = kv.second;
    const auto cmd = v["command"].as<std::vector<std::string>>();
    const auto at = std::find(cmd.begin(), cmd.end(), "--dds-network");
    ASSERT_NE(at, cmd.end()) << name;
    EXPECT_EQ(*(at + 1), "/etc/swarm/network.json") << name;
    EXPECT_EQ(v["configs"].size(), 2u) << name;
    EXPECT_EQ(v["deploy"]["endpoint_mode"].as<std::string>(), "dnsrr") << name;
    EXPECT_FALSE(v["environment"]) << name << ": the task writes its own DDS configuration";
    const bool world = name == "world", hub = world || name.rfind("depot-", 0) == 0;
    EXPECT_EQ(static_cast<bool>(v["volumes"]), world) << name;
    const YAML::Node placement = v["deploy"]["placement"];
    EXPECT_EQ(static_cast<bool>(placement), hub) << name << ": robots go where the swarm puts them";
    if (!placement) continue;
    const YAML::Node c = placement["constraints"];
    EXPECT_EQ(c.size(), world ? 2u : 1u) << name;
    if (hub) {
      EXPECT_EQ(c[c.size() - 1].as<std::string>(), o.hub_constraint) << name;
    }
  }
  const auto n = transport::dds::named_network_from_json(slurp(dir / "run/network.json"));
  EXPECT_EQ(n.subnet, kStackSubnet);
  EXPECT_EQ(n.hubs, (std::vector<std::string>{"world", "depot-0", "depot-1"}));
  EXPECT_EQ(n.robots.size(), 8u);
  o.secure = true;  // the PKI as Docker secrets: a task names the swarm's files and its own
  const YAML::Node secure = YAML::LoadFile(write_compose(small(), o, dir.string()));
  EXPECT_EQ(secure["secrets"].size(), 3u + 3u * 11u);
  std::vector<std::string> robot3;
  for (const auto& v : secure["services"]["robot-3"]["secrets"])
    robot3.push_back(v["source"].as<std::string>() + ">" + v["target"].as<std::string>());
  EXPECT_EQ(robot3, (std::vector<std::string>{
                        "identity_ca>identity_ca.pem", "permissions_ca>permissions_ca.pem",
                        "governance>governance.p7s", "robot-3-cert>cert.pem", "robot-3-key>key.pem",
                        "robot-3-permissions>permissions.p7s"}));
  EXPECT_TRUE(fs::exists(dir / "security/robot-3/key.pem"));
  o.secure = false;
  o.subnet = "10.9.0.0/28";  // 16 addresses for 11 tasks and the overlay's own
  EXPECT_THROW(write_compose(small(), o, dir.string()), ScenarioError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace swarm::orchestrator

namespace swarm::orchestrator {
namespace {

// A launch's faults and pheromone lines go into the world's frames.jsonl, each before the first
// frame of its tick or later, so that a replay shows them; without the file there is nothing to do.
TEST(Harvest, ViewNotesGoBeforeTheFirstFrameOfTheirTickInTickOrder) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("swarm-notes-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "frames.jsonl").string();
  std::ofstream(path) << "{\"scene\":{\"robots\":1}}\n"
                      << "{\"s\":0.0,\"t\":0}\n{\"s\":0.1,\"t\":3}\n{\"s\":0.2,\"t\":6}\n";
  FaultRecord early, late;
  early.fault.action = FaultAction::kKill;
  early.target = "depot-0";
  early.tick = 2;
  late = early;
  late.target = "robot-1";
  late.tick = 90;  // after the last frame: at the end
  const ViewNote waypoints{3, R"({"depot_pheromones":[[]],"t":3,"s":0.094})"};
  add_view_notes(path, {{late.tick, fault_note(late, 32)}, waypoints, {2, fault_note(early, 32)}});
  std::vector<std::string> lines;
  std::ifstream in(path);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 7u);
  EXPECT_NE(lines[2].find("\"note\":\"2 fault kill depot-0"), std::string::npos) << lines[2];
  EXPECT_EQ(lines[3], waypoints.line);  // in tick order, whatever order they were given in
  EXPECT_EQ(lines[4], "{\"s\":0.1,\"t\":3}");
  EXPECT_NE(lines[6].find("90 fault kill robot-1"), std::string::npos) << lines[6];
  std::filesystem::remove_all(dir);
  add_view_notes(path, {{2, fault_note(early, 32)}});  // no file: nothing written
  EXPECT_FALSE(std::filesystem::exists(path));
}

// The launcher's reading of live records: messages a second between two records, nothing for a
// process that stopped writing, a restart's new counts taken afresh; the depots' waypoints once
// per change, none for a dead depot.
TEST(LiveRecords, RatesBetweenRecordsAndTheDepotsWaypointsOncePerChange) {
  LiveRecords live;
  dds::LiveRecord r;
  r.process = "depot-0";
  r.monotonic_ms = 10'000;
  r.published.pheromone = 100;
  r.received.sense = 40;
  live.observe("depot-0", r);
  EXPECT_FALSE(live.rates("depot-0", 10'000).has_value());  // one record: no rate yet
  r.monotonic_ms = 10'500;
  r.published.pheromone = 150;
  r.received.sense = 56;
  r.pheromones = {{{1.0, 2.0}, 0.5, 3}};
  live.observe("depot-0", r);
  live.observe("depot-0", r);  // read again before it changed: no new record
  auto rates = live.rates("depot-0", 10'600);
  ASSERT_TRUE(rates.has_value());
  EXPECT_DOUBLE_EQ(rates->sent, 100);
  EXPECT_DOUBLE_EQ(rates->received, 32);
  EXPECT_DOUBLE_EQ(live.rates("depot-0", 13'000)->sent, 0);  // stopped writing: sends nothing
  r.monotonic_ms = 11'000;
  r.published.pheromone = 3;  // restarted
  live.observe("depot-0", r);
  EXPECT_DOUBLE_EQ(live.rates("depot-0", 11'000)->sent, 0);
  const nlohmann::json line = nlohmann::json::parse(live.pheromone_line({true, true}, 64, 32));
  EXPECT_EQ(line["depot_pheromones"], nlohmann::json::parse("[[[1.0,2.0,0.5]],[]]"));
  EXPECT_EQ(line["t"], 64);
  EXPECT_DOUBLE_EQ(line["s"].get<double>(), 2.0);
  EXPECT_EQ(live.pheromone_line({true, true}, 68, 32), "");  // nothing changed
  EXPECT_EQ(nlohmann::json::parse(live.pheromone_line({false, true}, 72, 32))["depot_pheromones"],
            nlohmann::json::parse("[[],[]]"));  // depot-0 dead: its waypoints are gone with it
}

}  // namespace
}  // namespace swarm::orchestrator
