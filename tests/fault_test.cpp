// Faults: the schedule's syntax and checks, the world's accounting of dead bodies, robots that
// re-route from dead depots, the history checker, and whole in-process runs with faults.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "agent/live_depots.hpp"
#include "agent/robot_config.hpp"
#include "core/depot_news.hpp"
#include "core/fault_driver.hpp"
#include "core/faults.hpp"
#include "orchestrator/checker.hpp"
#include "orchestrator/engine.hpp"
#include "orchestrator/report.hpp"
#include "tests/world_helpers.hpp"
#include "world/world.hpp"

namespace swarm {
namespace {

std::string problems_of(const Scenario& s) {
  std::string all;
  for (const auto& p : validate(s)) all += p + "\n";
  return all;
}

TEST(FaultFlag, ParsesActionTargetAndSimulatedSeconds) {
  const auto f = parse_fault_flag("kill:depot-1@23");
  EXPECT_EQ(f.action(), "kill");
  EXPECT_EQ(f.target(), "depot-1");
  EXPECT_DOUBLE_EQ(f.at_s(), 23);
  const auto n = parse_fault_flag("netem:loss=10%,delay=50ms:all@0.5");
  EXPECT_EQ(n.action(), "netem");
  EXPECT_EQ(n.params(), "loss=10%,delay=50ms");
  EXPECT_EQ(n.target(), "all");
  EXPECT_DOUBLE_EQ(n.at_s(), 0.5);
}

TEST(FaultFlag, MalformedFlagsNameThemselves) {
  for (const char* bad : {"kill:depot-1", "kill@3", "kill:depot-1@soon", "kill:depot-1@"}) {
    try {
      parse_fault_flag(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const ScenarioError& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
}

TEST(FaultSchedule, ImpossibleFaultsAreErrorsNamingTheField) {
  Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/ch5-set1.yaml");
  auto add = [&](const std::string& flag) { *s.add_faults() = parse_fault_flag(flag); };
  add("explode:depot-1@3");
  add("kill:depot-9@3");
  add("kill:robot-24@3");
  add("cont:robot-carrying@3");
  add("kill:all@3");
  add("restart:world@3");
  add("netem:loss=200%:all@3");
  add("netem:speed=1:all@3");
  add("kill:depot-1@-1");
  add("kill:depot-1@99999");
  add("kill:depot-0@3");  // the only good one
  const std::string p = problems_of(s);
  EXPECT_NE(p.find("faults[0].action: 'explode'"), std::string::npos) << p;
  EXPECT_NE(p.find("faults[1].target: 'depot-9' does not exist (4 depots)"), std::string::npos)
      << p;
  EXPECT_NE(p.find("faults[2].target: 'robot-24' does not exist (24 robots)"), std::string::npos)
      << p;
  EXPECT_NE(p.find("faults[3].target: robot-carrying"), std::string::npos) << p;
  EXPECT_NE(p.find("faults[4].target: 'all' is only for netem and heal"), std::string::npos) << p;
  EXPECT_NE(p.find("faults[5].target: the world cannot be restarted"), std::string::npos) << p;
  EXPECT_NE(p.find("faults[6].params: 'loss=200%'"), std::string::npos) << p;
  EXPECT_NE(p.find("faults[7].params: unknown netem setting 'speed'"), std::string::npos) << p;
  EXPECT_NE(p.find("faults[8].at_s"), std::string::npos) << p;
  EXPECT_NE(p.find("faults[9].at_s: is after the run ends"), std::string::npos) << p;
  EXPECT_EQ(p.find("faults[10]"), std::string::npos) << p;
}

TEST(FaultSchedule, NetemSettingsBecomeTcArguments) {
  std::string error;
  const auto n = parse_netem("delay=50ms,jitter=5ms,loss=10%,duplicate=1%", error);
  ASSERT_TRUE(n) << error;
  EXPECT_EQ(n->tc_args(), "delay 50ms 5ms loss 10% duplicate 1%");
  EXPECT_FALSE(parse_netem("jitter=5ms", error));
  EXPECT_NE(error.find("jitter needs a delay"), std::string::npos);
}

// One rule for robot-carrying, in process and over processes (core/faults.hpp).
TEST(FaultTarget, RobotCarryingIsTheLowestCarrierThatMayBeFaulted) {
  const std::vector<std::uint32_t> carrying{2, 5, 9};
  EXPECT_EQ(resolve_carrying(carrying, [](std::uint32_t) { return true; }), 2u);
  // robot-2's process is already stopped: the next carrier takes the fault.
  EXPECT_EQ(resolve_carrying(carrying, [](std::uint32_t i) { return i != 2; }), 5u);
  EXPECT_FALSE(resolve_carrying(carrying, [](std::uint32_t) { return false; }));
  EXPECT_FALSE(resolve_carrying({}, [](std::uint32_t) { return true; }));  // it waits
}

// What a driver did, in order: "kill:robot-5@40" (the tick it was applied at).
struct RecordingSubject final : FaultSubject {
  std::vector<std::uint32_t> carriers;
  std::set<std::uint32_t> stopped;
  std::vector<std::string> applied;
  std::vector<std::uint32_t> carrying() const override { return carriers; }
  bool may_fault(std::uint32_t i) const override { return !stopped.count(i); }
  void apply(const FaultEvent& f, double tick) override {
    applied.push_back(std::string(fault_action_name(f.action)) + ":" + f.target.name() + "@" +
                      std::to_string(static_cast<int>(tick)));
  }
};

FaultEvent fault_at(const std::string& flag) {
  const scenario::Fault f = parse_fault_flag(flag);
  FaultEvent e;
  e.action = *parse_fault_action(f.action());
  e.target = *parse_fault_target(f.target());
  e.at_s = f.at_s();
  return e;
}

// One driver for the engine and the launcher (core/fault_driver.hpp): due at the first tick not
// before its time, in schedule order; robot-carrying waits for a carrier the subject accepts
// and holds up nothing behind it.
TEST(FaultDriver, AppliesWhatIsDueInOrderAndRobotCarryingWaitsAlone) {
  FaultDriver driver({fault_at("kill:robot-carrying@1"), fault_at("stop:depot-0@1.01"),
                      fault_at("kill:robot-1@2")},
                     20.0);
  RecordingSubject subject;
  EXPECT_EQ(driver.apply_due(19, subject), 0u);    // 1 s is tick 20
  EXPECT_EQ(driver.apply_due(20, subject), 0u);    // due, but nobody carries
  EXPECT_EQ(driver.apply_due(20.1, subject), 0u);  // a frozen clock counts on in fractions
  EXPECT_EQ(driver.apply_due(21, subject), 1u);    // 1.01 s rounds up to tick 21
  subject.carriers = {3, 5};
  subject.stopped = {3};  // robot-3's process is stopped: robot-5 takes it
  EXPECT_EQ(driver.apply_due(22, subject), 1u);
  EXPECT_EQ(driver.pending(), 1u);
  EXPECT_EQ(driver.apply_due(40, subject), 1u);
  EXPECT_EQ(driver.pending(), 0u);
  EXPECT_EQ(subject.applied,
            (std::vector<std::string>{"stop:depot-0@21", "kill:robot-5@22", "kill:robot-1@40"}));
}

TEST(LiveDepots, TheNearestLiveBeaconWinsAndAllDeadFallsBackToTheNearest) {
  SmallVec<Beacon, 4> beacons;
  beacons.push_back({1, {1, 0}, 0.25, true});
  beacons.push_back({0, {3, 0}, 0.25, true});
  agent::LiveDepots live(1.0, 64, 4, true);
  EXPECT_EQ(live.nearest(beacons)->depot, 1u);
  live.refused(1, 10);
  EXPECT_TRUE(live.down(1));
  EXPECT_EQ(live.nearest(beacons)->depot, 0u);
  live.refused(0, 11);
  EXPECT_EQ(live.nearest(beacons)->depot, 1u);
}

DepotStatus status_from(std::uint32_t depot) {
  DepotStatus d;
  d.depot = depot_key(depot);
  return d;
}

TEST(LiveDepots, ADepotSilentForTwoPeriodsToARobotNearItIsDeadUntilHeardAgain) {
  SmallVec<Beacon, 4> beacons;
  beacons.push_back({2, {0.5, 0}, 0.25, true});  // 0.5 m away: near (1 m)
  beacons.push_back({3, {5, 0}, 0.25, true});    // 5 m away: out of range, never judged
  agent::LiveDepots live(1.0, 64, 4, true);
  const Vec2 me{0, 0};
  const std::vector<DepotStatus> none, from2{status_from(2)};
  live.update(100, me, beacons, none);  // near depot 2 since tick 100
  live.update(163, me, beacons, none);
  EXPECT_FALSE(live.down(2)) << "63 ticks of silence is less than two periods";
  live.update(164, me, beacons, none);
  EXPECT_TRUE(live.down(2));
  EXPECT_FALSE(live.down(3)) << "a depot out of range says nothing by its silence";
  live.update(10000, me, beacons, none);
  EXPECT_FALSE(live.down(3));
  live.update(10001, me, beacons, from2);  // heard again: alive, and its silence starts over
  EXPECT_FALSE(live.down(2));
  live.update(10064, me, beacons, none);
  EXPECT_FALSE(live.down(2));
  live.update(10065, me, beacons, none);
  EXPECT_TRUE(live.down(2));
}

TEST(LiveDepots, LeavingTheDepotsRangeRestartsItsSilence) {
  SmallVec<Beacon, 4> beacons;
  beacons.push_back({2, {0.5, 0}, 0.25, true});
  agent::LiveDepots live(1.0, 64, 4, true);
  const std::vector<DepotStatus> none;
  live.update(0, {0, 0}, beacons, none);
  live.update(50, {0, 0}, beacons, none);
  live.update(51, {3, 0}, beacons, none);  // 2.5 m away: out of range
  live.update(52, {0, 0}, beacons, none);  // back: silent since 52 only
  live.update(115, {0, 0}, beacons, none);
  EXPECT_FALSE(live.down(2));
  live.update(116, {0, 0}, beacons, none);
  EXPECT_TRUE(live.down(2));
}

TEST(DepotNewsBoard, TheNewestEvidenceWinsAndADeathAndAReturnBothSpread) {
  DepotNewsBoard robot(4), depot(4), other(4);
  robot.alive(2, 100);
  robot.dead(2, 164);  // silent near it for two periods
  EXPECT_TRUE(robot.down(2));
  std::vector<DepotNews> told;
  robot.news(told);
  ASSERT_EQ(told.size(), 1u) << "only depots someone found dead are news";
  EXPECT_EQ(told[0].depot, 2u);
  EXPECT_EQ(told[0].tick, 164u);
  EXPECT_FALSE(told[0].alive);
  depot.alive(2, 150);  // it heard depot 2 before the death: older than the news
  depot.merge(told);
  EXPECT_TRUE(depot.down(2));
  depot.news(told);
  other.merge(told);
  EXPECT_TRUE(other.down(2)) << "heard second hand, at the next depot";
  other.alive(2, 400);  // restarted: heard again
  other.news(told);
  ASSERT_EQ(told.size(), 1u);
  EXPECT_TRUE(told[0].alive);
  depot.merge(told);
  EXPECT_FALSE(depot.down(2)) << "the return spreads like the death";
  depot.merge({{2, 300, false}});  // stale news of the death arrives late
  EXPECT_FALSE(depot.down(2));
  depot.merge({{9, 10, false}, {1, kHelloTick, false}});  // no such depot; a tick that would wrap
  depot.news(told);
  EXPECT_EQ(told.size(), 1u);
  EXPECT_FALSE(depot.down(1));
}

TEST(DepotNewsBoard, ARefusalAtTheTickOfAStatusIsDeath) {
  DepotNewsBoard b(2);
  b.alive(1, 50);
  b.dead(1, 50);
  EXPECT_TRUE(b.down(1));
}

TEST(DepotNewsBoard, WhatABodySeesItselfCountsWhateverTheDepotCountTold) {
  DepotNewsBoard b;  // built without the layout's depot count
  b.dead(3, 5);
  EXPECT_TRUE(b.down(3)) << "a refusal or a silence it saw itself";
  b.merge({{7, 9, false}});
  EXPECT_FALSE(b.down(7)) << "others' news of a depot it does not know";
}

TEST(LiveDepots, NewsHeardFromADepotTurnsARobotAwayOnlyWhenNewsIsOn) {
  SmallVec<Beacon, 4> beacons;
  beacons.push_back({0, {0.5, 0}, 0.25, true});
  beacons.push_back({1, {8, 0}, 0.25, true});  // far: its silence says nothing
  DepotStatus st = status_from(0);
  st.news = {{1, 90, false}};
  for (bool spread : {true, false}) {
    agent::LiveDepots live(1.0, 64, 2, spread);
    live.update(100, {0, 0}, beacons, {st});
    EXPECT_EQ(live.down(1), spread);
    std::vector<DepotNews> passed;
    live.news(passed);
    EXPECT_EQ(passed.size(), spread ? 1u : 0u);
  }
}

// --- the world's accounting -------------------------------------------------------------------

using world::testing::small_scenario;

TEST(WorldFaults, AKilledRobotDropsWhatItCarriesWhereItStands) {
  const Scenario s = small_scenario();
  Layout l = make_layout(s);
  world::World probe(s, l);
  const Vec2 r0 = probe.resources()[0].position;
  l.robots[0].position = r0 + Vec2(0.05, 0);
  world::World w(s, l, {.keep_event_lines = true});
  Command pick;
  pick.pickup = true;
  pick.resource = 0;
  std::vector<const Command*> cmds(w.bodies().size(), nullptr);
  cmds[0] = &pick;
  w.step(cmds);
  ASSERT_TRUE(w.carrying(0));
  w.set_alive(0, false, "killed");
  EXPECT_FALSE(w.carrying(0));
  EXPECT_EQ(w.resources()[0].state, world::ResourceState::kOnGround);
  EXPECT_NEAR((w.resources()[0].position - (r0 + Vec2(0.05, 0))).norm(), 0, 1e-9);
  // Its commands are ignored while it is dead: no pickup, no motion.
  const Vec2 before = w.robots()[0].position;
  Command go;
  go.linear_speed = 0.16;
  go.pickup = true;
  go.resource = 0;
  cmds[0] = &go;
  w.step(cmds);
  EXPECT_EQ(w.resources()[0].state, world::ResourceState::kOnGround);
  EXPECT_EQ(w.robots()[0].position, before);
  w.set_alive(0, true, "restarted");
  w.step(cmds);
  EXPECT_EQ(w.resources()[0].state, world::ResourceState::kCarried);
  EXPECT_EQ(w.metrics().deaths, 1u);
  EXPECT_EQ(w.metrics().rejoins, 1u);
  w.finish();
  const auto c = orchestrator::check_history(w.events().lines(), 32);
  EXPECT_TRUE(c.ok()) << orchestrator::to_json(c).dump();
  EXPECT_EQ(c.picked_up, 2u);
}

TEST(WorldFaults, ADeadDepotTakesNoDeliveryAndTheRobotKeepsItsLoad) {
  Scenario s = small_scenario();
  Layout l = make_layout(s);
  world::World probe(s, l);
  // Robot 0 starts beside resource 0, picks it up and drives into zone 0.
  const Vec2 zone = l.depots[0].position;
  Layout l2 = l;
  l2.robots[0].position = probe.resources()[0].position + Vec2(0.05, 0);
  world::World w2(s, l2);
  const std::size_t depot0 = w2.robot_count();
  Command pick;
  pick.pickup = true;
  pick.resource = 0;
  std::vector<const Command*> cmds(w2.bodies().size(), nullptr);
  cmds[0] = &pick;
  w2.step(cmds);
  ASSERT_TRUE(w2.carrying(0));
  // Drive it into zone 0, kill depot 0, drop.
  Command go;
  world::testing::drive_robot0(w2, zone, go, 20000);
  w2.set_alive(depot0, false, "killed");
  Command drop;
  drop.drop = true;
  cmds[0] = &drop;
  w2.step(cmds);
  EXPECT_TRUE(w2.carrying(0));
  EXPECT_EQ(w2.metrics().drops_refused, 1u);
  EXPECT_EQ(w2.metrics().resources_collected, 0u);
  w2.set_alive(depot0, true, "restarted");
  w2.step(cmds);
  EXPECT_FALSE(w2.carrying(0));
  EXPECT_EQ(w2.metrics().resources_collected, 1u);
}

// --- the history checker -----------------------------------------------------------------------

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(Checker, ASoundHistoryBalances) {
  const auto c = orchestrator::check_history(
      lines("0 place r0 1 1\n0 place r1 2 2\n0 place r2 3 3\n"
            "5 pickup robot-0 r0 1 1 c=0\n9 delivery robot-0 r0 depot-1\n"
            "10 pickup robot-1 r1 2 2 c=0\n12 fault_drop robot-1 r1 2 2\n"
            "13 pickup robot-0 r2 3 3 c=0\n"
            "20 end collected=1 placed=3 on_ground=1 carried=1 held=0\n"),
      32);
  EXPECT_TRUE(c.ok()) << orchestrator::to_json(c).dump();
  EXPECT_EQ(c.picked_up, 3u);
  EXPECT_EQ(c.delivered, 1u);
  EXPECT_EQ(c.on_ground, 1u);
  EXPECT_EQ(c.carried, 1u);
}

TEST(Checker, CountsLostAndDuplicatedResources) {
  // r1 vanishes (never let go of, but the robot picks up another); r0 is picked up twice.
  const auto c = orchestrator::check_history(
      lines("0 place r0 1 1\n0 place r1 2 2\n"
            "5 pickup robot-0 r0 1 1 c=0\n6 pickup robot-1 r0 1 1 c=0\n"
            "7 delivery robot-1 r0 depot-0\n"
            "8 end collected=1 placed=2 on_ground=1 carried=0 held=0\n"),
      32);
  EXPECT_FALSE(c.ok());
  EXPECT_GE(c.duplicated, 1u);
  EXPECT_FALSE(c.anomalies.empty());
  const auto lost = orchestrator::check_history(
      lines("0 place r0 1 1\n0 place r1 2 2\n8 end collected=0 placed=2 on_ground=2 carried=0 "
            "held=0\n"
            "0 place r2 1 1\n"),  // placed after the end line: the world never counted it
      32);
  EXPECT_FALSE(lost.ok());
  const auto unfinished = orchestrator::check_history(lines("0 place r0 1 1\n"), 32);
  EXPECT_FALSE(unfinished.ended);
  EXPECT_FALSE(unfinished.ok());
}

TEST(Checker, ReRoutingRunsFromTheKillToTheLastRobotTurningAway) {
  const auto c = orchestrator::check_history(
      lines("0 place r0 1 1\n"
            "10 heading robot-0 depot-1\n12 heading robot-1 depot-1\n"
            "14 heading robot-2 depot-0\n"
            "32 fault kill depot-1\n"
            "40 heading robot-3 depot-1\n"  // chose it after the kill
            "64 heading robot-0 depot-0\n80 heading robot-1 none\n"
            "96 heading robot-3 depot-0\n"
            "200 end collected=0 placed=1 on_ground=1 carried=0 held=0\n"),
      32);
  EXPECT_TRUE(c.ok());
  EXPECT_EQ(c.reroutes, 3u);
  EXPECT_EQ(c.reroutes_unfinished, 0u);
  EXPECT_DOUBLE_EQ(c.max_reroute_s, (96 - 32) / 32.0);
}

TEST(Checker, ARobotStillHeadingForADepotThatRejoinedOutlastedItsDeath) {
  const auto c = orchestrator::check_history(
      lines("0 place r0 1 1\n"
            "10 heading robot-0 depot-1\n12 heading robot-1 depot-2\n"
            "32 fault stop depot-1\n33 fault kill depot-2\n"
            "40 refused robot-1 r0 depot-2\n50 refused robot-1 r0 depot-2\n"
            "64 rejoin depot-1 continued\n"
            "200 end collected=0 placed=1 on_ground=1 carried=0 held=0\n"),
      32);
  EXPECT_EQ(c.reroutes, 2u);
  EXPECT_EQ(c.reroutes_outlasted, 1u);   // robot-0: depot-1 came back first
  EXPECT_EQ(c.reroutes_unfinished, 1u);  // robot-1: depot-2 stayed dead
  EXPECT_EQ(c.refusals, 2u);
  EXPECT_EQ(c.repeat_refusals, 1u);  // robot-1 did not learn from the first
  EXPECT_DOUBLE_EQ(c.max_reroute_s, (200 - 33) / 32.0);
}

// --- whole runs in process --------------------------------------------------------------------

// The first fields of an event-log line: "<tick> <kind> <who> <what> ...".
struct EventLine {
  std::uint64_t tick = 0;
  std::string kind, who, what;
};
EventLine parse_event(const std::string& line) {
  EventLine e;
  std::istringstream in(line);
  in >> e.tick >> e.kind >> e.who >> e.what;
  return e;
}

// The checker agrees with the world, and nothing was lost or duplicated.
void expect_conserved(const orchestrator::HistoryCheck& c) {
  EXPECT_TRUE(c.ok()) << orchestrator::to_json(c).dump();
  EXPECT_EQ(c.lost, 0u);
  EXPECT_EQ(c.duplicated, 0u);
}

Scenario ch5_with_faults() {
  Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/ch5-set1.yaml");
  s.mutable_stop()->set_duration_s(240);
  for (const char* f :
       {"kill:depot-1@40", "kill:robot-carrying@50", "kill:depot-3@70", "stop:depot-2@80",
        "cont:depot-2@95", "restart:depot-0@120", "stop:robot-5@60", "cont:robot-5@75"})
    *s.add_faults() = parse_fault_flag(f);
  return s;
}

// Issue 26: a restart of a body killed before is a new process that rejoins (it once did nothing).
TEST(EngineFaults, AKilledDepotAndRobotRestartedLaterRejoinAndWork) {
  Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/ch5-small.yaml");
  s.mutable_stop()->set_duration_s(150);
  for (const char* f :
       {"kill:depot-0@17", "kill:robot-1@20", "restart:depot-0@70", "restart:robot-1@72"})
    *s.add_faults() = parse_fault_flag(f);
  const auto r = orchestrator::run_in_process(s, {.keep_event_lines = true});
  ASSERT_TRUE(r.check);
  expect_conserved(*r.check);
  EXPECT_EQ(r.check->deaths, 2u);
  EXPECT_EQ(r.check->rejoins, 2u);
  const double hz = s.timing().tick_rate_hz();
  double depot_back = -1, robot_back = -1;
  bool robot_picks_after = false;
  for (const auto& line : r.event_lines) {
    const auto [tick, kind, who, what] = parse_event(line);
    if (kind == "rejoin" && who == "depot-0") depot_back = tick / hz;
    if (kind == "rejoin" && who == "robot-1") robot_back = tick / hz;
    if (kind == "pickup" && who == "robot-1" && robot_back > 0) robot_picks_after = true;
  }
  // Back two leases after the restart, as from a live process.
  EXPECT_NEAR(depot_back, 70 + 2 * s.radio().liveliness_lease_s(), 0.1);
  EXPECT_NEAR(robot_back, 72 + 2 * s.radio().liveliness_lease_s(), 0.1);
  EXPECT_TRUE(robot_picks_after) << "the restarted robot forages again";
}

TEST(EngineFaults, DeadDepotsLoseNothingAndEveryRobotHeadingForOneTurnsAway) {
  const Scenario s = ch5_with_faults();
  const auto r = orchestrator::run_in_process(s, {.keep_event_lines = true});
  ASSERT_TRUE(r.check);
  const auto& c = *r.check;
  expect_conserved(c);
  EXPECT_EQ(c.faults, 8u);
  EXPECT_GT(c.reroutes, 0u) << "no robot was heading for a killed depot: the test shows nothing";
  // A robot that heads for a dead depot learns of its death only near it: one still on its way at
  // the end must have set out less than a crossing of the arena and two silent status periods
  // before (robot-13, seed 1, set out 1.7 s before the end).
  const double hz = s.timing().tick_rate_hz();
  const double crossing_s =
      std::hypot(s.arena().width_m(), s.arena().height_m()) / s.robots().forward_speed_mps() +
      2 * s.radio().depot_status_period_s();
  std::map<std::string, std::pair<std::string, double>> heading;  // robot -> (depot, since)
  std::set<std::string> dead;
  double end_s = 0;
  for (const auto& line : r.event_lines) {
    const auto [tick, kind, who, what] = parse_event(line);
    if (kind == "heading" && (heading.count(who) == 0 || heading[who].first != what))
      heading[who] = {what, tick / hz};
    if (kind == "death") dead.insert(who);
    if (kind == "rejoin") dead.erase(who);
    if (kind == "end") end_s = tick / hz;
  }
  std::uint32_t on_the_way = 0;
  for (const auto& [robot, h] : heading)
    if (dead.count(h.first) && !dead.count(robot)) {
      ++on_the_way;
      EXPECT_LT(end_s - h.second, crossing_s) << robot << " still heads for dead " << h.first;
    }
  EXPECT_EQ(c.reroutes_unfinished, on_the_way);
  // depot-2 (stopped 80-95 s) and depot-0 (restarted at 120 s) came back before some robots
  // heading for them came near: those needed no turn.
  EXPECT_GT(c.reroutes_outlasted, 0u);
  EXPECT_EQ(c.repeat_refusals, 0u) << "a robot refused by a dead depot went back to it";
  EXPECT_GT(r.metrics.resources_collected, 0u);
  EXPECT_EQ(r.metrics.deaths, 6u);   // depot-1, the carrier, depot-3, depot-2, depot-0, robot-5
  EXPECT_EQ(r.metrics.rejoins, 3u);  // depot-2 (cont), depot-0 (restart), robot-5 (cont)
  // No delivery reaches depot-1 after its death; one dropped load where the carrier died.
  bool dead1 = false, fault_drop = false;
  for (const auto& line : r.event_lines) {
    if (line.find(" death depot-1 ") != std::string::npos) dead1 = true;
    if (dead1 && line.find(" delivery ") != std::string::npos) {
      EXPECT_EQ(line.find("depot-1"), std::string::npos) << line;
    }
    if (line.find(" fault_drop ") != std::string::npos) fault_drop = true;
  }
  EXPECT_TRUE(dead1);
  EXPECT_TRUE(fault_drop);
  const auto j = orchestrator::summary_json(r);
  EXPECT_EQ(j["resources_lost"], 0);
  EXPECT_EQ(j["faults"].size(), 8u);
  EXPECT_TRUE(j.contains("max_reroute_s"));
}

// Issue 26: robots once learned of a dead depot only by going there. With radio.depot_news
// (the default) depots and robots pass on what they know, so fewer robots set out for a depot
// already dead and less time goes to such trips. ch. 5 set 1, seed 1, 3 of 4 depots killed (the
// times docs/faults.md draws for seed 1), run to its stop: 88% collected.
TEST(EngineFaults, NewsOfDeadDepotsSpreadsAndSavesTrips) {
  Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/ch5-set1.yaml");
  for (const char* f : {"kill:depot-1@45.5", "kill:depot-2@69.5", "kill:depot-0@64.9"})
    *s.add_faults() = parse_fault_flag(f);
  Scenario deaf = s;
  deaf.mutable_radio()->set_depot_news(false);
  const auto on = orchestrator::run_in_process(s), off = orchestrator::run_in_process(deaf);
  ASSERT_TRUE(on.check && off.check);
  expect_conserved(*on.check);
  expect_conserved(*off.check);
  // Measured: 19 against 50 robots setting out for a dead depot, 511 against 1,178 robot-seconds
  // on such trips, the last turn 420 s against 1,372 s after the kill.
  EXPECT_LT(on.check->chose_dead, off.check->chose_dead / 2);
  EXPECT_LT(on.check->wasted_trip_s, 0.6 * off.check->wasted_trip_s);
  EXPECT_LT(on.check->max_reroute_s, off.check->max_reroute_s / 2);
  EXPECT_EQ(on.check->repeat_refusals, 0u);
}

// A restarted depot takes deliveries again, though robots had passed on the news of its death
// (that the news of the return spreads as well: DepotNewsBoard's test above).
TEST(EngineFaults, ARestartedDepotIsNewsToo) {
  Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/ch5-set1.yaml");
  s.mutable_stop()->set_duration_s(500);
  s.mutable_stop()->set_collected_fraction(0);
  for (const char* f : {"kill:depot-1@40", "restart:depot-1@200"})
    *s.add_faults() = parse_fault_flag(f);
  const auto r = orchestrator::run_in_process(s, {.keep_event_lines = true});
  ASSERT_TRUE(r.check);
  expect_conserved(*r.check);
  bool back = false;
  std::uint32_t after = 0;
  for (const auto& line : r.event_lines) {
    const auto [tick, kind, who, what] = parse_event(line);
    if (kind == "rejoin" && who == "depot-1") back = true;
    if (back && kind == "delivery" && line.find("depot-1") != std::string::npos) ++after;
  }
  EXPECT_TRUE(back);
  EXPECT_GT(after, 10u) << "robots kept taking the restarted depot for dead";
}

// The middle of depot-1's first trip away to the centre (closed) after 60 s, in s, from a run
// without faults: the fault below must strike while it is away, whatever the rules make of its
// timetable.
double first_trip_away(const Scenario& s) {
  const auto r = orchestrator::run_in_process(s, {.keep_event_lines = true});
  const double hz = s.timing().tick_rate_hz();
  double closed_s = -1;
  for (const auto& line : r.event_lines) {
    const auto [tick, kind, who, what] = parse_event(line);
    if (who != "depot-1" || tick / hz < 60) continue;
    if (kind == "depot_closed") closed_s = tick / hz;
    if (kind == "depot_open" && closed_s >= 0) return (closed_s + tick / hz) / 2;
  }
  return -1;
}

// mpfa_central: depot-1 is killed while away at the central depot (closed); its beacon stays
// closed. A forager heading for it waits, but not past the longest trip a depot makes
// (RobotConfig::closed_patience_ticks, 177 s here): then it takes it for dead and goes to the
// nearest other depot. A robot that never came near it learns this only by waiting, so robots
// keep heading for it now and then; each must turn away within its own patience. Before that
// rule, 8 were still waiting at 400 s.
TEST(EngineFaults, ForagersOfADepotThatDiesAwayAtTheCentreStopWaitingForIt) {
  Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/ch5-set1.yaml");
  s.set_algorithm(scenario::MPFA_CENTRAL);
  s.mutable_stop()->set_duration_s(400);
  const double away_s = first_trip_away(s);
  ASSERT_GT(away_s, 0) << "depot-1 never left for the centre after 60 s";
  *s.add_faults() = parse_fault_flag("kill:depot-1@" + std::to_string(static_cast<int>(away_s)));
  const auto r = orchestrator::run_in_process(s, {.keep_event_lines = true});
  ASSERT_TRUE(r.check);
  const auto& c = *r.check;
  expect_conserved(c);
  EXPECT_GT(c.reroutes, 0u) << "no robot was heading for the dead depot: the test shows nothing";
  const double hz = s.timing().tick_rate_hz();
  const double patience_s = agent::robot_config(s).closed_patience_ticks / hz;
  // It died closed (no depot_open of depot-1 between its last depot_closed and its death), and
  // every wait for it that outlasts its death ends within the patience (counted from when it was
  // both closed and the robot's goal), or is cut by the end of the run.
  bool closed = false, died_closed = false;
  double closed_s = 0, death_s = -1, end_s = 0;
  std::map<std::string, double> heading_since;  // robot -> when it headed for depot-1
  int waits = 0;
  auto judge = [&](const std::string& who, double since, double until, const char* what) {
    if (death_s < 0) return;  // turned away before the death: not this test's business
    ++waits;
    EXPECT_LE(until - std::max(since, closed_s), patience_s + 1) << who << what << since << " s";
  };
  for (const auto& line : r.event_lines) {
    const auto [tick, kind, who, what] = parse_event(line);
    const double t = tick / hz;
    if (kind == "depot_closed" && who == "depot-1") {
      closed = true;
      closed_s = t;
    }
    if (kind == "depot_open" && who == "depot-1") closed = false;
    if (kind == "death" && who == "depot-1") {
      died_closed = closed;
      death_s = t;
    }
    if (kind == "end") end_s = t;
    if (kind != "heading") continue;
    if (auto h = heading_since.find(who); h != heading_since.end()) {
      judge(who, h->second, t, " waited for the dead depot from ");
      heading_since.erase(h);
    }
    if (what == "depot-1") heading_since[who] = t;
  }
  for (const auto& [who, since] : heading_since)
    judge(who, since, end_s, " still waits at the end, since ");
  EXPECT_TRUE(died_closed) << "depot-1 was not away when it died: move the fault";
  EXPECT_GT(waits, 0) << "no forager headed for depot-1 after its death: the test shows nothing";
}

TEST(EngineFaults, SameFaultsSameSeedSameHistory) {
  const Scenario s = ch5_with_faults();
  const auto a = orchestrator::run_in_process(s), b = orchestrator::run_in_process(s);
  EXPECT_EQ(a.metrics.event_log_sha256, b.metrics.event_log_sha256);
  Scenario none = s;
  none.clear_faults();
  EXPECT_NE(orchestrator::run_in_process(none).metrics.event_log_sha256,
            a.metrics.event_log_sha256);
}

TEST(EngineFaults, NetworkAndWorldFaultsNeedALaunch) {
  Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/ch5-small.yaml");
  *s.add_faults() = parse_fault_flag("netem:loss=10%:all@1");
  *s.add_faults() = parse_fault_flag("stop:world@2");
  try {
    orchestrator::run_in_process(s);
    ADD_FAILURE() << "ran";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("netem"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("stop:world@2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace swarm
