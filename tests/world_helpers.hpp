// Test helpers for worlds: a small scenario, and steering robot 0 a tick at a time.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "world/world.hpp"

namespace swarm::world::testing {

// Static MPFA, 2 robots, 50 random resources, 100 s: small enough to drive by hand.
inline Scenario small_scenario() {
  Scenario s = default_scenario();
  s.set_algorithm(scenario::MPFA_STATIC);
  s.mutable_robots()->set_count(2);
  s.mutable_resources()->set_distribution(scenario::RANDOM);
  s.mutable_resources()->set_count(50);
  s.mutable_stop()->set_duration_s(100);
  return s;
}

// Drives robot 0 towards `target` with command `c` (its other fields kept, speeds set each
// tick) until it is within 3 cm or `max_ticks` pass; returns its Sense there.
inline Sense drive_robot0(World& w, const Vec2& target, Command& c, int max_ticks = 4000) {
  std::vector<const Command*> cmds(w.bodies().size(), nullptr);
  cmds[0] = &c;
  Sense se;
  for (int t = 0; t < max_ticks; ++t) {
    w.sense(0, se);
    const Vec2 to = target - se.radio_position;
    if (to.norm() < 0.03) break;
    const double err = wrap_angle(std::atan2(to.y(), to.x()) - se.heading);
    c.angular_speed = std::clamp(err * 32, -1.33, 1.33);
    c.linear_speed = std::abs(err) < 0.1 ? std::min(0.16, to.norm() * 32) : 0;
    c.activity = Activity::kDeparting;
    w.step(cmds);
  }
  w.sense(0, se);
  return se;
}

// Robot 0, within reach of `resource`, asks to pick it up for one tick; returns its Sense after.
inline Sense pick_up_robot0(World& w, std::uint32_t resource) {
  Command c;
  c.pickup = true;
  c.resource = resource;
  c.activity = Activity::kSearching;
  std::vector<const Command*> cmds(w.bodies().size(), nullptr);
  cmds[0] = &c;
  w.step(cmds);
  Sense se;
  w.sense(0, se);
  return se;
}

}  // namespace swarm::world::testing
