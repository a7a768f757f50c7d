// The world server's loop (world/server.hpp) over the in-process Bus with real robots and depots:
// it agrees with the engine bit for bit, waits for and buries the silent, counts late commands.
#include "world/server.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <optional>

#include "agent/logic.hpp"
#include "depot/logic.hpp"
#include "orchestrator/engine.hpp"
#include "transport/inproc_bus.hpp"

namespace swarm::world {
namespace {

Scenario shipped(const std::string& name, double seconds) {
  Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/" + name + ".yaml");
  s.mutable_stop()->set_duration_s(seconds);
  return s;
}

WorldOptions keeping_lines() {
  WorldOptions o;
  o.keep_event_lines = true;
  return o;
}

// A scenario's bodies over the in-process Bus, stepped as the engine steps them, around a
// WorldServer driven one tick at a time.
struct Swarm {
  Swarm(const Scenario& s, ServerOptions options)
      : layout(make_layout(s)),
        world(s, layout, keeping_lines()),
        bus(world.bodies(), s.radio().communication_radius_m(), layout.arena),
        server(world, bus.world(), std::move(options)) {
    for (std::uint32_t i = 0; i < layout.robots.size(); ++i)
      robots.emplace_back(s, i, agent::site_info(layout, i));
    for (std::uint32_t j = 0; j < layout.depots.size(); ++j)
      depots.emplace_back(s, j, depot::site_info(layout, j));
  }

  // One tick; `silent` (an index into world.bodies()) sends nothing.
  void tick(std::optional<std::size_t> silent = {}) {
    const std::uint32_t t = world.tick();
    server.begin_tick();
    for (std::size_t i = 0; i < world.bodies().size(); ++i) {
      if (i == silent) continue;
      transport::BodyLink& link = bus.body(world.bodies()[i]);
      if (i < robots.size())
        transport::step_body(link, robots[i], t, inbox, outbox);
      else
        transport::step_body(link, depots[i - robots.size()], t, inbox, outbox);
    }
    bus.end_tick(t);
    server.end_tick();
  }

  Layout layout;
  World world;
  transport::InprocBus bus;
  WorldServer server;
  std::vector<agent::RobotLogic> robots;
  std::vector<depot::DepotLogic> depots;
  Inbox inbox;
  Outbox outbox;
};

std::size_t count_kind(const std::vector<std::string>& lines, const std::string& kind) {
  return std::count_if(lines.begin(), lines.end(), [&](const std::string& l) {
    return l.find(" " + kind + " ") != std::string::npos;
  });
}

// "" when equal, else the first line where they part (a whole log is too long to print).
std::string first_difference(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  const auto [i, j] = std::mismatch(a.begin(), a.end(), b.begin(), b.end());
  if (i == a.end() && j == b.end()) return "";
  return "line " + std::to_string(i - a.begin()) + ": " + (i == a.end() ? "(end)" : *i) + " | " +
         (j == b.end() ? "(end)" : *j);
}

class ServerAgreesWithEngine : public ::testing::TestWithParam<const char*> {};

TEST_P(ServerAgreesWithEngine, SameEventLogAndFileOverTheInprocBus) {
  const Scenario s = shipped(GetParam(), 20);
  orchestrator::RunOptions ro;
  ro.keep_event_lines = true;
  const auto engine = orchestrator::run_in_process(s, ro);
  ASSERT_GT(count_kind(engine.event_lines, "pickup"), 0u);  // something to agree on

  const std::string events = ::testing::TempDir() + "server_test_events_" + GetParam() + ".log";
  ServerOptions o;
  o.events_path = events;
  Swarm swarm(s, o);
  while (!swarm.server.done()) swarm.tick();
  swarm.world.finish();
  swarm.server.write_events();

  EXPECT_EQ(first_difference(swarm.world.events().lines(), engine.event_lines), "");
  EXPECT_EQ(swarm.world.metrics().event_log_sha256, engine.metrics.event_log_sha256);
  const auto& c = swarm.server.counters();
  EXPECT_EQ(c.commands, std::uint64_t(engine.metrics.ticks) * swarm.world.bodies().size());
  EXPECT_TRUE(c.dead.empty());
  std::ifstream in(events);
  std::vector<std::string> written;
  for (std::string line; std::getline(in, line);) written.push_back(line);
  EXPECT_EQ(first_difference(written, engine.event_lines),
            "");  // the file, as a killed world would have left it
  std::remove(events.c_str());
}

INSTANTIATE_TEST_SUITE_P(Shipped, ServerAgreesWithEngine,
                         ::testing::Values("ch3-cpfa", "ch5-small", "ch6-small"));

TEST(WorldServer, LockstepWaitsTheStallTimeoutThenDeclaresTheSilentDead) {
  using namespace std::chrono;
  ServerOptions o;
  o.stall_timeout_s = 0.3;
  Swarm swarm(shipped("ch5-small", 20), o);
  for (int k = 0; k < 40; ++k) swarm.tick();
  const std::size_t bodies = swarm.world.bodies().size();
  const auto before = steady_clock::now();
  swarm.tick(3);  // robot-3 sends nothing at tick 40
  EXPECT_GE(duration<double>(steady_clock::now() - before).count(), 0.3);
  EXPECT_FALSE(swarm.world.alive(3));
  EXPECT_EQ(swarm.server.counters().dead, std::vector<std::string>{"robot-3: sent no command"});
  EXPECT_EQ(count_kind(swarm.world.events().lines(), "death"), 1u);
  EXPECT_EQ(swarm.server.counters().commands, 41 * bodies - 1);  // the others' Commands(40) apply

  // The dead get no Sense and are not waited for.
  const auto after = steady_clock::now();
  for (int k = 0; k < 5; ++k) swarm.tick();
  EXPECT_LT(duration<double>(steady_clock::now() - after).count(), 0.3);
  EXPECT_EQ(swarm.bus.body(swarm.world.bodies()[3]).sense(swarm.world.tick() - 1), nullptr);
  EXPECT_EQ(swarm.server.counters().commands, 46 * bodies - 6);
}

TEST(WorldServer, RealTimeKeepsALateBodysLastCommandAndCountsIt) {
  ServerOptions o;
  o.mode = transport::Mode::kRealtime;
  Swarm swarm(shipped("ch5-small", 20), o);
  const std::size_t depot0 = swarm.robots.size();
  for (int k = 0; k < 10; ++k)
    swarm.tick(k == 5 || k == 6 ? std::optional<std::size_t>(2)
                                : (k == 8 ? std::optional(depot0) : std::nullopt));
  const auto& c = swarm.server.counters();
  EXPECT_EQ(c.late_robot, 2u);
  EXPECT_EQ(c.late_depot, 1u);
  EXPECT_EQ(c.commands, 10 * swarm.world.bodies().size());  // the late keep their last command
  EXPECT_EQ(c.start_delay.count(), 10u);
  EXPECT_TRUE(c.dead.empty());
  EXPECT_EQ(swarm.world.tick(), 10u);
}

}  // namespace
}  // namespace swarm::world
