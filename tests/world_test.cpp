// world/: layout, placement, Bullet contacts, arbitration, deliveries, odometry error, sensing.
#include "world/world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "core/layout.hpp"
#include "tests/world_helpers.hpp"
#include "world/physics.hpp"
#include "world/placement.hpp"

namespace swarm::world {
namespace {

using testing::small_scenario;

TEST(Layout, FourUniformZonesAreQuadrantCentres) {
  const auto p = uniform_positions(4, Rect::centred(10, 10));
  ASSERT_EQ(p.size(), 4u);
  for (const auto& q : p) {
    EXPECT_NEAR(std::abs(q.x()), 2.5, 1e-12);
    EXPECT_NEAR(std::abs(q.y()), 2.5, 1e-12);
  }
  EXPECT_EQ(uniform_positions(8, Rect::centred(10, 10)).size(), 8u);
  EXPECT_EQ(uniform_positions(5, Rect::centred(10, 10)).size(), 5u);
}

TEST(Layout, CpfaHasOneCentralNestOfTheNestsTotalArea) {
  Scenario s = default_scenario();  // 4 nests of 0.25 m
  s.set_algorithm(scenario::CPFA);
  const Layout l = make_layout(s);
  ASSERT_EQ(l.depots.size(), 1u);
  EXPECT_NEAR(l.depots[0].radius, 0.5, 1e-12);  // ch. 3.5.2: 0.5 m for 4 x 0.25 m
  EXPECT_EQ(l.depots[0].position, Vec2(0, 0));
  s.set_algorithm(scenario::MPFA_STATIC);
  EXPECT_EQ(make_layout(s).depots.size(), 4u);
}

TEST(Layout, RobotsStartApartAndShareTheDepots) {
  Scenario s = default_scenario();
  s.set_algorithm(scenario::MPFA_STATIC);
  const Layout l = make_layout(s);
  ASSERT_EQ(l.robots.size(), 24u);
  for (std::size_t i = 0; i < l.robots.size(); ++i) {
    EXPECT_EQ(l.robots[i].home_depot, i % 4);
    for (std::size_t j = i + 1; j < l.robots.size(); ++j)
      EXPECT_GT(std::sqrt(distance_sq(l.robots[i].position, l.robots[j].position)), 0.25);
  }
}

// Issue 26: rings clamped to the walls once stacked robots on each other (5,000 in 10 x 10 m
// were accepted). Every robot that starts on a ring is clear of the others, or the layout says
// which robots do not fit.
TEST(Layout, RobotsThatDoNotFitOnTheirStartRingsAreRefused) {
  Scenario s = default_scenario();
  s.set_algorithm(scenario::MPFA_STATIC);
  const double d = 2 * s.robots().radius_m();
  for (std::uint32_t n : {24u, 200u}) {
    s.mutable_robots()->set_count(n);
    const Layout l = make_layout(s);
    for (std::size_t i = 0; i < l.robots.size(); ++i)
      for (std::size_t j = i + 1; j < l.robots.size(); ++j)
        ASSERT_GE(distance_sq(l.robots[i].position, l.robots[j].position), d * d * (1 - 1e-9)) << n;
  }
  s.mutable_robots()->set_count(1000);  // the rings of four zones in 10 x 10 m meet the walls
  try {
    make_layout(s);
    FAIL() << "1000 robots on rings in 10 x 10 m were accepted";
  } catch (const PlacementError& e) {
    EXPECT_NE(std::string(e.what()).find("robots.count: 1000 robots do not fit"), std::string::npos)
        << e.what();
  }
  s.mutable_arena()->set_width_m(40);  // room for the rings
  s.mutable_arena()->set_height_m(40);
  EXPECT_EQ(make_layout(s).robots.size(), 1000u);
}

void expect_valid_placement(const Scenario& s) {
  const Layout l = make_layout(s);
  Rng rng(s.seed(), Stream::kPlacement, 0);
  const auto p = place_resources(s, l, rng);
  ASSERT_EQ(p.size(), s.resources().count()) << distribution_name(s.resources().distribution());
  const double r = s.resources().radius_m();
  const Rect area = resource_area(s, l);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_TRUE(area.contains(p[i]));
    for (const auto& d : l.depots)
      EXPECT_GE(std::sqrt(distance_sq(p[i], d.position)), d.resource_free_radius() + r);
    for (std::size_t j = i + 1; j < p.size(); ++j)
      ASSERT_GE(std::sqrt(distance_sq(p[i], p[j])), 2 * r - 1e-12);
  }
}

TEST(Placement, EveryDistributionRespectsSpacingZonesAndWalls) {
  Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/ch5-set1.yaml");
  for (auto d : {scenario::RANDOM, scenario::PARTIALLY_CLUSTERED, scenario::CLUSTERED}) {
    s.mutable_resources()->set_distribution(d);
    s.mutable_resources()->clear_clusters();
    expect_valid_placement(s);
  }
  Scenario ch7 = default_scenario();  // ch. 7: 14 x 14 m, 128 resources
  ch7.mutable_arena()->set_width_m(14);
  ch7.mutable_arena()->set_height_m(14);
  ch7.mutable_resources()->set_count(128);
  for (auto d : {scenario::PARTIALLY_CLUSTERED, scenario::EDGES, scenario::CORNERS}) {
    ch7.mutable_resources()->set_distribution(d);
    expect_valid_placement(ch7);
  }
}

TEST(Placement, ClustersAreGridsAndCornersAreFar) {
  Scenario s = default_scenario();
  s.mutable_arena()->set_width_m(14);
  s.mutable_arena()->set_height_m(14);
  s.mutable_resources()->set_count(128);
  s.mutable_resources()->set_distribution(scenario::CORNERS);
  const Layout l = make_layout(s);
  Rng rng(1, Stream::kPlacement, 0);
  const auto p = place_resources(s, l, rng);
  double mean_distance = 0;
  for (const auto& q : p) mean_distance += q.norm() / p.size();
  EXPECT_NEAR(mean_distance, 7.43, 0.3);  // ch. 7.8: 7.43 m from the collection zone

  s.mutable_resources()->set_distribution(scenario::CLUSTERED);
  s.mutable_resources()->set_count(256);
  Rng rng2(1, Stream::kPlacement, 0);
  const auto c = place_resources(s, make_layout(s), rng2);
  // In an 8 x 8 grid of 0.15 m spacing most resources have 4 neighbours at 0.15 m.
  int with_four = 0;
  for (const auto& a : c) {
    int n = 0;
    for (const auto& b : c) n += std::abs(std::sqrt(distance_sq(a, b)) - 0.15) < 1e-9;
    with_four += n == 4;
  }
  EXPECT_EQ(with_four, 4 * 36);
}

TEST(Placement, SameSeedSamePlacement) {
  const Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/ch5-set1.yaml");
  const Layout l = make_layout(s);
  Rng a(5, Stream::kPlacement, 0), b(5, Stream::kPlacement, 0), c(6, Stream::kPlacement, 0);
  EXPECT_EQ(place_resources(s, l, a), place_resources(s, l, b));
  Rng a2(5, Stream::kPlacement, 0);
  EXPECT_NE(place_resources(s, l, a2), place_resources(s, l, c));
}

TEST(Placement, TooCrowdedIsAClearError) {
  Scenario s = default_scenario();
  s.mutable_arena()->set_width_m(2);
  s.mutable_arena()->set_height_m(2);
  s.mutable_depots()->set_count(1);
  s.mutable_resources()->set_distribution(scenario::CLUSTERED);
  s.mutable_resources()->set_count(64 * 4);
  const Layout l = make_layout(s);
  Rng rng(1, Stream::kPlacement, 0);
  EXPECT_THROW(place_resources(s, l, rng), PlacementError);
}

TEST(Physics, OverlappingRobotsArePushedApartAndWallsHold) {
  Physics ph(Rect::centred(4, 4));
  std::vector<Vec2> p = {{0, 0}, {0.1, 0}, {1.99, 0}};
  for (const auto& q : p) ph.add_disc(q, 0.085, true);
  ph.add_disc({0.05, 0}, 0.25, false);  // a zone: never pushes
  p.push_back({0.05, 0});
  for (int i = 0; i < 10; ++i) ph.resolve(p);
  EXPECT_GE(std::sqrt(distance_sq(p[0], p[1])), 0.17 - 1e-3);
  EXPECT_NEAR(p[0].x() + p[1].x(), 0.1, 1e-9);  // pushed symmetrically
  EXPECT_LE(p[2].x(), 2 - 0.085 + 1e-3);        // out of the wall
  EXPECT_EQ(p[3], Vec2(0.05, 0));
}

// The grid broadphase must find every overlapping pair, whatever the mix of sizes, forget pairs
// that came apart, and keep those of bodies that did not move: brute force is the reference.
TEST(Physics, GridBroadphaseFindsExactlyTheOverlapsBruteForceFinds) {
  const Rect arena = Rect::centred(30, 30);
  Physics ph(arena);
  std::mt19937 gen(7);
  auto coord = [&] { return -14.0 + 28.0 * (gen() / 4294967296.0); };
  std::vector<Vec2> p;
  std::vector<double> radius;
  for (int i = 0; i < 3000; ++i) {
    p.emplace_back(coord(), coord());
    radius.push_back(i % 10 == 0 ? 0.25 : 0.085);  // robots and solid delivery depots
    ph.add_disc(p.back(), radius.back(), true);
  }
  ph.add_disc({0, 0}, 0.25, false);  // a zone: in the world, never in a contact
  auto brute = [&] {
    int n = 0;
    for (std::size_t a = 0; a < p.size(); ++a)
      for (std::size_t b = a + 1; b < p.size(); ++b)
        if (distance_sq(p[a], p[b]) < (radius[a] + radius[b]) * (radius[a] + radius[b])) ++n;
    return n;
  };
  std::vector<Vec2> q = p;
  q.emplace_back(0, 0);
  const int expected = brute();
  ASSERT_GT(expected, 50);  // the test means something only with many contacts
  EXPECT_EQ(ph.resolve(q), expected);
  // Crowd them (many new pairs), then spread them again (most pairs come apart).
  for (auto& v : p) v = Vec2(v.x() * 0.3, v.y() * 0.3);
  q = p;
  q.emplace_back(0, 0);
  EXPECT_EQ(ph.resolve(q), brute());
  for (auto& v : p) v = Vec2(v.x() * 3.3, v.y() * 3.3);
  q = p;
  q.emplace_back(0, 0);
  EXPECT_EQ(ph.resolve(q), brute());
  // Move one body in seven (the others keep their boxes and sleep), then none: the unmoved
  // pairs' contacts are the ones Bullet holds, the moved bodies' are new.
  for (std::size_t i = 0; i < p.size(); i += 7) p[i] = Vec2(p[i].x() * 0.3, p[i].y() * 0.3);
  q = p;
  q.emplace_back(0, 0);
  const int partly = brute();
  ASSERT_GT(partly, 50);
  EXPECT_EQ(ph.resolve(q), partly);
  q = p;
  q.emplace_back(0, 0);
  EXPECT_EQ(ph.resolve(q), partly);
}

struct TwoRobots {
  Scenario s = small_scenario();
  Layout l = make_layout(s);
  std::unique_ptr<World> w;
  explicit TwoRobots(Vec2 a = {1, 1}, Vec2 b = {1, 1.2}) {
    l.robots[0].position = a;
    l.robots[1].position = b;
    w = std::make_unique<World>(s, l);
  }
  void step(const Command* c0, const Command* c1) {
    std::vector<const Command*> cmds(w->bodies().size(), nullptr);
    cmds[0] = c0;
    cmds[1] = c1;
    w->step(cmds);
  }
};

TEST(World, OnlyTheFirstRobotInKeyOrderGetsAContestedResource) {
  TwoRobots t;
  // Put both robots right next to resource 0.
  const Vec2 r0 = t.w->resources()[0].position;
  TwoRobots u(r0 + Vec2(0.05, 0), r0 + Vec2(-0.05, 0));
  Command c;
  c.pickup = true;
  c.resource = 0;
  c.activity = Activity::kSearching;
  u.step(&c, &c);
  EXPECT_EQ(u.w->resources()[0].state, ResourceState::kCarried);
  EXPECT_EQ(u.w->resources()[0].holder, 0u);
  EXPECT_EQ(u.w->metrics().pickups_refused, 1u);
  Sense s0, s1;
  u.w->sense(0, s0);
  u.w->sense(1, s1);
  EXPECT_TRUE(s0.carrying);
  EXPECT_FALSE(s1.carrying);
}

TEST(World, ADropInsideAZoneIsADeliveryOutsideItGoesBackOnTheGroundPickedUpCountsBoth) {
  const Scenario s = small_scenario();
  Layout l = make_layout(s);
  World probe(s, l);
  const Vec2 r0 = probe.resources()[0].position, r1 = probe.resources()[1].position;
  l.robots[0].position = r0 + Vec2(0.05, 0);
  l.robots[1].position = r1 + Vec2(0.05, 0);
  World w(s, l);
  Command pick0, pick1;
  pick0.pickup = pick1.pickup = true;
  pick0.resource = 0;
  pick1.resource = 1;
  std::vector<const Command*> cmds(w.bodies().size(), nullptr);
  cmds[0] = &pick0;
  cmds[1] = &pick1;
  w.step(cmds);
  ASSERT_EQ(w.resources()[0].state, ResourceState::kCarried);
  ASSERT_EQ(w.resources()[1].state, ResourceState::kCarried);
  // Robot 0 teleported into a zone is impossible; instead drive it there.
  const Vec2 zone = l.depots[0].position;
  for (int k = 0; k < 20000; ++k) {
    Sense se;
    w.sense(0, se);
    const Vec2 d = zone - se.radio_position;
    if (d.norm() < 0.1) break;
    Command go;
    const double err = wrap_angle(std::atan2(d.y(), d.x()) - se.heading);
    go.angular_speed = std::clamp(err * 32, -1.33, 1.33);
    go.linear_speed = std::abs(err) < 0.1 ? 0.16 : 0.0;
    cmds[0] = &go;
    cmds[1] = nullptr;
    w.step(cmds);
  }
  Command drop;
  drop.drop = true;
  cmds[0] = &drop;
  cmds[1] = &drop;
  w.step(cmds);
  EXPECT_EQ(w.resources()[0].state, ResourceState::kDelivered);
  EXPECT_EQ(w.resources()[1].state, ResourceState::kOnGround);
  EXPECT_EQ(w.metrics().resources_collected, 1u);
  EXPECT_EQ(w.metrics().collected_per_zone[0], 1u);
  ASSERT_EQ(w.metrics().collected_per_minute.size() >= 1, true);
  // Picked up again and still carried at the end: the ch. 3-4 code's count takes it, a
  // delivery count does not.
  cmds[0] = nullptr;
  cmds[1] = &pick1;
  w.step(cmds);
  ASSERT_EQ(w.resources()[1].state, ResourceState::kCarried);
  w.finish();
  EXPECT_EQ(w.metrics().resources_picked_up, 2u);
  EXPECT_EQ(w.metrics().collected(scenario::PICKED_UP), 2u);
  EXPECT_EQ(w.metrics().collected(scenario::DELIVERED), 1u);
}

// c at a pickup: the ch. 5-6 code counts 1 (the picked resource) + the resources around the
// robot, the other reading the other resources around the picked one.
TEST(World, DensityIsCountedAroundTheRobotAsTheCodeOrAroundTheResource) {
  Scenario s = small_scenario();
  std::map<scenario::DensityCount, std::uint32_t> seen;
  for (const auto rule : {scenario::AROUND_ROBOT, scenario::AROUND_RESOURCE}) {
    s.mutable_robots()->set_density_count(rule);
    const Layout l = make_layout(s);
    World w(s, l);
    const auto& res = w.resources();
    const std::uint32_t id = 0;
    const Vec2 rp = res[id].position;
    Command c;
    const Sense at = testing::drive_robot0(w, rp - Vec2(0.1, 0), c);
    const Sense se = testing::pick_up_robot0(w, id);
    ASSERT_TRUE(se.carrying);
    const double r2 = std::pow(s.robots().density_radius_m(), 2);
    const Vec2 centre = rule == scenario::AROUND_ROBOT ? at.position : rp;
    std::uint32_t expect = rule == scenario::AROUND_ROBOT ? 1 : 0;
    for (std::uint32_t k = 0; k < res.size(); ++k)
      if (k != id && distance_sq(res[k].position, centre) < r2) ++expect;
    EXPECT_EQ(se.carried_density, expect);
    seen[rule] = se.carried_density;
  }
  EXPECT_NE(seen[scenario::AROUND_ROBOT], seen[scenario::AROUND_RESOURCE])
      << "the two rules agree here: move the robot";
}

TEST(World, BadCommandsAreRejectedAndCounted) {
  TwoRobots t;
  Command nan;
  nan.linear_speed = std::nan("");
  Command fast;
  fast.linear_speed = 50;  // clamped to the robot's top speed
  fast.activity = Activity::kDeparting;
  Command bogus;
  bogus.pickup = true;
  bogus.resource = 999999;
  t.step(&nan, &fast);
  t.step(&bogus, nullptr);
  const auto& m = t.w->metrics();
  EXPECT_EQ(m.commands_rejected, 2u);
  EXPECT_EQ(m.pickups_refused, 1u);
  EXPECT_GE(m.commands_missing, 1u);
  Sense s;
  t.w->sense(1, s);
  EXPECT_NEAR(s.radio_position.x() - 1.0,
              0.16 / 32 * std::cos(make_layout(small_scenario()).robots[1].heading), 1e-9);
}

TEST(World, SensesNeighboursWithinTheCollisionDistanceOnly) {
  TwoRobots near({1, 1}, {1, 1.2});
  Sense s;
  near.w->sense(0, s);
  ASSERT_EQ(s.neighbors.size(), 1u);
  EXPECT_NEAR(s.neighbors[0].offset.y(), 0.2, 1e-12);
  TwoRobots far({1, 1}, {1, 1.3});
  far.w->sense(0, s);
  EXPECT_TRUE(s.neighbors.empty());
  EXPECT_EQ(s.beacons.size(), 4u);
  EXPECT_LE(distance_sq(s.beacons[0].position, {1, 1}), distance_sq(s.beacons[1].position, {1, 1}));
}

TEST(World, OdometryErrorGrowsWithDistanceAndResetsAtAZone) {
  Scenario s = small_scenario();
  s.mutable_noise()->set_odometry_error(0.4);
  Layout l = make_layout(s);
  l.robots[0].position = {3, 3};
  World w(s, l);
  Command c;
  c.goal_seq = 1;
  c.goal_remembered = true;
  c.goal = Vec2(-3, -3);
  std::vector<const Command*> cmds(w.bodies().size(), nullptr);
  cmds[0] = &c;
  w.step(cmds);
  Sense se;
  w.sense(0, se);
  const double err = std::sqrt(distance_sq(se.position, se.radio_position));
  EXPECT_GT(err, 0.0);  // sd 0.4 x 8.5 m: zero has probability 0
  // The same goal again draws nothing new.
  w.step(cmds);
  Sense again;
  w.sense(0, again);
  EXPECT_EQ(again.position - again.radio_position, se.position - se.radio_position);
  // Beacons are seen in the same (believed) frame, so homing on them still works.
  EXPECT_NEAR(std::sqrt(distance_sq(
                  again.beacons[0].position - again.position,
                  Vec2(l.depots[again.beacons[0].depot].position - again.radio_position))),
              0.0, 1e-9);
}

TEST(World, RunsConserveResourcesAndStopOnTime) {
  Scenario s = small_scenario();
  s.mutable_stop()->set_duration_s(2);
  Layout l = make_layout(s);
  World w(s, l);
  std::vector<const Command*> cmds(w.bodies().size(), nullptr);
  int ticks = 0;
  while (!w.finished()) {
    w.step(cmds);
    ++ticks;
  }
  EXPECT_EQ(ticks, 64);
  w.finish();
  EXPECT_EQ(w.metrics().resources_lost, 0u);
  EXPECT_EQ(w.metrics().resources_duplicated, 0u);
  EXPECT_EQ(w.metrics().event_log_sha256.size(), 64u);
}

// The ch. 5 code's <distribute>: uniform in a square around each zone (the CPFA's own size),
// clear of each other and of the zone markers; the same seed places them the same way.
TEST(Layout, SquareStartsAroundEachZoneAsTheCh5Code) {
  Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/ch5-set1.yaml");
  for (const auto alg : {scenario::MPFA_STATIC, scenario::CPFA}) {
    s.set_algorithm(alg);
    const double side =
        alg == scenario::CPFA ? s.robots().central_start_square_m() : s.robots().start_square_m();
    const Layout l = make_layout(s);
    ASSERT_EQ(l.robots.size(), 24u);
    double heading_sum_sin = 0, heading_sum_cos = 0;
    for (std::size_t i = 0; i < l.robots.size(); ++i) {
      const auto& r = l.robots[i];
      const auto& z = l.depots[r.home_depot];
      EXPECT_LE(std::abs(r.position.x() - z.position.x()), side / 2);
      EXPECT_LE(std::abs(r.position.y() - z.position.y()), side / 2);
      EXPECT_GE((r.position - z.position).norm(), z.marker + s.robots().radius_m());
      for (std::size_t j = 0; j < i; ++j)
        EXPECT_GE((r.position - l.robots[j].position).norm(), 2 * s.robots().radius_m());
      heading_sum_sin += std::sin(r.heading);
      heading_sum_cos += std::cos(r.heading);
    }
    // Not all one way: the sum of 24 unit vectors.
    EXPECT_LT(std::hypot(heading_sum_sin, heading_sum_cos), 12.0);
    EXPECT_EQ(make_layout(s).robots[5].position, l.robots[5].position);
    Scenario other = s;
    other.set_seed(s.seed() + 1);
    EXPECT_NE(make_layout(other).robots[5].position, l.robots[5].position);
  }
  s.mutable_robots()->set_start_square_m(0.2);  // no room for 6 robots beside a 0.15 m marker
  s.set_algorithm(scenario::MPFA_STATIC);
  EXPECT_THROW(make_layout(s), std::runtime_error);
}

// The ch. 6 code's zones grow towards the centre as sqrt(1 + levels above the leaves), and the
// delivery depots dock at each end's own rim.
TEST(Layout, ZonesGrowByLevelAndDepotsDockAtEachRim) {
  Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/ch6-set1-r16.yaml");
  ASSERT_TRUE(s.transport().zone_radius_by_level());
  const double r = s.depots().radius_m();
  for (const auto alg : {scenario::MPFA_T, scenario::MPFA_EXPLOSION}) {
    s.set_algorithm(alg);
    const Layout l = make_layout(s);
    std::map<DepotRole, std::vector<double>> radii;
    for (const auto& d : l.depots)
      if (d.role != DepotRole::kDelivery) radii[d.role].push_back(d.radius);
    ASSERT_EQ(radii[DepotRole::kCentral].size(), 1u);
    EXPECT_NEAR(radii[DepotRole::kCentral][0], r * std::sqrt(3.0), 1e-12);  // 2 levels above
    ASSERT_EQ(radii[DepotRole::kZone].size(), 16u);
    for (double z : radii[DepotRole::kZone]) EXPECT_DOUBLE_EQ(z, r);
    for (double h : radii[DepotRole::kHub]) EXPECT_NEAR(h, r * std::sqrt(2.0), 1e-12);
    EXPECT_EQ(radii[DepotRole::kHub].size(), alg == scenario::MPFA_T ? 4u : 0u);
    // Every delivery depot starts outside its source zone's rim.
    for (const auto& d : l.depots)
      if (d.role == DepotRole::kDelivery) {
        const auto& z = l.depots[static_cast<std::size_t>(d.source)];
        EXPECT_GT((d.position - z.position).norm(), z.radius + d.radius);
      }
  }
  s.mutable_transport()->set_zone_radius_by_level(false);
  for (const auto& d : make_layout(s).depots) {
    if (d.role != DepotRole::kDelivery) {
      EXPECT_DOUBLE_EQ(d.radius, r);
    }
  }
  EXPECT_DOUBLE_EQ(transport_dock_distance(s, 0.5) - transport_dock_distance(s, 0.2), 0.3);
}

// Traffic rules: each route's delivery depots start on its return lane, a following distance or
// more apart, the overflow on the outbound lane; and solid delivery depots sense what is near.
TEST(Layout, TrafficRulesStartDeliveryDepotsAlongTheirLanes) {
  Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/ch6-set1-r64.yaml");
  s.set_algorithm(scenario::MPFA_T);
  s.mutable_transport()->set_traffic_rules(true);
  const Layout l = make_layout(s);
  const double lane = s.transport().lane_offset_m();
  struct Route {
    std::int32_t destination = -1;
    std::vector<Vec2> starts;
  };
  std::map<std::int32_t, Route> routes;
  for (const auto& d : l.depots)
    if (d.role == DepotRole::kDelivery) {
      routes[d.source].destination = d.destination;
      routes[d.source].starts.push_back(d.position);
    }
  ASSERT_EQ(routes.size(), 84u);  // every zone but the centre has a route to its parent
  std::size_t outbound = 0, total = 0;
  for (const auto& [src, route] : routes) {
    const Vec2 a = l.depots[static_cast<std::size_t>(src)].position;
    const Vec2 b = l.depots[static_cast<std::size_t>(route.destination)].position;
    const Vec2 u = (b - a) / (b - a).norm(), right(u.y(), -u.x());
    for (const Vec2& p : route.starts) {
      const double along = (p - a).dot(u), lateral = (p - a).dot(right);
      EXPECT_GT(along, 0);
      EXPECT_LT(along, (b - a).norm());
      EXPECT_NEAR(std::abs(lateral), lane, 1e-9);  // on a lane: return (left) or outbound (right)
      if (lateral > 0) ++outbound;
      ++total;
    }
  }
  // The hubs' 22 m routes to the centre cannot queue their ~128 depots 0.3 m apart: some start
  // outbound. The leaves' routes can.
  EXPECT_GT(outbound, 0u);
  EXPECT_LT(outbound, total / 2);

  s.mutable_transport()->set_traffic_rules(false);
  const Layout plain = make_layout(s);
  World w(s, plain);
  s.mutable_transport()->set_traffic_rules(true);
  World t(s, l);
  const std::size_t first =
      std::find_if(l.depots.begin(), l.depots.end(),
                   [](const DepotSite& d) { return d.role == DepotRole::kDelivery; }) -
      l.depots.begin();
  std::size_t sensed_plain = 0, sensed = 0;
  for (std::size_t j = first; j < l.depots.size(); ++j) {
    Sense a, b;
    w.sense(plain.robots.size() + j, a);
    t.sense(l.robots.size() + j, b);
    sensed_plain += a.neighbors.size();
    sensed += b.neighbors.size();
  }
  EXPECT_EQ(sensed_plain, 0u);
  EXPECT_GT(sensed, 0u);
}

}  // namespace
}  // namespace swarm::world

namespace swarm::world {
namespace {

using testing::drive_robot0;

TEST(World, OdometryErrorDrawnInsideAZoneLastsUntilTheRobotComesBack) {
  Scenario s = small_scenario();
  s.mutable_noise()->set_odometry_error(0.4);
  Layout l = make_layout(s);
  const Vec2 zone = l.depots[0].position;
  l.robots[0].position = zone;  // the trip starts inside the zone, as every trip does
  World w(s, l);
  Command c;
  c.goal_seq = 1;
  c.goal_remembered = true;
  c.goal = zone + Vec2(2, 0);
  Sense out = drive_robot0(w, zone + Vec2(2, 0), c);
  const Vec2 error = out.position - out.radio_position;
  EXPECT_GT(error.norm(), 0.0);  // survived the ticks spent leaving the zone
  Sense back = drive_robot0(w, zone, c);
  EXPECT_EQ(back.position, back.radio_position);  // relocalised on entering
}

TEST(World, ObstaclesAreSensedLikeRobotsAndPushRobotsOut) {
  Scenario s = small_scenario();
  auto* o = s.add_obstacles();
  o->mutable_centre()->set_x(1.0);
  o->mutable_centre()->set_y(4.0);
  o->set_width_m(1.0);
  o->set_height_m(0.5);
  Layout l = make_layout(s);
  l.robots[0].position = {1.0, 3.6};  // 0.15 m below the box
  World w(s, l);
  Sense se;
  w.sense(0, se);
  ASSERT_GE(se.neighbors.size(), 1u);
  EXPECT_NEAR(se.neighbors[0].offset.y(), 0.15, 1e-9);
  // Driving into it: the world keeps the robot outside the box (Bullet contact).
  Command c;
  drive_robot0(w, Vec2(1.0, 4.0), c, 200);
  w.sense(0, se);
  EXPECT_LT(se.radio_position.y(), 3.75 - 0.085 + 0.02);
  // No resource lies in it.
  for (std::uint32_t id = 0; id < w.resources().size(); ++id)
    EXPECT_FALSE(l.obstacles[0].contains(w.resources()[id].position));
}

TEST(World, MovingDepotsMoveAtTheirSpeedOnlyWhenTheAlgorithmLetsThem) {
  Scenario s = small_scenario();
  s.set_algorithm(scenario::MPFA_DYNAMIC);
  const Layout l = make_layout(s);
  World w(s, l);
  const std::size_t d0 = l.robots.size();
  Command c;
  c.goal = l.depots[0].position + Vec2(1, 0);
  c.linear_speed = s.depots().speed_mps();
  std::vector<const Command*> cmds(w.bodies().size(), nullptr);
  cmds[d0] = &c;
  for (int t = 0; t < 32; ++t) w.step(cmds);
  EXPECT_NEAR(w.depot_position(0).x() - l.depots[0].position.x(), s.depots().speed_mps(), 1e-9);
  Sense se;
  w.sense(0, se);
  bool seen = false;
  for (const auto& b : se.beacons)
    if (b.depot == 0)
      seen = distance_sq(b.position - se.position, w.depot_position(0) - se.radio_position) < 1e-18;
  EXPECT_TRUE(seen);  // robots see the zone where it is now
  // A static algorithm's zones do not move, and the command is counted as rejected.
  Scenario st = small_scenario();
  World ws(st, make_layout(st));
  ws.step(cmds);
  EXPECT_EQ(ws.depot_position(0), l.depots[0].position);
  EXPECT_EQ(ws.metrics().commands_rejected, 1u);
}

TEST(World, GlobalStaticZonesStartAtTheKMeansCentroids) {
  Scenario s = small_scenario();
  s.set_algorithm(scenario::MPFA_GLOBAL_STATIC);
  s.mutable_resources()->set_distribution(scenario::CLUSTERED);
  s.mutable_resources()->set_count(256);
  const Layout l = make_layout(s);
  World w(s, l);
  // Each zone sits at the mean of the resources nearest to it (a Lloyd fixed point).
  std::vector<Vec2> sum(l.depots.size(), Vec2(0, 0));
  std::vector<int> n(l.depots.size(), 0);
  for (std::uint32_t id = 0; id < w.resources().size(); ++id) {
    const Vec2 p = w.resources()[id].position;
    std::uint32_t best = 0;
    for (std::uint32_t j = 1; j < l.depots.size(); ++j)
      if (distance_sq(p, w.depot_position(j)) < distance_sq(p, w.depot_position(best))) best = j;
    sum[best] += p;
    ++n[best];
  }
  for (std::uint32_t j = 0; j < l.depots.size(); ++j) {
    ASSERT_GT(n[j], 0);
    EXPECT_NEAR(std::sqrt(distance_sq(sum[j] / n[j], w.depot_position(j))), 0.0, 1e-9);
  }
  Sense se;
  w.sense(l.robots.size(), se);
  EXPECT_TRUE(se.has_oracle_goal);  // global information, told to the depot
  Scenario dyn = s;
  dyn.set_algorithm(scenario::MPFA_DYNAMIC);
  World wd(dyn, make_layout(dyn));
  wd.sense(l.robots.size(), se);
  EXPECT_FALSE(se.has_oracle_goal);  // and to no other algorithm's
}

TEST(World, DeliveryDepotsLoadAtTheirSourceAndCollectAtTheCentre) {
  Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/ch6-set3-r4.yaml");
  const Layout l = make_layout(s);
  ASSERT_TRUE(l.transport);
  World w(s, l);
  const std::size_t R = l.robots.size();
  // Robot 0 brings one resource to its region's zone: held there, not yet collected.
  std::uint32_t first_delivery = 0;
  for (std::uint32_t j = 0; j < l.depots.size(); ++j)
    if (l.depots[j].role == DepotRole::kDelivery &&
        l.depots[j].source == std::int32_t(l.robots[0].home_depot)) {
      first_delivery = j;
      break;
    }
  ASSERT_GT(first_delivery, 0u);
  std::uint32_t resource = 0;
  Vec2 rp = w.resources()[0].position;
  Command c;
  drive_robot0(w, rp + Vec2(0.1, 0), c);  // within pickup radius
  ASSERT_TRUE(testing::pick_up_robot0(w, resource).carrying);
  std::vector<const Command*> cmds(w.bodies().size(), nullptr);
  Command d;
  const std::uint32_t home = l.robots[0].home_depot;
  drive_robot0(w, l.depots[home].position, d);
  d = Command{};
  d.drop = true;
  cmds[0] = &d;
  w.step(cmds);
  EXPECT_EQ(w.metrics().resources_collected, 0u);  // ch. 6: collected means at the centre
  EXPECT_EQ(w.depot_load(home), 1u);
  // The delivery depot docks at the zone, loads it, carries it to the centre and unloads.
  cmds[0] = nullptr;
  Command t;
  t.pickup = true;
  t.goal = l.depots[home].position;
  t.linear_speed = s.transport().depot_speed_mps();
  cmds[R + first_delivery] = &t;
  for (int k = 0; k < 400 && w.depot_load(first_delivery) == 0; ++k) w.step(cmds);
  EXPECT_EQ(w.depot_load(first_delivery), 1u);
  EXPECT_EQ(w.depot_load(home), 0u);
  t = Command{};
  t.drop = true;
  t.goal = l.depots[0].position;  // the root: the central collection zone
  t.linear_speed = s.transport().depot_speed_mps();
  for (int k = 0; k < 2000 && w.metrics().resources_collected == 0; ++k) w.step(cmds);
  EXPECT_EQ(w.metrics().resources_collected, 1u);
  EXPECT_EQ(w.depot_load(first_delivery), 0u);
  EXPECT_EQ(w.depot_load(0), 1u);
  // Faster than its speed is refused.
  t.linear_speed = 10;
  const auto rejected = w.metrics().commands_rejected;
  w.step(cmds);
  EXPECT_EQ(w.metrics().commands_rejected, rejected + 1);
}

}  // namespace
}  // namespace swarm::world
