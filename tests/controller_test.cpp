// agent/: the CPFA / MPFA controller driven by hand-made Senses and inboxes.
#include <gtest/gtest.h>

#include <cmath>

#include "agent/cpfa_controller.hpp"

namespace swarm::agent {
namespace {

RobotConfig config() {
  RobotConfig c;
  c.forage_area = Rect::centred(10, 10).inset(0.085);
  c.probability_check_ticks = 1;  // sample p_s and p_r every tick in these tests
  return c;
}

ForagingParams params(double p_s, double p_r) {
  ForagingParams p = kCpfaStaticSet;
  p.p_switch_to_search = p_s;
  p.p_give_up = p_r;
  return p;
}

// A robot at `pos` with one collection zone of radius 0.25 at the origin.
Sense sense_at(std::uint32_t tick, Vec2 pos, double heading = 0) {
  Sense s;
  s.tick = tick;
  s.body = robot_key(0);
  s.position = s.radio_position = pos;
  s.heading = heading;
  s.beacons.push_back({0, Vec2(0, 0), 0.25});
  return s;
}

struct Driver {
  CpfaController c;
  Inbox in;
  Outbox out;
  Command step(const Sense& s) {
    out.clear();
    Command cmd = c.step(s, in, out);
    in.clear();
    return cmd;
  }
};

Driver make(double p_s, double p_r, std::uint64_t seed = 1, RobotConfig cfg = config(),
            ForagingParams p = {}) {
  if (p.lambda_pd == 0) p = params(p_s, p_r);
  return Driver{CpfaController(0, p, cfg, Rng(seed, Stream::kRobot, 0), 0), {}, {}};
}

TEST(Poisson, CdfMatchesClosedForm) {
  EXPECT_DOUBLE_EQ(poisson_cdf(0, 2.0), std::exp(-2.0));
  EXPECT_NEAR(poisson_cdf(2, 1.0), std::exp(-1.0) * 2.5, 1e-15);
  EXPECT_NEAR(poisson_cdf(2.9, 1.0), poisson_cdf(2, 1.0), 1e-15);  // floor(k)
  EXPECT_NEAR(poisson_cdf(60, 3.0), 1.0, 1e-12);
  EXPECT_EQ(poisson_cdf(-1, 3.0), 0.0);
  EXPECT_DOUBLE_EQ(poisson_cdf(5, 0.0), 1.0);  // lambda 0: always
}

TEST(Controller, DepartsThenSwitchesToSearchWithProbabilityOne) {
  Driver d = make(/*p_s=*/1.0, /*p_r=*/0.0);
  Command c = d.step(sense_at(0, {1, 0}));
  EXPECT_EQ(d.c.phase(), Phase::kSearching);
  EXPECT_FALSE(d.c.informed_search());
  EXPECT_EQ(c.activity, Activity::kSearching);
}

TEST(Controller, NeverSearchesWhenProbabilityIsZero) {
  Driver d = make(0.0, 0.0);
  for (std::uint32_t t = 0; t < 100; ++t) d.step(sense_at(t, {1, 0}));
  EXPECT_EQ(d.c.phase(), Phase::kDeparting);
}

TEST(Controller, PicksUpTheNearestSensedResourceInReach) {
  Driver d = make(1.0, 0.0);
  d.step(sense_at(0, {2, 2}));
  Sense s = sense_at(1, {2, 2});
  s.resources.push_back({17, Vec2(2.05, 2.0)});
  s.resources.push_back({18, Vec2(2.12, 2.0)});
  const Command c = d.step(s);
  EXPECT_TRUE(c.pickup);
  EXPECT_EQ(c.resource, 17u);
  EXPECT_EQ(c.linear_speed, 0.0);
}

TEST(Controller, ApproachesAResourceBeyondReach) {
  Driver d = make(1.0, 0.0);
  d.step(sense_at(0, {2, 2}));
  Sense s = sense_at(1, {2, 2}, kPi);  // facing away: it turns towards the resource first
  s.resources.push_back({5, Vec2(2.2, 2.0)});
  const Command c = d.step(s);
  EXPECT_FALSE(c.pickup);
  EXPECT_GT(std::abs(c.angular_speed), 0.0);
}

// Drives a robot through pickup and survey; returns it in the returning phase.
Driver found_resource(std::uint32_t density, ForagingParams p, RobotConfig cfg = config(),
                      std::uint64_t seed = 1) {
  Driver d = make(1.0, 0.0, seed, cfg, p);
  d.step(sense_at(0, {2, 2}));
  Sense s = sense_at(1, {2, 2});
  s.resources.push_back({3, Vec2(2.05, 2.0)});
  d.step(s);
  std::uint32_t t = 2;
  for (; t < 400 && d.c.phase() != Phase::kReturning; ++t) {
    Sense c = sense_at(t, {2, 2});
    c.carrying = true;
    c.carried_density = density;
    d.step(c);
  }
  EXPECT_EQ(d.c.phase(), Phase::kReturning);
  EXPECT_TRUE(d.c.has_site_fidelity());
  EXPECT_NEAR(d.c.site_fidelity().x(), 2.0, 1e-12);
  // The survey is one full turn at the rotation speed: about 2 pi / 1.33 s.
  EXPECT_NEAR((t - 2) / 32.0, kTwoPi / 1.33, 0.1);
  return d;
}

TEST(Controller, SurveysThenReturnsToTheNearestZone) {
  Driver d = found_resource(3, params(1, 0));
  Sense s = sense_at(500, {2, 2}, 0);
  s.carrying = true;
  const Command c = d.step(s);
  EXPECT_EQ(c.activity, Activity::kReturning);
  EXPECT_GT(std::abs(c.angular_speed), 0.0);  // turning towards the zone at the origin
  EXPECT_EQ(d.c.return_depot(), 0u);
}

TEST(Controller, AtTheZoneDropsLaysPheromoneAndUsesSiteFidelity) {
  ForagingParams p = params(1, 0);
  p.lambda_lp = 0;  // POIS(c, 0) = 1: always lay
  p.lambda_sf = 0;  // always return to the site
  Driver d = found_resource(4, p);
  Sense s = sense_at(600, {0.1, 0}, 0);
  s.carrying = true;
  const Command c = d.step(s);
  EXPECT_TRUE(c.drop);
  ASSERT_EQ(d.out.pheromones.size(), 1u);
  const Pheromone& visit = d.out.pheromones[0];
  EXPECT_EQ(visit.to, depot_key(0));
  ASSERT_EQ(visit.waypoints.size(), 1u);
  EXPECT_NEAR(visit.waypoints[0].position.x(), 2.0, 1e-12);
  EXPECT_EQ(visit.waypoints[0].density, 4u);
  EXPECT_FALSE(visit.has_sighting);  // the pheromone carries the find to a dynamic depot
  EXPECT_FALSE(visit.request);       // site fidelity: no need for the depot's list
  EXPECT_EQ(d.c.phase(), Phase::kDeparting);
  EXPECT_TRUE(d.c.informed_trip());
  EXPECT_TRUE(c.goal_remembered);
}

// A crowd standing on the remembered place: the robot never gets there, and after
// `informed_trip_patience` times the straight trip it searches where it is.
TEST(Controller, AnInformedTripThatCannotArriveBecomesASearch) {
  ForagingParams p = params(1, 0);
  p.lambda_sf = 0;  // always return to the site (2, 2)
  for (double patience : {3.0, 0.0}) {
    RobotConfig cfg = config();
    cfg.informed_trip_patience = patience;
    Driver d = make(1.0, 0.0, 1, cfg, p);
    d.step(sense_at(0, {2, 2}));
    Sense found = sense_at(1, {2, 2});
    found.resources.push_back({3, Vec2(2.05, 2.0)});
    d.step(found);
    std::uint32_t t = 2;
    for (; t < 2000 && d.c.phase() != Phase::kDeparting; ++t) {
      Sense c = sense_at(t, t < 400 ? Vec2(2, 2) : Vec2(0.1, 0));
      c.carrying = true;  // until the drop, which ends this loop
      c.carried_density = 4;
      d.step(c);
    }
    ASSERT_TRUE(d.c.informed_trip());
    const std::uint32_t left = t;
    // Held 1 m short of the site: it never arrives.
    for (; t < left + 3000 && d.c.phase() == Phase::kDeparting; ++t)
      d.step(sense_at(t, {1.3, 1.3}));
    const double straight_s = std::hypot(1.9, 2.0) / cfg.forward_speed + kPi / cfg.rotation_speed;
    if (patience > 0) {
      EXPECT_EQ(d.c.phase(), Phase::kSearching);
      EXPECT_TRUE(d.c.informed_search());
      EXPECT_NEAR((t - left) / 32.0, patience * straight_s, 0.1);
    } else {
      EXPECT_EQ(d.c.phase(), Phase::kDeparting);  // the research code's rule: only arriving ends it
    }
  }
}

// Shoved 0.5 m off its step's end by a crowd, a searching robot takes its next step after
// `search_step_patience` times the step's straight travel (a half turn and 0.08 m), on the next
// half second with timed steps; with 0 (the research code) it keeps heading for that end.
TEST(Controller, ASearchStepACrowdHoldsEndsAfterThePatience) {
  for (const auto& [timed, patience] : {std::pair{true, 3.0}, {false, 3.0}, {true, 0.0}}) {
    RobotConfig cfg = config();
    cfg.timed_search_steps = timed;
    cfg.search_step_patience = patience;
    Driver d = make(1.0, 0.0, 1, cfg);
    d.step(sense_at(0, {2, 2}));
    ASSERT_EQ(d.c.phase(), Phase::kSearching);
    const Vec2 first = d.c.search_step();
    std::uint32_t t = 1;
    for (; t < 2000 && d.c.search_step() == first; ++t) d.step(sense_at(t, {2.5, 2}));
    const double straight_s = cfg.search_step / cfg.forward_speed + kPi / cfg.rotation_speed;
    const auto deadline = static_cast<std::uint32_t>(std::ceil(patience * straight_s * 32));
    if (patience == 0) {
      EXPECT_EQ(t, 2000u);  // never
    } else if (timed) {
      EXPECT_GE(t - 1, deadline);
      EXPECT_LT(t - 1, deadline + 16);  // the first half second after the deadline
      EXPECT_EQ(t % 16, 0u);            // ticks 15, 31, ...: the clock starts at 1
    } else {
      EXPECT_EQ(t - 1, deadline);
    }
  }
}

// The research code's Searching() runs every half second and ends an uninformed step within
// sqrt(0.05) m of its end: a blocked robot still takes a new step on each half second, where
// with steps that end only on arrival it stays stuck on the one it cannot reach.
// The clock starts at 1 as in ARGoS (timing.controller_clock_start), so the half seconds fall
// on ticks 15, 31, ... of the world's clock; with 0, on 16, 32, ...
TEST(Controller, TimedSearchStepsEndOnTheHalfSecondEvenWhenBlocked) {
  for (const auto& [timed, clock_start] : {std::pair{true, 1u}, {true, 0u}, {false, 1u}}) {
    RobotConfig cfg = config();
    cfg.timed_search_steps = timed;
    cfg.clock_start = clock_start;
    Driver d = make(1.0, 0.0, 1, cfg);
    d.step(sense_at(0, {2, 2}));
    std::uint32_t changes = 0;
    Vec2 last = d.c.search_step();
    for (std::uint32_t t = 1; t < 161; ++t) {
      d.step(sense_at(t, {2, 2}));  // held in place
      ASSERT_EQ(d.c.phase(), Phase::kSearching);
      if (d.c.search_step() == last) continue;
      last = d.c.search_step();
      EXPECT_TRUE(timed) << "tick " << t;
      EXPECT_EQ((t + clock_start) % 16, 0u) << "tick " << t;
      ++changes;
    }
    EXPECT_EQ(changes, timed ? 10u : 0u);  // one per half second, or never
  }
}

TEST(Controller, WithoutInformationItAsksTheDepotAndFollowsItsWaypoint) {
  ForagingParams p = params(1, 0);
  p.lambda_lp = 1e6;  // POIS(c, huge) ~ 0: never lay, never site fidelity
  p.lambda_sf = 1e6;
  Driver d = found_resource(2, p);
  Sense s = sense_at(600, {0.1, 0});
  s.carrying = true;
  d.step(s);
  ASSERT_EQ(d.out.pheromones.size(), 1u);
  EXPECT_TRUE(d.out.pheromones[0].request);
  EXPECT_TRUE(d.out.pheromones[0].waypoints.empty());
  // No pheromone and no site fidelity: the find is still a sighting (the research code's rule).
  ASSERT_TRUE(d.out.pheromones[0].has_sighting);
  EXPECT_NEAR(d.out.pheromones[0].sighting.position.x(), 2.0, 1e-12);
  EXPECT_EQ(d.out.pheromones[0].sighting.density, 2u);
  EXPECT_EQ(d.c.phase(), Phase::kAtDepot);
  // A reply from another depot, or addressed to another robot, is ignored.
  Pheromone other;
  other.kind = PheromoneKind::kReply;
  other.sender = depot_key(1);
  other.to = robot_key(0);
  other.waypoints.push_back({Vec2(-3, -3), 1.0, 5});
  d.in.pheromones.push_back(other);
  d.step(sense_at(601, {0.1, 0}));
  EXPECT_EQ(d.c.phase(), Phase::kAtDepot);
  Pheromone reply = other;
  reply.sender = depot_key(0);
  reply.waypoints[0].position = Vec2(3, -1);
  d.in.pheromones.push_back(reply);
  const Command c = d.step(sense_at(602, {0.1, 0}));
  EXPECT_EQ(d.c.phase(), Phase::kDeparting);
  EXPECT_TRUE(d.c.informed_trip());
  EXPECT_NEAR(d.c.target().x(), 3.0, 1e-12);
  EXPECT_TRUE(c.goal_remembered);
}

TEST(Controller, RouletteFollowsStrongerWaypointsMoreOften) {
  int strong = 0;
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    // p_s = p_r = 1 inside the zone: search, give up and arrive in the first tick.
    ForagingParams q = params(1, 1);
    q.lambda_lp = q.lambda_sf = 1e6;
    Driver e = make(1, 1, seed, config(), q);
    e.step(sense_at(0, {0.1, 0}));
    ASSERT_EQ(e.c.phase(), Phase::kAtDepot);
    ASSERT_TRUE(e.out.pheromones.at(0).request);
    Pheromone reply;
    reply.kind = PheromoneKind::kReply;
    reply.sender = depot_key(0);
    reply.to = robot_key(0);
    reply.waypoints.push_back({Vec2(3, 3), 0.9, 1});
    reply.waypoints.push_back({Vec2(-3, -3), 0.1, 1});
    e.in.pheromones.push_back(reply);
    e.step(sense_at(3, {0.1, 0}));
    ASSERT_TRUE(e.c.informed_trip());
    strong += e.c.target().x() > 0;
  }
  EXPECT_GT(strong, 240);  // 0.9 of 300 = 270
  EXPECT_LT(strong, 295);
}

TEST(Controller, GivingUpForgetsTheSiteAndReturns) {
  Driver d = make(1.0, 1.0);
  d.step(sense_at(0, {2, 2}));
  d.step(sense_at(1, {2, 2}));
  EXPECT_EQ(d.c.phase(), Phase::kReturning);
  EXPECT_FALSE(d.c.has_site_fidelity());
  d.step(sense_at(2, {0.1, 0}));
  ASSERT_EQ(d.out.pheromones.size(), 1u);
  EXPECT_FALSE(d.out.pheromones[0].has_sighting);  // the visit withdraws its last sighting
}

TEST(Controller, ADepotThatDoesNotAnswerIsLeftAfterTheTimeout) {
  RobotConfig cfg = config();
  cfg.reply_timeout_ticks = 10;
  Driver d = make(1.0, 1.0, 1, cfg);
  d.step(sense_at(0, {0.1, 0}));  // searches, gives up and arrives inside the zone at once
  ASSERT_EQ(d.c.phase(), Phase::kAtDepot);
  ASSERT_EQ(d.out.pheromones.size(), 1u);
  for (std::uint32_t t = 1; t < 10; ++t) {
    d.step(sense_at(t, {0.1, 0}));
    EXPECT_EQ(d.c.phase(), Phase::kAtDepot);
    EXPECT_TRUE(d.out.pheromones.empty());  // still waiting: no new visit
  }
  // Timed out: it leaves on an uninformed trip (and, with p_s = p_r = 1 inside the zone,
  // is straight back with a new visit in the same tick).
  d.step(sense_at(10, {0.1, 0}));
  EXPECT_EQ(d.out.pheromones.size(), 1u);
}

TEST(Controller, InformedSearchTurningDecaysFromTwoPiToSigma) {
  ForagingParams p = params(1, 0);
  p.lambda_sf = 0;
  p.lambda_lp = 1e6;
  Driver d = found_resource(1, p);
  Sense s = sense_at(600, {0.1, 0});
  s.carrying = true;
  d.step(s);  // site fidelity: back to (2, 2)
  ASSERT_TRUE(d.c.informed_trip());
  d.step(sense_at(601, {2, 2}));  // arrived: informed search starts
  ASSERT_EQ(d.c.phase(), Phase::kSearching);
  ASSERT_TRUE(d.c.informed_search());
  EXPECT_NEAR(d.c.turning_sd(), kTwoPi, 1e-9);  // eq. 5.2 at t = 0
  // 10 s later: sigma + (2 pi - sigma) exp(-lambda_id 10)
  d.step(sense_at(601 + 320, {2, 2}));
  EXPECT_NEAR(d.c.turning_sd(), p.sigma + (kTwoPi - p.sigma) * std::exp(-p.lambda_id * 10), 1e-9);
}

// The research code's informed walk, t in informed search steps: the CPFA folder's sd starts
// at 4 pi; the MPFA folders' turn r + (2 pi - r) e^(-lambda_id t) is no turn at the first step
// and tends to the uninformed walk's r.
TEST(Controller, ResearchCodeInformedTurnsOfTheCpfaAndMpfaFolders) {
  ForagingParams p = params(1, 0);
  p.lambda_sf = 0;
  p.lambda_lp = 1e6;
  p.lambda_id = 0.5;
  RobotConfig cfg = config();
  cfg.informed_turn = InformedTurn::kCpfaFolder;
  Driver cpfa = found_resource(1, p, cfg);
  Sense s = sense_at(600, {0.1, 0});
  s.carrying = true;
  cpfa.step(s);
  cpfa.step(sense_at(601, {2, 2}));
  ASSERT_TRUE(cpfa.c.informed_search());
  // Its first step drew with t = 0 (sd 4 pi); the next draws with t = 1.
  EXPECT_NEAR(cpfa.c.turning_sd(), p.sigma + (2 * kTwoPi - p.sigma) * std::exp(-0.5), 1e-9);

  cfg.informed_turn = InformedTurn::kMpfaFolders;
  std::vector<double> second, late;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    Driver d = found_resource(1, p, cfg, seed);
    Sense c = sense_at(600, {0.1, 0});
    c.carrying = true;
    d.step(c);
    Vec2 at(2, 2);
    d.step(sense_at(601, at));  // arrived: informed search starts with its first step
    ASSERT_TRUE(d.c.informed_search());
    std::vector<double> turns;  // each step's direction from where it starts; heading 0 throughout
    Vec2 step = d.c.search_step();
    turns.push_back(std::atan2(step.y() - at.y(), step.x() - at.x()));
    for (std::uint32_t t = 602; turns.size() < 25; ++t) {
      at = step;
      d.step(sense_at(t, at));  // at each step's end: the next one begins
      ASSERT_NE(d.c.search_step(), step);
      step = d.c.search_step();
      turns.push_back(std::atan2(step.y() - at.y(), step.x() - at.x()));
    }
    EXPECT_NEAR(turns[0], 0.0, 1e-6) << "seed " << seed;  // e^0: a turn of 2 pi, none at all
    second.push_back(std::abs(turns[1]));
    late.push_back(std::abs(turns[24]));
  }
  std::sort(second.begin(), second.end());
  std::sort(late.begin(), late.end());
  // Step 2: r + (2 pi - r) e^(-0.5), about 2 pi 0.61 - 2 pi = -2.47 rad: a sharp turn, every time.
  EXPECT_GT(second.front(), 1.5);
  // Step 25: e^(-12) leaves the uninformed turn r ~ N(0, sigma).
  EXPECT_LT(late[late.size() / 2], 2 * p.sigma + 1e-3);
}

TEST(Controller, ConeRuleAvoidsARobotAheadButNotOneBehind) {
  RobotConfig cone = config();
  cone.collision_rule = scenario::CONE;
  Driver d = make(1.0, 0.0, 1, cone);
  d.step(sense_at(0, {2, 2}, 0));
  Sense ahead = sense_at(1, {2, 2}, 0);
  ahead.neighbors.push_back({Vec2(0.2, 0.02)});
  const Command c = d.step(ahead);
  EXPECT_EQ(c.activity, Activity::kAvoiding);
  EXPECT_LT(c.angular_speed, 0.0);  // obstacle slightly to the left: turn right
  EXPECT_EQ(c.linear_speed, 0.0);

  Driver e = make(1.0, 0.0, 1, cone);
  e.step(sense_at(0, {2, 2}, 0));
  Sense behind = sense_at(1, {2, 2}, 0);
  behind.neighbors.push_back({Vec2(-0.2, 0.0)});
  EXPECT_NE(e.step(behind).activity, Activity::kAvoiding);
}

TEST(Controller, SearchStepsStayInsideTheForageArea) {
  Driver d = make(1.0, 0.0);
  const Rect area = config().forage_area;
  Vec2 pos(area.max_x - 0.01, 0);
  double heading = 0;  // facing the wall
  for (std::uint32_t t = 0; t < 400; ++t) {
    const Command c = d.step(sense_at(t, pos, heading));
    heading = wrap_angle(heading + c.angular_speed / 32);
    pos += (c.linear_speed / 32) * unit(heading);
    ASSERT_TRUE(area.contains(pos)) << "tick " << t;
  }
}

TEST(Controller, SameInputsSameOutputs) {
  Driver a = make(0.5, 0.05, 7), b = make(0.5, 0.05, 7);
  for (std::uint32_t t = 0; t < 500; ++t) {
    const Sense s = sense_at(t, {1.0 + 0.001 * t, -2.0}, 0.01 * t);
    const Command ca = a.step(s), cb = b.step(s);
    ASSERT_EQ(ca.linear_speed, cb.linear_speed);
    ASSERT_EQ(ca.angular_speed, cb.angular_speed);
    ASSERT_EQ(ca.activity, cb.activity);
  }
}

}  // namespace
}  // namespace swarm::agent
