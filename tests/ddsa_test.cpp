// agent/: the DDSA's spiral legs (eqs. 7.1-7.2), its clamped resumable cursor, and the DDSA
// controller driven by hand-made Senses on an ideal (noise-free, collision-free) body.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <vector>

#include "agent/ddsa_controller.hpp"
#include "agent/ddsa_spiral.hpp"

namespace swarm::agent {
namespace {

constexpr double kEps = 1e-12;

void expect_point(const Vec2& got, double x, double y, double tol = kEps) {
  EXPECT_NEAR(got.x(), x, tol);
  EXPECT_NEAR(got.y(), y, tol);
}

// ---- eqs. 7.1-7.2 ----------------------------------------------------------------------

TEST(DdsaLegSteps, MatchHandComputedTable) {
  // {r, i, c, F^N, F^S}: F^N = i (c = 1) or (2c - 3) r + 2i; F^S = 2i (c = 1) or F^N + r.
  struct Row {
    std::uint32_t r, i, c, north, south;
  };
  const Row rows[] = {
      {1, 1, 1, 1, 2}, {1, 1, 2, 3, 4},  {1, 1, 3, 5, 6},    // r = 1
      {2, 1, 1, 1, 2}, {2, 1, 2, 4, 6},  {2, 1, 3, 8, 10},   // r = 2, i = 1
      {2, 2, 1, 2, 4}, {2, 2, 2, 6, 8},  {2, 2, 3, 10, 12},  // r = 2, i = 2
      {3, 1, 1, 1, 2}, {3, 1, 2, 5, 8},  {3, 1, 3, 11, 14},  // r = 3, i = 1
      {3, 2, 1, 2, 4}, {3, 2, 2, 7, 10}, {3, 2, 3, 13, 16},  // r = 3, i = 2
      {3, 3, 1, 3, 6}, {3, 3, 2, 9, 12}, {3, 3, 3, 15, 18},  // r = 3, i = 3
  };
  for (const Row& w : rows) {
    SCOPED_TRACE(testing::Message() << "r=" << w.r << " i=" << w.i << " c=" << w.c);
    EXPECT_EQ(ddsa_leg_steps('N', w.c, w.i, w.r), w.north);
    EXPECT_EQ(ddsa_leg_steps('E', w.c, w.i, w.r), w.north);  // F^E = F^N
    EXPECT_EQ(ddsa_leg_steps('S', w.c, w.i, w.r), w.south);
    EXPECT_EQ(ddsa_leg_steps('W', w.c, w.i, w.r), w.south);  // F^W = F^S
  }
}

TEST(DdsaLegSteps, RejectsBadArguments) {
  EXPECT_THROW(ddsa_leg_steps('X', 1, 1, 1), std::invalid_argument);
  EXPECT_THROW(ddsa_leg_steps('N', 0, 1, 1), std::invalid_argument);
  EXPECT_THROW(ddsa_leg_steps('N', 1, 0, 1), std::invalid_argument);
  EXPECT_THROW(ddsa_leg_steps('N', 1, 3, 2), std::invalid_argument);
  EXPECT_THROW(DdsaSpiral(1, 1, 0.0, {0, 0}, Rect::centred(10, 10)), std::invalid_argument);
  EXPECT_THROW(DdsaSpiral(2, 1, 1.0, {0, 0}, Rect::centred(10, 10)), std::invalid_argument);
}

// ---- the spiral cursor -------------------------------------------------------------------

const Rect kHuge = Rect::centred(1000, 1000);

TEST(DdsaSpiral, OneRobotVisitsTheSquareSpiral) {
  DdsaSpiral sp(1, 1, 1.0, {0, 0}, kHuge);
  expect_point(sp.leg().from, 0, 0);
  expect_point(sp.start(), 0, 0);
  const double want[][2] = {{0, 1},  {1, 1},   {1, -1}, {-1, -1}, {-1, 2}, {2, 2},
                            {2, -2}, {-2, -2}, {-2, 3}, {3, 3},   {3, -3}, {-3, -3}};
  const char dirs[] = {'N', 'E', 'S', 'W'};
  for (std::size_t k = 0; k < std::size(want); ++k) {
    SCOPED_TRACE(k);
    EXPECT_EQ(sp.leg_index(), k);
    EXPECT_EQ(sp.leg().direction, dirs[k % 4]);
    EXPECT_EQ(sp.leg().circuit, k / 4 + 1);
    expect_point(sp.target(), want[k][0], want[k][1]);
    sp.advance();
  }
}

TEST(DdsaSpiral, LegLengthsAreTheEquationsTimesTheGap) {
  const double g = 0.41;
  for (std::uint32_t r = 1; r <= 4; ++r) {
    for (std::uint32_t i = 1; i <= r; ++i) {
      DdsaSpiral sp(i, r, g, {1.5, -2.0}, kHuge);
      expect_point(sp.leg().from, 1.5, -2.0);
      for (int k = 0; k < 40; ++k) {
        const SpiralLeg& l = sp.leg();
        EXPECT_NEAR((l.to - l.from).norm(), g * ddsa_leg_steps(l.direction, l.circuit, i, r), 1e-9);
        const Vec2 prev_to = l.to;
        sp.advance();
        expect_point(sp.leg().from, prev_to.x(), prev_to.y());  // legs join end to start
      }
    }
  }
}

TEST(DdsaSpiral, ThreeRobotsInterlock) {
  const std::uint32_t r = 3;
  std::set<long> north_lines, east_lines;
  for (std::uint32_t i = 1; i <= r; ++i) {
    DdsaSpiral sp(i, r, 1.0, {0, 0}, kHuge);
    // Distinct first legs: robot i goes i steps north.
    expect_point(sp.target(), 0, i);
    for (std::uint32_t c = 1; c <= 4; ++c) {
      sp.advance();  // E leg of circuit c runs on y = (c - 1) r + i
      north_lines.insert(std::lround(sp.leg().from.y()));
      EXPECT_NEAR(sp.leg().from.y(), (c - 1.0) * r + i, kEps);
      sp.advance();  // S leg on x = (c - 1) r + i
      east_lines.insert(std::lround(sp.leg().from.x()));
      sp.advance();
      sp.advance();
    }
  }
  // 3 robots x 4 circuits: every ring 1..12 taken exactly once, on both sides.
  EXPECT_EQ(north_lines.size(), 12u);
  EXPECT_EQ(*north_lines.begin(), 1);
  EXPECT_EQ(*north_lines.rbegin(), 12);
  EXPECT_EQ(east_lines, north_lines);
}

TEST(DdsaSpiral, WaypointsAreClampedToTheAreaAndTheSweepEnds) {
  const Rect area{-2.5, -2.5, 2.5, 2.5};
  DdsaSpiral sp(1, 1, 1.0, {0, 0}, area);
  int legs = 0;
  while (!sp.exhausted() && legs < 1000) {
    const SpiralLeg& l = sp.leg();
    EXPECT_TRUE(area.contains(l.from));
    EXPECT_TRUE(area.contains(l.to));
    EXPECT_GT((l.to - l.from).norm(), 0.0);
    ++legs;
    sp.advance();
  }
  ASSERT_TRUE(sp.exhausted());
  // Circuit 3's west line (x = -2) is inside; circuit 4 runs wholly on the boundary; circuit 5
  // would repeat it.
  EXPECT_EQ(legs, 16);
  EXPECT_EQ(sp.leg().circuit, 4u);
  expect_point(sp.leg().to, -2.5, -2.5);
  sp.restart();
  EXPECT_FALSE(sp.exhausted());
  EXPECT_EQ(sp.leg_index(), 0u);
  EXPECT_EQ(sp.passes(), 1u);
  expect_point(sp.target(), 0, 1);
}

TEST(DdsaSpiral, ALegLeavingTheAreaRunsAlongItsBoundary) {
  const Rect area{-10, -10, 10, 1.5};  // north wall between rings 1 and 2
  DdsaSpiral sp(1, 1, 1.0, {0, 0}, area);
  for (int k = 0; k < 4; ++k) sp.advance();
  expect_point(sp.target(), -1, 1.5);  // circuit 2's N leg stops at the wall
  sp.advance();
  expect_point(sp.leg().from, -1, 1.5);
  expect_point(sp.target(), 2, 1.5);  // E leg along the wall
  sp.advance();
  expect_point(sp.target(), 2, -2);  // back into the area
}

TEST(DdsaSpiral, RemembersWhereAlongTheLegItLeft) {
  DdsaSpiral sp(1, 1, 1.0, {0, 0}, kHuge);
  sp.advance();
  sp.advance();  // S leg (1, 1) -> (1, -1)
  sp.mark({1.1, 0.2});
  EXPECT_NEAR(sp.resume_along(), 0.8, kEps);
  expect_point(sp.resume_point(), 1, 0.2);
  sp.mark({5, 5});  // beyond the leg's start: clamped onto it
  expect_point(sp.resume_point(), 1, 1);
}

// ---- the controller ----------------------------------------------------------------------

RobotConfig config() {
  RobotConfig c;
  c.forage_area = Rect::centred(10, 10).inset(0.085);
  return c;
}

constexpr double kGap = 0.41;
constexpr double kZone = 0.25;

// One robot on an ideal body: commands integrate exactly as the world does (position along the
// old heading, then the turn), with one collection zone of radius 0.25 at the origin.
struct Sim {
  DdsaController c;
  Vec2 pos;
  double heading = 0;
  std::uint32_t tick = 0;
  bool carrying = false;
  Inbox in;
  Outbox out;

  Sense sense() const {
    Sense s;
    s.tick = tick;
    s.body = robot_key(c.index());
    s.position = s.radio_position = pos;
    s.heading = heading;
    s.carrying = carrying;
    s.beacons.push_back({0, Vec2(0, 0), kZone});
    return s;
  }
  Command step(const Sense& s) {
    out.clear();
    const Command cmd = c.step(s, in, out);
    EXPECT_TRUE(out.pheromones.empty());
    EXPECT_TRUE(out.depot_status.empty());
    const double hz = config().tick_rate_hz;
    pos += (cmd.linear_speed / hz) * unit(heading);
    heading = wrap_angle(heading + cmd.angular_speed / hz);
    ++tick;
    return cmd;
  }
  Command step() { return step(sense()); }
};

Sim make(Vec2 pos, std::uint32_t index = 0, std::uint32_t robots = 1, RobotConfig cfg = config()) {
  return Sim{DdsaController(index, robots, cfg, kGap, {0, 0}, Rng(1, Stream::kRobot, index), 0),
             pos,
             0,
             0,
             false,
             {},
             {}};
}

TEST(DdsaController, DepartsToTheNestThenFollowsItsSpiral) {
  Sim s = make({1, 0});
  const Command c = s.step();
  EXPECT_EQ(c.activity, Activity::kDeparting);
  EXPECT_EQ(s.c.phase(), DdsaPhase::kDeparting);
  EXPECT_FALSE(s.c.resuming());
  EXPECT_FALSE(c.goal_remembered);
  expect_point(s.c.target(), 0, 0);
  EXPECT_GT(std::abs(c.angular_speed), 0.0);  // facing away from the nest: turns first
  for (int t = 0; t < 400 && s.c.phase() != DdsaPhase::kSearching; ++t) s.step();
  ASSERT_EQ(s.c.phase(), DdsaPhase::kSearching);
  EXPECT_LE(s.pos.norm(), kZone);       // entered the zone
  expect_point(s.c.target(), 0, kGap);  // the first leg: i = 1 step north
  EXPECT_EQ(s.step().activity, Activity::kSearching);
}

TEST(DdsaController, EachRobotTakesItsOwnArm) {
  for (std::uint32_t index = 0; index < 3; ++index) {
    Sim s = make({0.1, 0}, index, 3);  // already inside the zone
    s.step();
    ASSERT_EQ(s.c.phase(), DdsaPhase::kSearching);
    expect_point(s.c.target(), 0, kGap * (index + 1));
  }
}

TEST(DdsaController, PicksUpCarriesHomeReturnsToTheFindAndResumesTheLeg) {
  Sim s = make({1, 0});
  // Sweep to the middle of circuit 1's S leg, (0.41, 0.41) -> (0.41, -0.41).
  for (int t = 0; t < 4000 && !(s.c.spiral().leg_index() == 2 && s.pos.y() < 0.1); ++t) {
    ASSERT_NE(s.c.phase(), DdsaPhase::kReturning);
    s.step();
  }
  ASSERT_EQ(s.c.spiral().leg_index(), 2u);
  ASSERT_EQ(s.c.phase(), DdsaPhase::kSearching);
  const Vec2 leg_target = s.c.target();
  expect_point(leg_target, kGap, -kGap);
  const Vec2 found = s.pos;

  // A resource just ahead, within the pickup radius: picked up, standing still.
  Sense with = s.sense();
  with.resources.push_back({42, found + 0.08 * unit(s.heading)});
  Command c = s.step(with);
  EXPECT_TRUE(c.pickup);
  EXPECT_EQ(c.resource, 42u);
  EXPECT_EQ(c.linear_speed, 0.0);

  // The world confirms: carrying, it heads for the nest.
  s.carrying = true;
  c = s.step();
  EXPECT_EQ(s.c.phase(), DdsaPhase::kReturning);
  EXPECT_EQ(c.activity, Activity::kReturning);
  EXPECT_FALSE(c.goal_remembered);
  ASSERT_TRUE(s.c.has_find());
  expect_point(s.c.find_position(), found.x(), found.y());
  EXPECT_EQ(s.c.return_depot(), 0u);

  // Drops once inside the zone.
  bool dropped = false;
  for (int t = 0; t < 2000 && !dropped; ++t) {
    const Vec2 before = s.pos;
    c = s.step();
    if (c.drop) {
      dropped = true;
      EXPECT_LT(before.norm(), kZone);
      EXPECT_EQ(c.activity, Activity::kAtDepot);
      EXPECT_EQ(c.linear_speed, 0.0);
    } else {
      EXPECT_EQ(c.activity, Activity::kReturning);
    }
  }
  ASSERT_TRUE(dropped);
  const std::uint32_t drop_seq = c.goal_seq;

  // Back to the find: a trip to a remembered place.
  s.carrying = false;
  c = s.step();
  EXPECT_EQ(s.c.phase(), DdsaPhase::kDeparting);
  EXPECT_EQ(c.activity, Activity::kDeparting);
  EXPECT_TRUE(s.c.resuming());
  EXPECT_TRUE(c.goal_remembered);
  EXPECT_NE(c.goal_seq, drop_seq);
  expect_point(c.goal, found.x(), found.y());
  const std::uint32_t trip_seq = c.goal_seq;
  for (int t = 0; t < 2000 && s.c.phase() == DdsaPhase::kDeparting; ++t) {
    c = s.step();
    EXPECT_EQ(c.goal_seq, trip_seq);  // one remembered trip: one odometry error draw
  }
  ASSERT_EQ(s.c.phase(), DdsaPhase::kSearching);
  EXPECT_LE((s.pos - found).norm(), config().target_tolerance + 0.01);

  // It resumes the very leg it left, towards the same end.
  EXPECT_EQ(s.c.spiral().leg_index(), 2u);
  expect_point(s.c.target(), leg_target.x(), leg_target.y());
  EXPECT_NEAR(s.c.spiral().resume_point().x(), kGap, 1e-9);
  EXPECT_NEAR(s.c.spiral().resume_point().y(), found.y(), 1e-9);
  for (int t = 0; t < 2000 && s.c.spiral().leg_index() == 2; ++t) s.step();
  EXPECT_EQ(s.c.spiral().leg_index(), 3u);  // and finishes it
  EXPECT_LE((s.pos - leg_target).norm(), config().target_tolerance + 1e-9);
}

TEST(DdsaController, ARefusedPickupIsNotRetriedAndTheSweepGoesOn) {
  Sim s = make({0.1, 0});
  s.step();
  ASSERT_EQ(s.c.phase(), DdsaPhase::kSearching);
  Sense with = s.sense();
  with.resources.push_back({7, s.pos + Vec2(0.05, 0)});
  ASSERT_TRUE(s.step(with).pickup);
  with = s.sense();  // still carrying nothing: refused
  with.resources.push_back({7, s.pos + Vec2(0.05, 0)});
  const Command c = s.step(with);
  EXPECT_FALSE(c.pickup);
  EXPECT_EQ(s.c.phase(), DdsaPhase::kSearching);
  EXPECT_GT(std::abs(c.linear_speed) + std::abs(c.angular_speed), 0.0);
  // A different resource in reach is still taken.
  with = s.sense();
  with.resources.push_back({7, s.pos + Vec2(0.05, 0)});
  with.resources.push_back({8, s.pos + Vec2(0.06, 0)});
  const Command d = s.step(with);
  EXPECT_TRUE(d.pickup);
  EXPECT_EQ(d.resource, 8u);
}

TEST(DdsaController, IgnoresResourcesBeyondThePickupRadius) {
  Sim s = make({0.1, 0});
  s.step();
  Sense with = s.sense();
  with.resources.push_back({3, s.pos + Vec2(0.5, 0)});
  const Command c = s.step(with);
  EXPECT_FALSE(c.pickup);
  expect_point(s.c.target(), 0, kGap);  // no detour: still the spiral leg
}

TEST(DdsaController, ConeRuleAvoidsARobotAhead) {
  RobotConfig cone = config();
  cone.collision_rule = scenario::CONE;
  Sim s = make({0.1, 0}, 0, 1, cone);
  s.heading = kPi / 2;  // facing north, along the first leg
  s.step();
  Sense ahead = s.sense();
  ahead.neighbors.push_back({Vec2(0.02, 0.2)});
  const Command c = s.step(ahead);
  EXPECT_EQ(c.activity, Activity::kAvoiding);
  EXPECT_TRUE(s.c.avoiding());
  EXPECT_EQ(c.linear_speed, 0.0);
  EXPECT_GT(c.angular_speed, 0.0);  // obstacle slightly to the right: turn left
}

TEST(DdsaController, SkipsAWaypointInsideAnObstacle) {
  RobotConfig cfg = config();
  cfg.obstacles.push_back({0.3, 0.3, 0.6, 0.6});  // covers the corner (0.41, 0.41)
  Sim s = make({0.1, 0}, 0, 1, cfg);
  for (int t = 0; t < 2000 && s.c.spiral().leg_index() == 0; ++t) s.step();
  // The N leg's end reached, the E leg's end (0.41, 0.41) is unreachable: on to the S leg's.
  EXPECT_EQ(s.c.spiral().leg_index(), 2u);
  expect_point(s.c.target(), kGap, -kGap);
}

TEST(DdsaController, GivesUpALegItCannotProgressOn) {
  Sim s = make({0.1, 0});
  s.step();
  ASSERT_EQ(s.c.phase(), DdsaPhase::kSearching);
  ASSERT_EQ(s.c.spiral().leg_index(), 0u);
  // Pinned in place (a jam): the body does not move whatever it is told.
  const double hz = config().tick_rate_hz;
  const auto stall_ticks = static_cast<int>(30 * hz);
  for (int t = 1; t < stall_ticks; ++t) {
    Sense p = s.sense();
    p.position = Vec2(0.1, 0);
    s.c.step(p, s.in, s.out);
    ++s.tick;
  }
  EXPECT_EQ(s.c.spiral().leg_index(), 0u);
  Sense p = s.sense();
  p.position = Vec2(0.1, 0);
  s.c.step(p, s.in, s.out);
  EXPECT_EQ(s.c.spiral().leg_index(), 1u);  // 30 s without progress: the next leg
}

TEST(DdsaController, AfterSweepingTheWholeAreaItStartsAgainFromTheNest) {
  RobotConfig cfg = config();
  cfg.forage_area = Rect{-1, -1, 1, 1};
  Sim s = make({0.1, 0}, 0, 1, cfg);
  bool restarted = false;
  for (int t = 0; t < 20000 && !restarted; ++t) {
    s.step();
    ASSERT_TRUE(cfg.forage_area.contains(s.pos)) << "tick " << t;
    restarted = s.c.spiral().passes() == 1;
  }
  ASSERT_TRUE(restarted);
  EXPECT_EQ(s.c.phase(), DdsaPhase::kDeparting);
  EXPECT_FALSE(s.c.resuming());
  expect_point(s.c.target(), 0, 0);
  EXPECT_EQ(s.c.spiral().leg_index(), 0u);
}

TEST(DdsaController, SameInputsSameOutputs) {
  Sim a = make({1, -0.5}), b = make({1, -0.5});
  for (int t = 0; t < 1500; ++t) {
    const Command ca = a.step(), cb = b.step();
    ASSERT_EQ(ca.linear_speed, cb.linear_speed);
    ASSERT_EQ(ca.angular_speed, cb.angular_speed);
    ASSERT_EQ(ca.activity, cb.activity);
  }
}

}  // namespace
}  // namespace swarm::agent
