// depot/: the pheromone store and the static depot's exchanges with robots at it.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "depot/dynamic_depot.hpp"
#include "depot/pheromone_store.hpp"
#include "depot/static_depot.hpp"
#include "depot/transport_depot.hpp"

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
    if (!out.depot_status.empty()) {
      EXPECT_EQ(out.depot_status[0].load, 7u);
    }
  }
  EXPECT_EQ(beats, 10);
}

// Real time: depots send their statuses at distinct phases of the period (all at tick % 32 == 0
// was one burst of statuses and acknowledgements), and a tick skipped does not skip a status.
TEST(StaticDepot, StaggeredStatusKeepsItsPeriodAtItsOwnPhase) {
  DepotConfig cfg;
  cfg.status_period_ticks = 32;
  cfg.staggered_status = true;
  std::set<std::uint32_t> phases;
  for (std::uint32_t j = 0; j < 16; ++j) {
    StaticDepot depot(j, cfg);
    Inbox in;
    Outbox out;
    Sense s;
    s.body = depot_key(j);
    std::vector<std::uint32_t> sent;
    for (std::uint32_t t = 0; t < 320; ++t) {
      if (j == 3 && t % 32 == (3 * 13) % 32) continue;  // depot 3 skips every tick of its phase
      s.tick = t;
      out.clear();
      depot.step(s, in, out);
      if (!out.depot_status.empty()) sent.push_back(t);
    }
    ASSERT_EQ(sent.size(), 10u) << "depot " << j;
    phases.insert(j == 3 ? sent[0] % 32 - 1 : sent[0] % 32);  // depot 3: its phase, one tick late
    for (std::size_t k = 1; k < sent.size(); ++k)
      EXPECT_EQ(sent[k] - sent[k - 1], 32u) << "depot " << j;
    if (j == 3) {
      EXPECT_EQ(sent[0], (3 * 13) % 32 + 1u);  // the next tick it acts on
    }
  }
  EXPECT_EQ(phases.size(), 16u);  // no two depots share a phase
}

TEST(MovingDepot, WeightedCentroidOfKnownSightings) {
  // w = resources sensed there: the one found plus its c neighbours.
  const std::vector<Waypoint> pts = {{Vec2(0, 0), 1, 0}, {Vec2(4, 0), 1, 2}, {Vec2(0, 6), 1, 1}};
  const auto c = weighted_centroid(pts);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->x(), (1 * 0 + 3 * 4 + 2 * 0) / 6.0, 1e-12);
  EXPECT_NEAR(c->y(), (1 * 0 + 3 * 0 + 2 * 6) / 6.0, 1e-12);
  EXPECT_FALSE(weighted_centroid({}).has_value());
}

Pheromone sighting_visit(BodyKey from, Vec2 where, std::uint32_t c,
                         std::vector<Waypoint> laid = {}) {
  Pheromone p = visit(from, depot_key(0), false, std::move(laid));
  p.has_sighting = true;
  p.sighting = {where, 1.0, c};
  return p;
}

TEST(MovingDepot, MovesTowardsTheCentroidOfWhatRobotsReportedAndForgetsWithdrawals) {
  DepotConfig zone;
  zone.decay_rate = 0.0001;  // pheromones live through the test
  MovingDepotConfig m;
  m.speed = 0.032;
  MovingDepot d(0, zone, m);
  Sense s;
  s.body = depot_key(0);
  s.position = Vec2(0, 0);
  Inbox in;
  Outbox out;
  // Robot 1 delivers a find from (2, 0) (c = 1); robot 2 lays a pheromone at (0, 4) (c = 3).
  in.pheromones.push_back(sighting_visit(robot_key(1), Vec2(2, 0), 1));
  in.pheromones.push_back(visit(robot_key(2), depot_key(0), false, {{Vec2(0, 4), 1, 3}}));
  Command c = d.step(s, in, out);
  ASSERT_TRUE(d.target().has_value());
  // (2 x (2,0) + 4 x (0,4)) / 6: the waypoint counts with its c + 1 too.
  EXPECT_NEAR(d.target()->x(), 4.0 / 6, 1e-12);
  EXPECT_NEAR(d.target()->y(), 16.0 / 6, 1e-12);
  EXPECT_EQ(c.goal, *d.target());
  EXPECT_DOUBLE_EQ(c.linear_speed, 0.032);
  // Robot 1 comes back empty (it gave up): its sighting no longer counts.
  in.pheromones.clear();
  in.pheromones.push_back(visit(robot_key(1), depot_key(0), true));
  s.tick = 1;
  out.clear();
  d.step(s, in, out);
  EXPECT_NEAR(d.target()->x(), 0.0, 1e-12);
  EXPECT_NEAR(d.target()->y(), 4.0, 1e-12);
  // Visits to another depot are not its business.
  in.pheromones.clear();
  Pheromone other = sighting_visit(robot_key(3), Vec2(-5, -5), 9);
  other.to = depot_key(1);
  in.pheromones.push_back(other);
  out.clear();
  d.step(s, in, out);
  EXPECT_NEAR(d.target()->y(), 4.0, 1e-12);
}

TEST(MovingDepot, FullDepotCarriesItsLoadToTheCentreAndComesBack) {
  DepotConfig zone;
  MovingDepotConfig m;
  m.capacity = 24;
  m.central = Vec2(0, 0);
  m.central_radius = 0.25;
  m.transport_speed = 0.16;
  MovingDepot d(0, zone, m);
  Sense s;
  s.body = depot_key(0);
  s.position = Vec2(2, 2);
  s.load = 23;
  Inbox in;
  Outbox out;
  Command c = d.step(s, in, out);
  EXPECT_EQ(d.trip(), Trip::kForaging);
  EXPECT_NE(c.activity, Activity::kDeparting);  // open: takes deliveries
  s.load = 24;
  c = d.step(s, in, out);
  EXPECT_EQ(d.trip(), Trip::kToCentral);
  EXPECT_EQ(c.activity, Activity::kDeparting);  // closed while away
  EXPECT_EQ(c.goal, Vec2(0, 0));
  s.position = Vec2(0.1, 0.1);
  c = d.step(s, in, out);
  EXPECT_TRUE(c.drop);  // unload at the centre
  s.load = 0;
  c = d.step(s, in, out);
  EXPECT_EQ(d.trip(), Trip::kBack);
  EXPECT_EQ(c.goal, Vec2(2, 2));  // back where it left
  s.position = Vec2(2, 2);
  c = d.step(s, in, out);
  EXPECT_EQ(d.trip(), Trip::kForaging);
}

TEST(TransportDepot, LoadsCarriesOnTheRightLaneUnloadsAndReturnsOnTheOther) {
  TransportConfig t;
  t.source = Vec2(0, 0);
  t.destination = Vec2(4, 0);
  t.capacity = 4;
  t.lane_offset = 0.12;
  t.dock_source = t.dock_destination = 0.3;
  t.patience_ticks = 100;
  TransportDepot d(0, t);
  // Docks: loading on the return lane at the source's rim, unloading on the outbound lane.
  EXPECT_NEAR(d.load_point().x(), 0.3, 1e-12);
  EXPECT_NEAR(d.load_point().y(), 0.12, 1e-12);
  EXPECT_NEAR(d.unload_point().x(), 3.7, 1e-12);
  EXPECT_NEAR(d.unload_point().y(), -0.12, 1e-12);
  Sense s;
  s.position = d.load_point();
  Inbox in;
  Outbox out;
  Command c = d.step(s, in, out);
  EXPECT_TRUE(c.pickup);
  EXPECT_EQ(d.haul(), Haul::kLoading);
  s.load = 4;  // full
  s.tick = 1;
  c = d.step(s, in, out);
  EXPECT_EQ(d.haul(), Haul::kCrossingOut);
  EXPECT_LT(c.goal.y(), 0);  // onto the outbound (right-hand) lane
  s.position = Vec2(0.3, -0.12);
  c = d.step(s, in, out);
  EXPECT_EQ(d.haul(), Haul::kDelivering);
  EXPECT_EQ(c.goal, d.unload_point());
  s.position = d.unload_point();
  c = d.step(s, in, out);
  EXPECT_TRUE(c.drop);
  s.load = 0;
  c = d.step(s, in, out);
  EXPECT_EQ(d.haul(), Haul::kCrossingBack);
  EXPECT_GT(c.goal.y(), 0);  // the return lane
  s.position = Vec2(3.7, 0.12);
  c = d.step(s, in, out);
  EXPECT_EQ(d.haul(), Haul::kReturning);
  EXPECT_EQ(c.goal, d.load_point());
  // A partial load leaves after the patience, not before.
  s.position = d.load_point();
  s.tick = 1000;
  d.step(s, in, out);
  EXPECT_EQ(d.haul(), Haul::kLoading);
  s.load = 1;
  s.tick = 1099;
  d.step(s, in, out);
  EXPECT_EQ(d.haul(), Haul::kLoading);
  s.tick = 1100;
  d.step(s, in, out);
  EXPECT_EQ(d.haul(), Haul::kCrossingOut);
}

// Traffic rules: a depot starts in the phase of the lane it stands on, and on the return lane it
// waits behind a body ahead in that lane, but not behind one on the outbound lane, nor near the
// destination where routes converge, nor for ever.
TEST(TransportDepot, TrafficRulesQueueOnTheReturnLaneOnly) {
  TransportConfig t;
  t.source = Vec2(0, 0);
  t.destination = Vec2(8, 0);  // return lane y = +0.12 from x = 7.7 down to 0.3
  t.capacity = 4;
  t.lane_offset = 0.12;
  t.dock_source = t.dock_destination = 0.3;
  t.patience_ticks = 100;
  t.traffic = true;
  t.follow_distance = 0.25;
  t.free_zone = 2;
  t.deadlock_ticks = 10;
  t.push_ticks = 3;
  Inbox in;
  Outbox out;
  {
    TransportDepot d(0, t);
    Sense s;
    s.position = Vec2(3, -0.12);  // on the outbound lane: drive it, empty
    d.step(s, in, out);
    EXPECT_EQ(d.haul(), Haul::kDelivering);
  }
  TransportDepot d(0, t);
  Sense s;
  s.position = Vec2(3, 0.12);
  Command c = d.step(s, in, out);
  EXPECT_EQ(d.haul(), Haul::kReturning);
  EXPECT_GT(c.linear_speed, 0);
  s.neighbors.push_back({Vec2(-0.2, 0.02)});  // ahead in the lane, pushed a little off it
  c = d.step(s, in, out);
  EXPECT_EQ(c.linear_speed, 0);
  EXPECT_TRUE(d.queued());
  s.neighbors.clear();
  s.neighbors.push_back({Vec2(0.2, 0)});       // behind
  s.neighbors.push_back({Vec2(-0.1, -0.24)});  // beside, on the outbound lane
  c = d.step(s, in, out);
  EXPECT_GT(c.linear_speed, 0);
  EXPECT_FALSE(d.queued());
  // Within the free zone of the destination (x > 5.7) nobody queues.
  s.position = Vec2(6.5, 0.12);
  s.neighbors.clear();
  s.neighbors.push_back({Vec2(-0.2, 0)});
  c = d.step(s, in, out);
  EXPECT_GT(c.linear_speed, 0);
  // Stopped for deadlock_ticks, it drives on for push_ticks, then waits again.
  s.position = Vec2(3, 0.12);
  int stopped = 0;
  for (; stopped < 20 && d.step(s, in, out).linear_speed == 0; ++stopped) {
  }
  EXPECT_EQ(stopped, 10);
  for (int k = 1; k < 3; ++k) EXPECT_GT(d.step(s, in, out).linear_speed, 0) << k;
  EXPECT_EQ(d.step(s, in, out).linear_speed, 0);
}

TEST(TransportDepot, WithoutTrafficRulesItStartsLoadingAndNeverQueues) {
  TransportConfig t;
  t.source = Vec2(0, 0);
  t.destination = Vec2(8, 0);
  t.capacity = 4;
  t.patience_ticks = 100;
  TransportDepot d(0, t);
  Sense s;
  s.position = Vec2(3, 0.12);
  s.neighbors.push_back({Vec2(-0.2, 0)});
  Inbox in;
  Outbox out;
  const Command c = d.step(s, in, out);
  EXPECT_EQ(d.haul(), Haul::kLoading);
  EXPECT_GT(c.linear_speed, 0);
  EXPECT_FALSE(d.queued());
}

}  // namespace
}  // namespace swarm::depot
