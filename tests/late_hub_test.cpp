// Discovery must not depend on an early announcement being heard (issue 31): a robot that
// announced itself before its hub listened is still found within seconds, though Fast DDS hubs
// announce only to hubs. Real participants in two processes, each with its own configuration.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "transport/dds/config.hpp"
#include "transport/dds/links.hpp"
#include "transport/dds/port.hpp"

namespace swarm::transport::dds {
namespace {

using SteadyClock = std::chrono::steady_clock;
constexpr int kDomain = 22;  // below the ephemeral range, as every test's (docs/distributed.md)

// The robot (index 3, naming the hub) and the hub (index 0) as a role-scoped launch writes them;
// with `server`, as --discovery server writes them (the hub serves, the robot is its client).
NetworkConfig role(int index, bool server = false) {
  NetworkConfig net;
  if (server) net.fast_server_index = 0;
  net.multicast = false;
  net.participant_index = index;
  net.domain = kDomain;
  net.participants = 4;
  if (index == 0) {
    net.peer_indices = {1, 2, 3};
    net.fast_peer_indices = std::vector<int>{1};  // a Fast DDS hub names only hubs (depot-0 at 1)
  } else {
    net.peer_indices = {0};
    net.announce_s = leaf_announce_s(net.participants);
  }
  return net;
}

// In a child: a participant of `vendor` with `net`'s configuration; the hub exits 0 once it has
// matched the robot's Pose writer (1 after `limit_s`), the robot lives until killed.
[[noreturn]] void participant(Vendor vendor, const NetworkConfig& net, double limit_s) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("swarm-late-hub-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  export_config(write_config_files(dir.string(), net));
  PortSpec spec;
  spec.vendor = vendor;
  spec.domain = kDomain;
  const bool hub = net.participant_index == 0;
  spec.name = hub ? "hub" : "robot";
  (hub ? spec.read_pose : spec.write_pose) = true;
  auto port = make_port(spec);
  std::filesystem::remove_all(dir);
  const auto t0 = SteadyClock::now();
  while (std::chrono::duration<double>(SteadyClock::now() - t0).count() < limit_s) {
    if (hub && port->status().matched_writers > 0) std::_Exit(0);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::_Exit(hub ? 1 : 0);
}

// Forks `first` (a child that never returns), and `lead` later `second`: the seconds from the
// second's start until it exits 0 (negative: it exited otherwise). The first is killed then.
template <class First, class Second>
double second_done_s(First first, std::chrono::milliseconds lead, Second second) {
  const pid_t a = fork();
  if (a == 0) first();
  std::this_thread::sleep_for(lead);
  const auto t0 = SteadyClock::now();
  const pid_t b = fork();
  if (b == 0) second();
  int status = 0;
  waitpid(b, &status, 0);
  const double s = std::chrono::duration<double>(SteadyClock::now() - t0).count();
  kill(a, SIGKILL);
  waitpid(a, nullptr, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? s : -1;
}

// Seconds from the hub's start to its match with a robot that started (and announced) 3 s
// earlier; a negative value: no match within 20 s.
double late_hub_match_s(Vendor robot_vendor, Vendor hub_vendor, bool server = false) {
  return second_done_s([&] { participant(robot_vendor, role(3, server), 40); },
                       std::chrono::seconds(3),
                       [&] { participant(hub_vendor, role(0, server), 20); });
}

// What the launcher's role-scoped discovery writes: a robot repeats its announcement every 2 s
// (5 s beyond 64 participants); hubs keep the slow periods.
TEST(LateHub, LeavesAnnounceOftenHubsSlowly) {
  NetworkConfig leaf = role(3), hub = role(0);
  EXPECT_NE(cyclone_config_xml(leaf).find("<SPDPInterval>2 s</SPDPInterval>"), std::string::npos);
  EXPECT_NE(fast_profile_xml(leaf).find("<leaseAnnouncement><sec>2</sec>"), std::string::npos);
  leaf.participants = hub.participants = 200;
  leaf.announce_s = leaf_announce_s(leaf.participants);
  EXPECT_NE(cyclone_config_xml(leaf).find("<SPDPInterval>5 s</SPDPInterval>"), std::string::npos);
  EXPECT_NE(fast_profile_xml(leaf).find("<leaseAnnouncement><sec>5</sec>"), std::string::npos);
  EXPECT_NE(cyclone_config_xml(hub).find("<SPDPInterval>60 s</SPDPInterval>"), std::string::npos);
  EXPECT_NE(fast_profile_xml(hub).find("<leaseAnnouncement><sec>20</sec>"), std::string::npos);
}

TEST(LateHub, CycloneRobotFoundByALateFastDdsHub) {
  const double s = late_hub_match_s(Vendor::kCyclone, Vendor::kFast);
  EXPECT_GE(s, 0) << "no match within 20 s";
  EXPECT_LT(s, 5.0);
}

TEST(LateHub, FastDdsRobotFoundByALateFastDdsHub) {
  const double s = late_hub_match_s(Vendor::kFast, Vendor::kFast);
  EXPECT_GE(s, 0) << "no match within 20 s";
  EXPECT_LT(s, 5.0);
}

// A Discovery Server's client pings its server until it answers (clientAnnouncementPeriod), so a
// server that starts last still finds it.
TEST(LateHub, FastDdsClientFoundByALateDiscoveryServer) {
  const NetworkConfig client = role(3, true), server = role(0, true);
  const std::string port = std::to_string(discovery_port(server, kDomain, 0));
  EXPECT_NE(fast_profile_xml(client).find("<discoveryProtocol>CLIENT</discoveryProtocol>"),
            std::string::npos);
  EXPECT_NE(fast_profile_xml(client).find("<port>" + port + "</port>"), std::string::npos);
  EXPECT_EQ(fast_profile_xml(client).find("initialPeersList"), std::string::npos);
  EXPECT_NE(fast_profile_xml(server).find("<discoveryProtocol>SERVER</discoveryProtocol>"),
            std::string::npos);
  EXPECT_NE(fast_profile_xml(server).find("<prefix>"), std::string::npos);
  const double s = late_hub_match_s(Vendor::kFast, Vendor::kFast, true);
  EXPECT_GE(s, 0) << "no match within 20 s";
  EXPECT_LT(s, 5.0);
}

// In real time a depot's status hello is volatile: a robot that starts once the depot's hellos
// have backed off (0.3 s doubling up to 4.8 s here) must still hear one within 4 probe periods
// (1.2 s) of matching, not at the next backed-off hello (9.3 s after the depot's start, 4.5 s
// after the robot's). A Fast DDS depot often matches a Cyclone robot's reader a second before
// the reader matches it, losing its first hello: then it answers the robot's next probe.
constexpr auto kProbePeriod = std::chrono::milliseconds(300);

LinkConfig realtime_link(Vendor vendor) {
  LinkConfig c;
  c.vendor = vendor;
  c.domain = kDomain;
  c.mode = Mode::kRealtime;
  c.probe_period = kProbePeriod;
  return c;
}

// In a child: depot-0 (index 0) polls until killed; robot-0 (index 3) exits 0 once it has heard
// the depot on both radio topics (1 after `limit_s`).
[[noreturn]] void body(Vendor vendor, bool depot, double limit_s) {
  const NetworkConfig net = role(depot ? 0 : 3);
  const auto dir =
      std::filesystem::temp_directory_path() / ("swarm-late-robot-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  export_config(write_config_files(dir.string(), net));
  const BodyKey self = depot ? depot_key(0) : robot_key(0),
                peer = depot ? robot_key(0) : depot_key(0);
  DdsBodyLink link(self, realtime_link(vendor), {peer},
                   depot ? std::vector<BodyKey>{} : std::vector<BodyKey>{peer});
  std::filesystem::remove_all(dir);
  const auto t0 = SteadyClock::now();
  while (std::chrono::duration<double>(SteadyClock::now() - t0).count() < limit_s) {
    link.poll();
    if (!depot && link.heard_all_peers()) std::_Exit(0);
    // A depot pumps as a process does, only when something is due (a robot polls to time it).
    std::this_thread::sleep_for(depot ? link.until_due(std::chrono::milliseconds(250))
                                      : std::chrono::microseconds(10000));
  }
  std::_Exit(depot ? 0 : 1);
}

// Seconds from the robot's start until it has heard the depot, which started 4.8 s earlier (just
// after its 4.5 s hello); negative: not within 10 s.
double late_robot_hears_depot_s(Vendor robot_vendor, Vendor depot_vendor) {
  return second_done_s([&] { body(depot_vendor, true, 30); }, std::chrono::milliseconds(4800),
                       [&] { body(robot_vendor, false, 10); });
}

// A discovering body's pump sleeps until its next liveliness token (4/5 of a quarter lease) or
// probe (the backed-off spacing) is due, whichever is first, and never less than 1 ms.
TEST(Pump, ADiscoveringBodySleepsUntilItsNextTokenOrProbe) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("swarm-pump-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  export_config(write_config_files(dir.string(), role(3)));
  const auto ms = [](std::chrono::microseconds d) { return d.count() / 1000.0; };
  const std::chrono::microseconds cap = std::chrono::seconds(10);
  LinkConfig c = realtime_link(Vendor::kCyclone);
  c.liveliness_lease = std::chrono::seconds(1);  // a token every 200 ms, a probe every 300 ms
  DdsBodyLink tokens_first(robot_key(0), c, {depot_key(0)}, {depot_key(0)});
  tokens_first.poll();  // a token (next in 200 ms) and a probe (next in 300 ms) go out
  EXPECT_GT(ms(tokens_first.until_due(cap)), 150);
  EXPECT_LE(ms(tokens_first.until_due(cap)), 200);
  EXPECT_LE(ms(tokens_first.until_due(std::chrono::milliseconds(50))), 50);
  c.liveliness_lease = std::chrono::seconds(8);  // a token every 1.6 s: the probe comes first
  DdsBodyLink probes_first(robot_key(1), c, {depot_key(0)}, {depot_key(0)});
  probes_first.poll();
  EXPECT_GT(ms(probes_first.until_due(cap)), 250);
  EXPECT_LE(ms(probes_first.until_due(cap)), 300);
  std::filesystem::remove_all(dir);
}

TEST(LateRobot, CycloneRobotHearsABackedOffCycloneDepotWithinFourProbePeriodsOfMatching) {
  const double s = late_robot_hears_depot_s(Vendor::kCyclone, Vendor::kCyclone);
  EXPECT_GE(s, 0) << "not heard within 10 s";
  EXPECT_LT(s, 3.0) << "heard after " << s << " s";
}

TEST(LateRobot, FastDdsRobotHearsABackedOffFastDdsDepotWithinFourProbePeriodsOfMatching) {
  const double s = late_robot_hears_depot_s(Vendor::kFast, Vendor::kFast);
  EXPECT_GE(s, 0) << "not heard within 10 s";
  EXPECT_LT(s, 3.0) << "heard after " << s << " s";
}

TEST(LateRobot, CycloneRobotHearsABackedOffFastDdsDepotWithinFourProbePeriodsOfMatching) {
  const double s = late_robot_hears_depot_s(Vendor::kCyclone, Vendor::kFast);
  EXPECT_GE(s, 0) << "not heard within 10 s";
  EXPECT_LT(s, 3.0) << "heard after " << s << " s";
}

}  // namespace
}  // namespace swarm::transport::dds
