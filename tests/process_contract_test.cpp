// The launcher/process contract: ProcessArgs written by the launcher read back the same by each
// process main, and the records processes hand back (the world's clock, the bodies' counters,
// the live records).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "transport/dds/named_network.hpp"
#include "transport/dds/process_args.hpp"
#include "transport/dds/process_records.hpp"

namespace dds = swarm::transport::dds;
using dds::ProcessArgs;
using dds::Role;

namespace {

// Every field of the role set away from its default.
ProcessArgs unusual(Role r) {
  ProcessArgs a = ProcessArgs::of(r);
  a.vendor = dds::Vendor::kFast;
  a.domain = 17;
  a.log_level = dds::LogLevel::kDebug;
  a.log_file = "/tmp/run dir/a log.txt";  // spaces survive: argv, not a shell line
  a.security_dir = "/tmp/run/security/x";
  if (r != Role::kWorld) a.counters = "/tmp/run/x.counters.json";
  if (r == Role::kRogue) {
    a.robots = 24;
    a.depots = 4;
    a.seconds = 12.5;
    a.rate = 0.1;  // not exact in binary: must still read back bit for bit
    a.stolen_robot = 3;
    return a;
  }
  a.scenario = "/tmp/run/scenario.yaml";
  a.mode = dds::Mode::kRealtime;
  a.repair_ms = 20;
  a.ready_timeout_s = 150;
  a.live = "/tmp/run/x.live.json";
  a.network = "/etc/swarm/network.json";
  if (r == Role::kWorld) {
    a.result = "/tmp/run/result.json";
    a.events = "/tmp/run/events.log";
    a.clock_fd = 3;
    a.live_frames = true;
    a.frames = "/tmp/run/frames.jsonl";
    a.realtime_priority = 10;
    a.stall_timeout_s = 2.0 / 3.0;
  } else {
    a.index = 23;
  }
  return a;
}

bool has(const std::vector<std::string>& argv, const std::string& flag) {
  return std::find(argv.begin(), argv.end(), flag) != argv.end();
}

}  // namespace

TEST(ProcessArgs, EveryRoleReadsBackWhatTheLauncherWrote) {
  for (Role r : {Role::kWorld, Role::kRobot, Role::kDepot, Role::kRogue}) {
    const ProcessArgs a = unusual(r);
    EXPECT_EQ(ProcessArgs::parse(r, a.to_argv()), a) << dds::executable_of(r);
    EXPECT_NE(a, ProcessArgs::of(r)) << "the test must move fields off their defaults";
    const ProcessArgs d = ProcessArgs::of(r);  // defaults too (a compose file writes them)
    if (r == Role::kRogue) continue;           // the rogue's domain is required
    ProcessArgs with_scenario = d;
    with_scenario.scenario = "s.yaml";
    if (r == Role::kWorld) with_scenario.result = "r.json";
    EXPECT_EQ(ProcessArgs::parse(r, with_scenario.to_argv()), with_scenario);
  }
}

TEST(ProcessArgs, EachRoleWritesOnlyItsOwnFlags) {
  const auto world = unusual(Role::kWorld).to_argv();
  const auto robot = unusual(Role::kRobot).to_argv();
  const auto rogue = unusual(Role::kRogue).to_argv();
  EXPECT_TRUE(has(world, "--clock-fd"));
  EXPECT_FALSE(has(world, "--index"));
  EXPECT_FALSE(has(world, "--counters"));
  EXPECT_TRUE(has(robot, "--index"));
  EXPECT_FALSE(has(robot, "--result"));
  EXPECT_FALSE(has(rogue, "--scenario"));
  EXPECT_TRUE(has(rogue, "--robots"));
  // A flag of another role is refused, not ignored.
  auto robot_with_result = robot;
  robot_with_result.insert(robot_with_result.end(), {"--result", "x.json"});
  EXPECT_THROW(ProcessArgs::parse(Role::kRobot, robot_with_result), CLI::ParseError);
}

TEST(ProcessArgs, BadValuesAreRefusedByName) {
  auto argv = unusual(Role::kRobot).to_argv();
  auto bad = argv;
  *(std::find(bad.begin(), bad.end(), "--vendor") + 1) = "opendds";
  try {
    ProcessArgs::parse(Role::kRobot, bad);
    FAIL() << "an unknown vendor was accepted";
  } catch (const CLI::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("opendds"), std::string::npos) << e.what();
  }
  bad = argv;
  *(std::find(bad.begin(), bad.end(), "--repair-ms") + 1) = "0";
  EXPECT_THROW(ProcessArgs::parse(Role::kRobot, bad), CLI::ParseError);
  bad = argv;
  bad.erase(std::find(bad.begin(), bad.end(), "--index"),
            std::find(bad.begin(), bad.end(), "--index") + 2);
  EXPECT_THROW(ProcessArgs::parse(Role::kRobot, bad), CLI::ParseError);  // --index is required
}

TEST(ClockRecord, LinesReadBackAndAnythingElseIsIgnored) {
  const dds::ClockRecord r{4096, {0, 5, 23}};
  const std::string line = dds::to_line(r);
  ASSERT_EQ(line.back(), '\n');
  EXPECT_EQ(dds::clock_record(line.substr(0, line.size() - 1)), r);
  EXPECT_FALSE(dds::clock_record("tick 4 carrying 1 2"));  // the old text form
  EXPECT_FALSE(dds::clock_record("{\"tick\": -1, \"carrying\": []}"));
  EXPECT_FALSE(dds::clock_record("{\"tick\": 4, \"carrying\": [\"robot-1\"]}"));
  EXPECT_FALSE(dds::clock_record(""));
}

TEST(ClockRecord, TheReaderTakesLinesSplitAcrossReads) {
  int fds[2];
  ASSERT_EQ(pipe2(fds, O_NONBLOCK), 0);
  dds::ClockReader reader(fds[0]);
  const std::string a = dds::to_line({8, {1}}), b = dds::to_line({12, {}});
  const std::string both = a + b;
  ASSERT_EQ(write(fds[1], both.data(), a.size() + 3), static_cast<ssize_t>(a.size() + 3));
  reader.read();
  EXPECT_EQ(reader.latest(), (dds::ClockRecord{8, {1}}));  // the second line is not complete
  ASSERT_EQ(write(fds[1], both.data() + a.size() + 3, b.size() - 3),
            static_cast<ssize_t>(b.size() - 3));
  reader.read();
  EXPECT_EQ(reader.latest().tick, 12u);
  EXPECT_TRUE(reader.latest().carrying.empty());
  reader.close();
  close(fds[1]);
}

// The world's pipe never blocks it: a live frame the pipe cannot take now is dropped (the next
// one is then whole), a clock record waits, and the launcher's reader hands frames on in order.
TEST(RecordPipe, DropsFramesWhilePendingKeepsClockRecordsAndTheReaderSplitsThem) {
  int fds[2];
  ASSERT_EQ(pipe2(fds, 0), 0);
  dds::RecordPipe pipe(fds[1]);
  const int holds = fcntl(fds[1], F_GETPIPE_SZ);
  const std::string frame = "{\"t\":1," + std::string(holds * 7 / 10, ' ') + "}\n";
  EXPECT_TRUE(pipe.send(frame, true));
  EXPECT_TRUE(pipe.send(frame, true));                     // part of it waits: the pipe is full
  EXPECT_FALSE(pipe.send(frame, true));                    // something waits: a frame is dropped
  EXPECT_TRUE(pipe.send(dds::to_line({40, {2}}), false));  // a clock record waits its turn
  std::vector<std::string> others;
  fcntl(fds[0], F_SETFL, O_NONBLOCK);
  dds::ClockReader reader(fds[0], [&](const std::string& l) { others.push_back(l); });
  for (int k = 0; k < 4; ++k) {
    reader.read();
    EXPECT_TRUE(pipe.send("", false));  // flushes what waits
  }
  reader.read();
  EXPECT_EQ(others.size(), 2u);
  EXPECT_EQ(reader.latest(), (dds::ClockRecord{40, {2}}));
  reader.close();
  close(fds[1]);
}

TEST(BodyCounters, ReadBackAndMalformedOnesSayWhatIsWrong) {
  dds::BodyCounters c;
  c.body = "depot-3";
  c.rejected.forged = 1;
  c.rejected.invalid = 2;
  c.rejected.unknown = 3;
  c.rejected.out_of_time = 4;
  c.rejected.before_rebind = 5;
  c.sent = 6;
  c.rounds = 7;
  c.matched_readers = 3;
  c.samples_read = 18;
  c.denied_endpoints = 2;
  c.received = {8, 0, 9, 10, 0, 0};
  c.published = {0, 11, 12, 13, 14, 15};
  c.ticks_acted = 16;
  c.ticks_skipped = 17;
  EXPECT_EQ(dds::body_counters(dds::to_json(c)), c);
  dds::TopicCounts sum = c.received;
  sum += c.published;
  EXPECT_EQ(sum, (dds::TopicCounts{8, 11, 21, 23, 14, 15}));
  try {
    dds::body_counters("{\"body\": \"robot-1\", \"rejected\": {\"forged\": 1}}");
    FAIL() << "counters without every reason were accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("invalid"), std::string::npos) << e.what();
  }
  EXPECT_THROW(dds::body_counters("robot-1: rejected forged=1"), std::runtime_error);
}

// A live record reads back; the file is replaced whole, at most once a period; a missing or
// garbled file is no record.
TEST(LiveRecord, ReadsBackReplacedWholeAtMostOnceAPeriod) {
  const std::string path = testing::TempDir() + "swarm-live-" + std::to_string(getpid()) + ".json";
  dds::LiveRecord r;
  r.process = "depot-1";
  r.tick = 640;
  r.received = {8, 0, 9, 10, 0, 0};
  r.published = {0, 11, 12, 13, 14, 15};
  r.pheromones = {{{1.5, -2.25}, 0.75, 4}, {{0, 3}, 0.125, 1}};
  dds::LiveWriter writer(path, std::chrono::hours(1));
  EXPECT_TRUE(writer.due());
  ASSERT_TRUE(writer.write(r));
  EXPECT_FALSE(writer.due());  // within its period
  const auto back = dds::read_live(path);
  ASSERT_TRUE(back.has_value());
  EXPECT_GT(back->monotonic_ms, 0);  // stamped as written
  r.monotonic_ms = back->monotonic_ms;
  EXPECT_EQ(*back, r);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));  // renamed into place
  std::ofstream(path) << "{\"process\": \"depot-1\", \"tick\":";
  EXPECT_FALSE(dds::read_live(path).has_value());
  EXPECT_THROW(dds::live_record("{\"process\": \"depot-1\"}"), std::runtime_error);
  std::filesystem::remove(path);
  EXPECT_FALSE(dds::read_live(path).has_value());
  EXPECT_FALSE(dds::LiveWriter("").due());  // no file: never due
}

// The scenario's security block becomes the governance; a topic not the swarm's is refused.
TEST(GovernanceRules, TheScenarioSetsEachTopicsProtectionAndNamesABadTopic) {
  const swarm::Scenario s = swarm::parse_scenario_yaml(R"(security:
  data_protection: sign
  topics:
    - {topic: swarm_pose, protection: none}
    - {topic: "swarm_sense_*", protection: encrypt}
)",
                                                       "test");
  const dds::GovernanceRules g = dds::governance_rules(s, 7);
  EXPECT_EQ(g.domain, 7);
  EXPECT_EQ(g.data, dds::Protection::kSign);
  ASSERT_EQ(g.topics.size(), 2u);
  EXPECT_EQ(g.topics[0], std::make_pair(std::string("swarm_pose"), dds::Protection::kNone));
  EXPECT_EQ(g.topics[1].second, dds::Protection::kEncrypt);
  const std::string xml = dds::governance_xml(g);
  EXPECT_NE(xml.find("<topic_expression>swarm_pose</topic_expression>"), std::string::npos);
  EXPECT_EQ(dds::governance_rules(swarm::default_scenario(), 0).data, dds::Protection::kEncrypt);
  const swarm::Scenario bad = swarm::parse_scenario_yaml(R"(security:
  topics:
    - {topic: swarm_posee, protection: none}
    - {topic: swarm_clock, protection: sign}
    - {topic: swarm_clock, protection: none}
)",
                                                         "test");
  try {
    dds::governance_rules(bad, 0);
    FAIL() << "a topic not the swarm's was accepted";
  } catch (const swarm::ScenarioError& e) {
    ASSERT_EQ(e.problems().size(), 2u) << e.what();
    EXPECT_NE(e.problems()[0].find("topics[0].topic: 'swarm_posee' is not a topic"),
              std::string::npos)
        << e.what();
    EXPECT_NE(e.problems()[1].find("'swarm_clock' is named twice"), std::string::npos) << e.what();
  }
}

namespace {

dds::NamedNetwork stack_of_two_hubs() {
  dds::NamedNetwork n;
  n.subnet = "127.0.0.0/8";
  n.hubs = {"world", "depot-0"};
  n.robots = {"robot-0", "robot-1"};
  return n;
}

}  // namespace

TEST(NamedNetwork, ReadsBackAndAMalformedFileSaysWhatIsWrong) {
  auto n = stack_of_two_hubs();
  n.secure = true;
  const auto back = dds::named_network_from_json(dds::to_json_text(n));
  EXPECT_EQ(back.subnet, n.subnet);
  EXPECT_EQ(back.hubs, n.hubs);
  EXPECT_EQ(back.robots, n.robots);
  EXPECT_TRUE(back.secure);
  auto refused = [](const std::string& text, const std::string& named) {
    try {
      dds::named_network_from_json(text);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(named), std::string::npos) << e.what();
    }
  };
  refused("[1]", "not a JSON object");
  refused(R"({"hubs": ["world"], "robots": []})", "subnet");
  refused(R"({"subnet": "10.0.0.0/33", "hubs": ["world"], "robots": []})", "10.0.0.0/33");
  refused(R"({"subnet": "10.0.0/16", "hubs": ["world"], "robots": []})", "10.0.0/16");
  refused(R"({"subnet": "10.0.0.0/16", "hubs": [], "robots": []})", "'hubs' is empty");
  refused(R"({"subnet": "10.0.0.0/16", "hubs": ["world"], "robots": [""]})", "'robots'");
  EXPECT_EQ(dds::subnet_bits("10.213.0.0/16"), 16);
}

// As the launcher scopes discovery: robots name the hubs, Cyclone hubs everyone, Fast DDS hubs
// the other hubs only (or everyone when they are the only hub).
TEST(NamedNetwork, EachRoleNamesThePeersTheLauncherWouldGiveIt) {
  const auto n = stack_of_two_hubs();
  using V = std::vector<std::string>;
  EXPECT_EQ(dds::peers_of(n, Role::kRobot, dds::Vendor::kCyclone, "robot-0"),
            (V{"world", "depot-0"}));
  EXPECT_EQ(dds::peers_of(n, Role::kDepot, dds::Vendor::kCyclone, "depot-0"),
            (V{"world", "robot-0", "robot-1"}));
  EXPECT_EQ(dds::peers_of(n, Role::kWorld, dds::Vendor::kFast, "world"), (V{"depot-0"}));
  auto alone = n;
  alone.hubs = {"world"};
  EXPECT_EQ(dds::peers_of(alone, Role::kWorld, dds::Vendor::kFast, "world"),
            (V{"robot-0", "robot-1"}));
}

TEST(NamedNetwork, FindsItsOwnAddressByTheSubnetAndWaitsForNamesThatDoNotResolve) {
  EXPECT_EQ(dds::address_in_subnet("127.0.0.0/8"), "127.0.0.1");
  EXPECT_EQ(dds::address_in_subnet("240.0.0.0/8"), "");  // reserved: no interface has it
  const auto t0 = std::chrono::steady_clock::now();
  const auto r =
      dds::resolve_names({"localhost", "no-such-body.invalid"}, std::chrono::milliseconds(1200));
  EXPECT_GE(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(1000));
  EXPECT_EQ(r.addresses, std::vector<std::string>{"127.0.0.1"});
  EXPECT_EQ(r.missing, std::vector<std::string>{"no-such-body.invalid"});

  auto n = stack_of_two_hubs();
  n.hubs = {"localhost"};
  n.robots = {"localhost", "localhost"};
  const auto robot = dds::resolve_network(n, Role::kRobot, dds::Vendor::kFast, "robot-0",
                                          std::chrono::milliseconds(100));
  EXPECT_EQ(robot.interface_address, "127.0.0.1");
  EXPECT_FALSE(robot.multicast);
  EXPECT_EQ(robot.unicast_peers, std::vector<std::string>{"127.0.0.1"});
  EXPECT_EQ(robot.participants, 3);
  EXPECT_GT(robot.announce_s, 0) << "a leaf repeats its announcement: no Fast DDS hub names it";
  n.subnet = "240.0.0.0/8";
  EXPECT_THROW(dds::resolve_network(n, Role::kWorld, dds::Vendor::kCyclone, "world",
                                    std::chrono::milliseconds(100)),
               std::runtime_error);
}
