// The chapter 5-6 collision rule (agent/motion.hpp, ProximityAvoidance) on hand-made proximity
// readings, and the foot-bot ring that the world computes them with (core/proximity.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "agent/motion.hpp"
#include "core/proximity.hpp"

namespace swarm::agent {
namespace {

constexpr double kRim = 0.085;

RobotConfig config() {
  RobotConfig c;
  c.collision_rule = scenario::PROXIMITY;
  return c;
}

// A robot at the origin facing +x, with foot-bot neighbours at (distance, bearing in degrees).
Sense sense(std::uint32_t tick, std::initializer_list<std::pair<double, double>> neighbours) {
  Sense s;
  s.tick = tick;
  proximity::Ring ring(Vec2(0, 0), 0.0, kRim);
  for (const auto& [d, deg] : neighbours) ring.disc(d * unit(deg * kPi / 180), kRim);
  ring.read(s.proximity);
  return s;
}

// What the task asks for in these tests: drive straight on.
constexpr motion::Motion kTask{0.16, 0.0};

TEST(ProximityRing, ReadsAsTheFootBot) {
  EXPECT_EQ(proximity::reading(0.0), 1.0);
  EXPECT_NEAR(proximity::reading(0.1), 0.1, 1e-3);  // end of the ray
  const Sense s = sense(0, {{0.2, 0}});             // 3 cm rim to rim, dead ahead
  ASSERT_EQ(s.proximity.size(), proximity::kRays);
  // The four front rays (+-7.5, +-22.5 degrees) see it, symmetrically; no other ray does.
  EXPECT_GT(s.proximity[0], s.proximity[1]);
  EXPECT_GT(s.proximity[1], 0.0);
  EXPECT_NEAR(s.proximity[0], s.proximity[23], 1e-12);
  EXPECT_NEAR(s.proximity[1], s.proximity[22], 1e-12);
  for (std::size_t i = 2; i < 22; ++i) EXPECT_EQ(s.proximity[i], 0.0) << "ray " << i;
  // Out of reach: 0.1 m beyond both rims.
  const Sense far = sense(0, {{2 * kRim + proximity::kRange + 0.001, 0}});
  for (double r : far.proximity) EXPECT_EQ(r, 0.0);
}

TEST(ProximityRing, BoxesAreSeenAlongTheRays) {
  Sense s;
  proximity::Ring ring(Vec2(0, 0), kPi / 2, kRim);  // facing +y
  ring.box({-1, 0.12, 1, 0.5});                     // a wall 3.5 cm beyond the rim
  ring.read(s.proximity);
  EXPECT_NEAR(s.proximity[0],
              proximity::reading((0.12 - kRim * std::cos(kPi / 24)) / std::cos(kPi / 24)), 1e-12);
  EXPECT_EQ(s.proximity[12], 0.0);  // behind
}

TEST(ProximityAvoidance, ARobotAheadOrAtThirtyDegreesTriggersAClockwiseTurn) {
  const RobotConfig c = config();
  for (double bearing : {0.0, 30.0, -30.0}) {
    motion::ProximityAvoidance a;
    Rng rng(1);
    const motion::Motion m = a.apply(c, sense(5, {{0.2, bearing}}), kTask, rng);
    EXPECT_TRUE(a.active()) << bearing;
    EXPECT_EQ(m.v, 0.0) << bearing;
    // Both branches of the research code turn right, towards an obstacle on the right too.
    EXPECT_LT(m.w, 0.0) << bearing;
  }
}

TEST(ProximityAvoidance, ARobotAtSixtyDegreesOrBehindIsIgnored) {
  const RobotConfig c = config();
  for (double bearing : {60.0, -60.0, 180.0, 120.0}) {
    motion::ProximityAvoidance a;
    Rng rng(1);
    const motion::Motion m = a.apply(c, sense(5, {{0.2, bearing}}), kTask, rng);
    EXPECT_FALSE(a.active()) << bearing;
    EXPECT_EQ(m.v, kTask.v) << bearing;
    EXPECT_EQ(m.w, kTask.w) << bearing;
  }
}

// After a detection: the rest of the turn (driven forward during the random delay), then one
// search step forward, then the task again; only the detecting tick counts as collision.
TEST(ProximityAvoidance, TurnsThenStepsWithTheRandomDelay) {
  const RobotConfig c = config();
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    motion::ProximityAvoidance a;
    Rng rng(seed), copy(seed);
    const std::uint32_t t0 = 100;
    const std::uint32_t forward_until =
        t0 + static_cast<std::uint32_t>(copy.uniform() * c.tick_rate_hz);
    a.apply(c, sense(t0, {{0.2, 30.0}}), kTask, rng);
    const auto turn =
        static_cast<std::uint32_t>(std::ceil(30.0 * kPi / 180 / c.rotation_speed * c.tick_rate_hz));
    const auto step =
        static_cast<std::uint32_t>(std::ceil(c.search_step / c.forward_speed * c.tick_rate_hz));
    std::uint32_t t = t0 + 1;
    for (; t < t0 + turn; ++t) {
      const motion::Motion m = a.apply(c, sense(t, {}), kTask, rng);
      EXPECT_FALSE(a.active());
      if (t <= forward_until) {
        EXPECT_EQ(m.v, c.forward_speed) << "seed " << seed << " tick " << t;
        EXPECT_EQ(m.w, 0.0);
      } else {
        EXPECT_EQ(m.v, 0.0) << "seed " << seed << " tick " << t;
        EXPECT_LT(m.w, 0.0);
      }
    }
    for (; t < t0 + turn + step; ++t) {
      const motion::Motion m = a.apply(c, sense(t, {}), motion::Motion{0.0, 0.0}, rng);
      EXPECT_EQ(m.v, c.forward_speed) << "seed " << seed << " tick " << t;  // the pushed step
    }
    const motion::Motion back = a.apply(c, sense(t, {}), motion::Motion{0.05, 0.1}, rng);
    EXPECT_EQ(back.v, 0.05);
    EXPECT_EQ(back.w, 0.1);
  }
}

TEST(ProximityAvoidance, TheTasksTurnsAreDrivenForwardDuringTheDelay) {
  const RobotConfig c = config();
  motion::ProximityAvoidance a;
  Rng rng(3), copy(3);
  const std::uint32_t forward_until =
      10 + static_cast<std::uint32_t>(copy.uniform() * c.tick_rate_hz);
  a.apply(c, sense(10, {{0.2, 0.0}}), kTask, rng);  // dead ahead: a turn of at most a tick
  std::uint32_t t = 11;
  // Past the turn and the step, a turn on the spot the task asks for is still driven forward.
  while (t < 11 + 20) a.apply(c, sense(t++, {}), kTask, rng);
  const motion::Motion spin{0.0, 1.0};
  for (; t < 60; ++t) {
    const motion::Motion m = a.apply(c, sense(t, {}), spin, rng);
    if (t <= forward_until)
      EXPECT_EQ(m.v, c.forward_speed) << t;
    else
      EXPECT_EQ(m.w, 1.0) << t;
  }
}

TEST(ProximityAvoidance, RechecksEveryTickAndRestartsTheTurn) {
  const RobotConfig c = config();
  motion::ProximityAvoidance a;
  Rng rng(7);
  a.apply(c, sense(0, {{0.2, 30.0}}), kTask, rng);  // a long turn begins
  const Sense again = sense(1, {{0.2, 10.0}});
  a.apply(c, again, kTask, rng);  // still ahead: the turn restarts, shorter
  EXPECT_TRUE(a.active());
  const Vec2 v = proximity::mean_vector(again.proximity);
  const double angle = std::atan2(v.y(), v.x());
  ASSERT_LT(angle, 20.0 * kPi / 180);
  const auto turn =
      static_cast<std::uint32_t>(std::ceil(angle / c.rotation_speed * c.tick_rate_hz));
  const auto step =
      static_cast<std::uint32_t>(std::ceil(c.search_step / c.forward_speed * c.tick_rate_hz));
  // (turn - 1) ticks of turning left, then the step, then the task's own motion.
  std::uint32_t overridden = 0;
  for (std::uint32_t t = 2; t < 80; ++t) {
    const motion::Motion m = a.apply(c, sense(t, {}), motion::Motion{0.01, 0.0}, rng);
    if (m.v != 0.01) ++overridden;
  }
  EXPECT_EQ(overridden, turn - 1 + step);
}

TEST(ProximityAvoidance, CountsOnlyDetectingTicksAsCollisionTime) {
  RobotConfig c = config();
  motion::Avoidance a;
  a.set_rule(scenario::PROXIMITY);
  Rng rng(1);
  std::uint32_t avoiding = 0;
  for (std::uint32_t t = 0; t < 40; ++t) {
    Command cmd;
    const Sense s = t < 3 ? sense(t, {{0.2, 20.0}}) : sense(t, {});
    motion::drive(cmd, a, c, s, 0.0, kTask, /*moving=*/false, Activity::kAtDepot, rng);
    if (cmd.activity == Activity::kAvoiding) ++avoiding;
  }
  EXPECT_EQ(avoiding, 3u);  // in every phase (here: at the depot), and only while it detects
}

}  // namespace
}  // namespace swarm::agent

namespace swarm::agent {
namespace {

RobotConfig iant_config() {
  RobotConfig c;
  c.collision_rule = scenario::IANT;
  c.avoidance_cone = 15 * kPi / 180;
  c.rotation_speed = 1.9;  // 13.3 cm/s wheels spinning in place
  return c;
}

Sense ring_sense(std::uint32_t tick, std::initializer_list<std::pair<double, double>> neighbours) {
  Sense s;
  s.tick = tick;
  proximity::Ring ring(Vec2(0, 0), 0.0, 0.085);
  for (const auto& [d, deg] : neighbours) ring.disc(d * unit(deg * kPi / 180), 0.085);
  ring.read(s.proximity);
  return s;
}

TEST(IantAvoidance, ArcsAwayFromTheSideTheMeanVectorPointsTo) {
  const RobotConfig c = iant_config();
  for (double bearing : {40.0, 90.0, 150.0, -40.0, -90.0, 180.0}) {
    motion::IantAvoidance a;
    Rng rng(1);
    const motion::Motion m = a.apply(c, ring_sense(3, {{0.2, bearing}}), {0.16, 0.0}, rng);
    EXPECT_TRUE(a.active()) << bearing;
    EXPECT_NEAR(m.v, 0.75 * 1.9 * 0.07, 1e-12) << bearing;  // an arc, not a turn on the spot
    const double angle = std::atan2(std::sin(bearing * kPi / 180), std::cos(bearing * kPi / 180));
    EXPECT_EQ(m.w<0, angle> 0) << bearing;  // obstacle on the left: arc right, and back
  }
}

TEST(IantAvoidance, OnlyAFaintReadingDeadAheadIsIgnored) {
  const RobotConfig c = iant_config();
  motion::IantAvoidance a;
  Rng rng(1);
  // Nearly out of reach straight ahead: the two front rays read little, the mean stays short.
  const Sense faint = ring_sense(3, {{0.26, 0.0}});
  ASSERT_GT(proximity::mean_vector(faint.proximity).norm(), 0.0);
  a.apply(c, faint, {0.16, 0.0}, rng);
  EXPECT_FALSE(a.active());
  // Even 3 cm ahead the mean of the four front rays stays below 0.05: the rule lets it be.
  a.apply(c, ring_sense(4, {{0.2, 0.0}}), {0.16, 0.0}, rng);
  EXPECT_FALSE(a.active()) << "0.038 is below the 0.05 threshold";
  a.apply(c, ring_sense(5, {{0.18, 0.0}, {0.2, 30.0}}), {0.16, 0.0}, rng);
  EXPECT_TRUE(a.active());
}

TEST(IantAvoidance, HoldsOffHeadingCorrectionForTheRandomDelay) {
  const RobotConfig c = iant_config();
  motion::IantAvoidance a;
  Rng rng(5), copy(5);
  const std::uint32_t until = 10 + static_cast<std::uint32_t>(copy.uniform() * c.tick_rate_hz);
  a.apply(c, ring_sense(10, {{0.2, 90.0}}), {0.0, 1.0}, rng);
  for (std::uint32_t t = 11; t < 50; ++t) {
    const motion::Motion m = a.apply(c, ring_sense(t, {}), {0.0, 1.0}, rng);
    if (t <= until) {
      EXPECT_EQ(m.v, c.forward_speed) << t;  // straight on, not the task's turn
      EXPECT_EQ(m.w, 0.0) << t;
    } else {
      EXPECT_EQ(m.w, 1.0) << t;
    }
  }
}

}  // namespace
}  // namespace swarm::agent
