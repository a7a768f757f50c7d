// depot/: the pheromone store and the static depot's exchanges with robots at it.
#include <gtest/gtest.h>

#include <cmath>

#include "depot/pheromone_store.hpp"
#include "depot/static_depot.hpp"

namespace swarm::depot {
namespace {

TEST(PheromoneStore, StrengthDecaysExponentiallyAndEvaporatesAtTheThreshold) {
  const double lambda = 0.1;
  PheromoneStore store(lambda);
  store.add(Vec2(1, 2), 3, 10.0);
  std::vector<Waypoint> live;
  store.live(10.0, live);
  ASSERT_EQ(live.size(), 1u);
  EXPECT_DOUBLE_EQ(live[0].strength, 1.0);
  store.live(15.0, live);
  EXPECT_NEAR(live[0].strength, std::exp(-0.5), 1e-15);  // eq. 5.4
  const double gone = 10.0 + std::log(1000.0) / lambda;  // strength 0.001
  store.evaporate(gone - 0.01);
  EXPECT_EQ(store.size(), 1u);
  store.evaporate(gone + 0.01);
  EXPECT_EQ(store.size(), 0u);
}

Pheromone visit(BodyKey from, BodyKey to, bool request, std::vector<Waypoint> laid = {}) {
  Pheromone p;
  p.kind = PheromoneKind::kVisit;
  p.sender = from;
  p.to = to;
  p.tick = 0;
  p.request = request;
  p.waypoints = std::move(laid);
  return p;
}

TEST(StaticDepot, StoresDepositsAndAnswersRequestsInOrder) {
  DepotConfig cfg;
  cfg.decay_rate = 0.05;
  StaticDepot depot(1, cfg);
  Sense s;
  s.tick = 32;
  s.body = depot_key(1);
  Inbox in;
  in.pheromones.push_back(visit(robot_key(3), depot_key(1), false, {{Vec2(4, 4), 1, 6}}));
  in.pheromones.push_back(visit(robot_key(5), depot_key(1), true));
  in.pheromones.push_back(visit(robot_key(6), depot_key(2), true));  // for another depot
  in.pheromones.push_back(visit(robot_key(7), depot_key(1), true));
  Outbox out;
  depot.step(s, in, out);
  EXPECT_EQ(depot.pheromones().size(), 1u);
  ASSERT_EQ(out.pheromones.size(), 2u);
  EXPECT_EQ(out.pheromones[0].to, robot_key(5));
  EXPECT_EQ(out.pheromones[1].to, robot_key(7));
  ASSERT_EQ(out.pheromones[0].waypoints.size(), 1u);  // the deposit of this tick is included
  EXPECT_EQ(out.pheromones[0].kind, PheromoneKind::kReply);
  // Laid at tick 0, answered at tick 32 (1 s): strength exp(-0.05).
  EXPECT_NEAR(out.pheromones[0].waypoints[0].strength, std::exp(-0.05), 1e-12);
  EXPECT_EQ(out.pheromones[0].waypoints[0].density, 6u);
}

TEST(StaticDepot, HeartbeatOnItsPeriodOnly) {
  DepotConfig cfg;
  cfg.status_period_ticks = 32;
  StaticDepot depot(0, cfg);
  Inbox in;
  Outbox out;
  Sense s;
  s.body = depot_key(0);
  s.load = 7;
  int beats = 0;
  for (std::uint32_t t = 0; t < 320; ++t) {
    s.tick = t;
    out.clear();
    const Command c = depot.step(s, in, out);
    EXPECT_EQ(c.linear_speed, 0.0);  // static zones do not move
    beats += static_cast<int>(out.depot_status.size());
    if (!out.depot_status.empty()) EXPECT_EQ(out.depot_status[0].load, 7u);
  }
  EXPECT_EQ(beats, 10);
}

}  // namespace
}  // namespace swarm::depot
