// The in-process Bus: a lent Sense is read in place and never served to the wrong body, and radio
// messages reach exactly the bodies within range of the sender's Sense position.
#include <gtest/gtest.h>

#include "transport/inproc_bus.hpp"

using namespace swarm;

namespace {

Sense sense_of(BodyKey body, std::uint32_t tick, const Vec2& at) {
  Sense s;
  s.tick = tick;
  s.body = body;
  s.position = s.radio_position = at;
  return s;
}

// Body `from` broadcasts one pheromone at tick t (its Sense already lent or published).
void broadcast(transport::InprocBus& bus, BodyKey from, const Sense& s) {
  Outbox out;
  out.pheromones.emplace_back();
  Command cmd;
  bus.body(from).send(s, out, cmd);
}

}  // namespace

TEST(InprocBus, LentSenseIsReadInPlaceAndNeverServedForAnotherBody) {
  transport::InprocBus bus({robot_key(0), robot_key(1)}, 1.0, Rect::centred(10, 10));
  Sense buffer = sense_of(robot_key(0), 5, {0, 0});
  bus.lend(buffer);
  EXPECT_EQ(bus.body(robot_key(0)).sense(5), &buffer);  // no copy
  EXPECT_EQ(bus.body(robot_key(0)).sense(4), nullptr);  // another tick
  EXPECT_EQ(bus.body(robot_key(1)).sense(5), nullptr);  // nothing for robot-1 yet

  // robot-0 does not send (as a dead body would not); the buffer now holds robot-1's Sense.
  buffer = sense_of(robot_key(1), 5, {0.5, 0});
  bus.lend(buffer);
  EXPECT_EQ(bus.body(robot_key(1)).sense(5), &buffer);
  EXPECT_EQ(bus.body(robot_key(0)).sense(5), nullptr);  // not robot-1's Sense under robot-0's name

  // publish() copies: the body reads its own copy, whatever happens to the caller's Sense.
  Sense published = sense_of(robot_key(0), 6, {1, 2});
  bus.world().publish(published);
  published.position = Vec2(9, 9);
  const Sense* got = bus.body(robot_key(0)).sense(6);
  ASSERT_NE(got, nullptr);
  EXPECT_NE(got, &published);
  EXPECT_EQ(got->position, Vec2(1, 2));
}

TEST(InprocBus, BroadcastsReachOnlyBodiesInRangeOfTheSendersSensePosition) {
  const BodyKey a = robot_key(0), near = robot_key(1), far = robot_key(2), zone = depot_key(0);
  transport::InprocBus bus({a, near, far, zone}, 1.0, Rect::centred(10, 10));
  std::vector<Sense> s = {sense_of(a, 3, {0, 0}), sense_of(near, 3, {0.99, 0}),
                          sense_of(far, 3, {1.01, 0}), sense_of(zone, 3, {0, -0.5})};
  for (const auto& x : s) bus.lend(x);  // each buffer outlives the tick
  broadcast(bus, a, s[0]);
  bus.end_tick(3);

  // What arrived is handed out with the next tick's Sense.
  for (auto& x : s) {
    x.tick = 4;
    bus.lend(x);
  }
  auto heard = [&](BodyKey k, const Sense& x) {
    Inbox in;
    EXPECT_TRUE(bus.body(k).inbox(x, in));
    return in.pheromones.size();
  };
  EXPECT_EQ(heard(near, s[1]), 1u);
  EXPECT_EQ(heard(far, s[2]), 0u);
  EXPECT_EQ(heard(zone, s[3]), 1u);
  EXPECT_EQ(heard(a, s[0]), 0u);  // not its own
  EXPECT_EQ(bus.stats().radio_deliveries, 2u);
}
