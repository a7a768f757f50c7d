// The DDS links' pure decisions, without participants: where a receiver's DDS filter box goes.
#include "transport/dds/links.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <random>

using namespace swarm;
using namespace swarm::transport::dds;

namespace {

// Whether the box holds every place in the arena (half extent `arena`) within r of c: every
// sender the exact test would let through.
bool contains_disc(const FilterBox& box, const Vec2& c, double r, double arena) {
  auto holds = [&](double centre, double box_centre) {
    const double lo = std::max(centre - r, -arena), hi = std::min(centre + r, arena);
    return lo >= box_centre - box.half - 1e-12 && hi <= box_centre + box.half + 1e-12;
  };
  return holds(c.x(), box.centre.x()) && holds(c.y(), box.centre.y());
}

// A robot wandering the arena at 0.2 m a tick (faster than any scenario's), turning at random.
std::vector<Vec2> wander(double arena_half, int ticks, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> turn(-0.6, 0.6);
  std::vector<Vec2> path{{-arena_half * 0.9, -arena_half * 0.9}};
  double heading = 0.7;
  for (int t = 1; t < ticks; ++t) {
    heading += turn(rng);
    Vec2 p = path.back() + 0.2 * Vec2{std::cos(heading), std::sin(heading)};
    if (std::abs(p.x()) > arena_half || std::abs(p.y()) > arena_half) {
      heading += 3.14159;  // bounce off the wall
      p = path.back();
    }
    path.push_back(p);
  }
  return path;
}

// Each box must hold the exact disc of the tick it was set for and of the tick before, whose
// radio messages may still be in flight.
int boxes_along(const LinkConfig& config, const std::vector<Vec2>& path, double arena) {
  std::optional<FilterBox> box;
  int sets = 0;
  const double r = config.communication_radius;
  for (std::size_t t = 0; t < path.size(); ++t) {
    if (auto next = next_filter_box(config, box, path[t])) {
      box = next;
      ++sets;
    }
    EXPECT_TRUE(contains_disc(*box, path[t], r, arena)) << "tick " << t;
    if (t > 0) {
      EXPECT_TRUE(contains_disc(*box, path[t - 1], r, arena)) << "tick " << t;
    }
  }
  return sets;
}

}  // namespace

TEST(FilterBox, InAnArenaTheBoxCoversItIsSetOnceAtTheCentre) {
  LinkConfig config;
  config.communication_radius = 2;
  config.arena_half_extent = 5;  // ch. 5 set 1: 10 x 10 m
  const auto path = wander(5, 3000, 1);
  EXPECT_EQ(boxes_along(config, path, 5), 1);
  const auto box = next_filter_box(config, std::nullopt, path[1234]);
  ASSERT_TRUE(box);
  EXPECT_EQ(box->centre, Vec2(0, 0));
  EXPECT_DOUBLE_EQ(box->half, 6);
}

TEST(FilterBox, InALargerArenaTheBoxFollowsTheReceiverAndAlwaysHoldsItsDisc) {
  LinkConfig config;
  config.communication_radius = 2;
  config.arena_half_extent = 20;  // 40 x 40 m: a box of 6 m cannot cover it
  const auto path = wander(20, 3000, 2);
  const int sets = boxes_along(config, path, 20);
  EXPECT_GT(sets, 10);   // it moved with the robot ...
  EXPECT_LT(sets, 300);  // ... once per 2 m at most, not every tick
}

TEST(FilterBox, WithoutAnArenaTheBoxFollowsTheReceiver) {
  LinkConfig config;  // arena_half_extent 0: unknown
  config.communication_radius = 2;
  const auto path = wander(5, 1000, 3);
  EXPECT_GT(boxes_along(config, path, 5), 1);
}

namespace swarm::transport::dds {

// Issue 26: a restarted body's samples that arrive before its hello are counted as what they are.
TEST(WriterBindings, SamplesOfARestartedWriterBeforeItsHelloAreNotForgeries) {
  WriterBindings b;
  const BodyKey depot = 7;
  const WriterId old_writer = 1, restarted = 2, rogue = 3;
  EXPECT_TRUE(b.accept(depot, old_writer, true, true));
  for (int i = 0; i < 3; ++i)
    EXPECT_FALSE(b.accept(depot, restarted, false, true));  // before its hello
  for (int i = 0; i < 2; ++i)
    EXPECT_FALSE(b.accept(depot, rogue, false, true));  // never says hello
  EXPECT_EQ(b.take_rebound(), 0u);
  EXPECT_TRUE(b.accept(depot, restarted, true, true));  // its hello rebinds the id
  EXPECT_EQ(b.take_rebound(), 3u);
  EXPECT_EQ(b.take_rebound(), 0u);
  EXPECT_FALSE(b.accept(depot, old_writer, false, true));  // the old writer is the stranger now
  EXPECT_FALSE(b.accept(depot, rogue, false, true));
  EXPECT_EQ(b.take_rebound(), 0u);
}

TEST(WriterBindings, AWriterBoundAfterAReleaseTakesItsEarlierRefusalsAlong) {
  WriterBindings b;
  EXPECT_TRUE(b.accept(4, 10, false, false));
  EXPECT_FALSE(b.accept(4, 11, false, false));  // the restarted process, before the world let go
  b.release(4);                                 // the old one's lease lapsed
  EXPECT_TRUE(b.accept(4, 11, false, false));
  EXPECT_EQ(b.take_rebound(), 1u);
}

TEST(WriterBindings, InventedWritersCannotGrowTheLedger) {
  WriterBindings b;
  EXPECT_TRUE(b.accept(1, 1, true, true));
  for (WriterId w = 100; w < 100 + 10000; ++w) EXPECT_FALSE(b.accept(1, w, false, true));
  EXPECT_TRUE(b.accept(1, 100 + 9999, true, true));  // beyond the bound: stays counted as forged
  EXPECT_EQ(b.take_rebound(), 0u);
  EXPECT_TRUE(b.accept(1, 100, true, true));  // within it
  EXPECT_EQ(b.take_rebound(), 1u);
}

}  // namespace swarm::transport::dds

// DDS topic names allow letters, digits and '_' only (Fast DDS refuses others on some entities).
TEST(TopicNames, AreBuiltFromBodyNamesWithoutHyphens) {
  using namespace swarm;
  namespace dds = swarm::transport::dds;
  EXPECT_EQ(dds::sense_topic(robot_key(3)), "swarm_sense_robot_3");  // unchanged on the wire
  EXPECT_EQ(dds::sense_topic(depot_key(12)), "swarm_sense_depot_12");
  EXPECT_EQ(dds::topic_name("swarm_depot_status_in_range", "robot-1"),
            "swarm_depot_status_in_range_robot_1");
  for (const std::string& name :
       {dds::sense_topic(robot_key(0)), dds::topic_name(dds::kVisitTopic, "depot-7"),
        std::string(dds::kCommandTopic), std::string(dds::kReplyTopic),
        std::string(dds::kDepotStatusTopic), std::string(dds::kPoseTopic),
        std::string(dds::kClockTopic), std::string(dds::kAliveTopic)})
    for (char ch : name)
      EXPECT_TRUE(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_') << name;
}
