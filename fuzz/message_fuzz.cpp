// libFuzzer targets: messages from the network. Bytes become Commands, Pheromones, DepotStatus,
// Senses and Clocks with arbitrary numbers (NaN, infinities, huge), enums and list lengths.
// message_fuzz: validate() accepts only what is finite and bounded.
// world_fuzz (built with SWARM_FUZZ_WORLD): a world fed any Commands at all (validated or not,
// as a rogue could send them), with bodies dying and rejoining, never crashes, never senses a
// non-finite pose and never breaks conservation. A world per input is slow (tens per second):
// run it for hours, not for 10^6 inputs.
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "core/depot_news.hpp"
#include "core/validate.hpp"
#ifdef SWARM_FUZZ_WORLD
#include "core/layout.hpp"
#include "world/world.hpp"
#endif

using namespace swarm;

namespace {

[[noreturn]] void finding(const char* what) {
  std::fprintf(stderr, "message_fuzz: %s\n", what);
  std::abort();
}

double any_double(FuzzedDataProvider& in) {
  switch (in.ConsumeIntegralInRange<int>(0, 5)) {
    case 0:
      return std::nan("");
    case 1:
      return in.ConsumeBool() ? INFINITY : -INFINITY;
    case 2:
      return in.ConsumeFloatingPointInRange<double>(-2, 2);
    case 3:
      return in.ConsumeFloatingPointInRange<double>(-20, 20);
    default:
      return in.ConsumeFloatingPoint<double>();
  }
}
Vec2 any_vec(FuzzedDataProvider& in) {
  return {any_double(in), any_double(in)};
}
bool bounded(const Vec2& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && v.norm() <= 2 * kMaxCoordinate;
}

Command any_command(FuzzedDataProvider& in, std::uint32_t bodies) {
  Command c;
  c.tick = in.ConsumeIntegral<std::uint32_t>();
  c.body = in.ConsumeIntegralInRange<std::uint32_t>(0, bodies);
  c.linear_speed = any_double(in);
  c.angular_speed = any_double(in);
  c.pickup = in.ConsumeBool();
  c.resource = in.ConsumeIntegralInRange<std::uint32_t>(0, 64);
  c.drop = in.ConsumeBool();
  c.activity = static_cast<Activity>(in.ConsumeIntegral<std::uint8_t>());
  c.goal_seq = in.ConsumeIntegral<std::uint32_t>();
  c.goal_remembered = in.ConsumeBool();
  c.goal = any_vec(in);
  c.depot = in.ConsumeBool() ? kNoDepot : in.ConsumeIntegral<std::uint32_t>();
  return c;
}

#ifdef SWARM_FUZZ_WORLD
// A small world's scenario and layout, built once: 2 robots, 2 zones, 30 resources, odometry noise
// on.
struct Arena {
  Scenario s;
  Layout layout;
  Arena() {
    s = default_scenario();
    s.set_algorithm(scenario::MPFA_STATIC);
    s.mutable_robots()->set_count(2);
    s.mutable_depots()->set_count(2);
    s.mutable_resources()->set_distribution(scenario::RANDOM);
    s.mutable_resources()->set_count(30);
    s.mutable_noise()->set_odometry_error(0.2);
    s.mutable_stop()->set_duration_s(60);
    check(s);
    layout = make_layout(s);
  }
};
#endif

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
#ifdef SWARM_FUZZ_WORLD
  static Arena arena;
#endif
  FuzzedDataProvider in(data, size);

  // Validation: whatever it accepts is finite and bounded.
  const Command probe = any_command(in, 8);
  if (!invalid(probe) && !(std::isfinite(probe.linear_speed) &&
                           std::isfinite(probe.angular_speed) && bounded(probe.goal)))
    finding("validate accepted a Command with a non-finite number");
  Pheromone p;
  p.sender_position = any_vec(in);
  p.kind = static_cast<PheromoneKind>(in.ConsumeIntegral<std::uint8_t>());
  p.has_sighting = in.ConsumeBool();
  p.sighting = {any_vec(in), any_double(in), in.ConsumeIntegral<std::uint32_t>()};
  const std::size_t n = in.ConsumeIntegralInRange<std::size_t>(0, 6000);
  for (std::size_t k = 0; k < n && in.remaining_bytes() > 0; ++k)
    p.waypoints.push_back({any_vec(in), any_double(in), 1});
  if (!invalid(p)) {
    if (!bounded(p.sender_position) || p.waypoints.size() > kMaxWaypoints)
      finding("validate accepted a bad Pheromone");
    for (const auto& w : p.waypoints)
      if (!bounded(w.position) || !(w.strength >= 0 && w.strength <= 1))
        finding("validate accepted a bad waypoint");
  }
  DepotStatus d;
  d.sender_position = any_vec(in);
  d.position = any_vec(in);
  d.radius = any_double(in);
  d.tick = in.ConsumeIntegral<std::uint32_t>();
  const std::size_t items = in.ConsumeIntegralInRange<std::size_t>(0, 80);
  for (std::size_t k = 0; k < items && in.remaining_bytes() > 0; ++k)
    d.news.push_back({in.ConsumeIntegral<std::uint32_t>(), in.ConsumeIntegral<std::uint32_t>(),
                      in.ConsumeBool()});
  if (!invalid(d) && !(bounded(d.position) && d.radius >= 0))
    finding("validate accepted a bad DepotStatus");
  if (!invalid(d))
    for (const auto& item : d.news)
      if (item.tick > d.tick || d.news.size() > kMaxDepotNews)
        finding("validate accepted news from the future");
  DepotNewsBoard board(4);  // whatever the news says, only the scenario's depots are listed
  board.merge(d.news);
  std::vector<DepotNews> passed;
  board.news(passed);
  if (passed.size() > 4) finding("the news board listed a depot that does not exist");
  Sense s;
  s.position = any_vec(in);
  s.radio_position = any_vec(in);
  s.heading = any_double(in);
  s.beacons.push_back({0, any_vec(in), any_double(in), true});
  if (!invalid(s) && !(bounded(s.position) && std::isfinite(s.heading)))
    finding("validate accepted a bad Sense");
  Clock c{0, any_double(in), static_cast<RunPhase>(in.ConsumeIntegral<std::uint8_t>())};
  if (!invalid(c) && static_cast<int>(c.phase) > 2) finding("validate accepted an unknown phase");

#ifdef SWARM_FUZZ_WORLD
  // The world under arbitrary Commands: it must reject or clamp, never crash or lose a resource.
  world::World w(arena.s, arena.layout);
  std::vector<Command> cmds;
  std::vector<const Command*> ptrs(w.bodies().size(), nullptr);
  const int ticks = in.ConsumeIntegralInRange<int>(1, 16);
  try {
    for (int t = 0; t < ticks && !w.finished(); ++t) {
      cmds.clear();
      for (std::size_t k = 0; k < ptrs.size(); ++k) cmds.push_back(any_command(in, 8));
      for (std::size_t k = 0; k < ptrs.size(); ++k) ptrs[k] = in.ConsumeBool() ? &cmds[k] : nullptr;
      if (in.ConsumeIntegralInRange<int>(0, 15) == 0)
        w.set_alive(in.ConsumeIntegralInRange<std::size_t>(0, 3), in.ConsumeBool(), "fuzz");
      w.step(ptrs);
      Sense out;
      for (std::size_t k = 0; k < ptrs.size(); ++k) {
        w.sense(k, out);
        if (!std::isfinite(out.position.x()) || !std::isfinite(out.heading))
          finding("the world sensed a non-finite pose");
      }
    }
    w.finish();
  } catch (const world::InvariantViolation& e) {
    std::fprintf(stderr, "%s\n", e.what());
    finding("conservation broke");
  }
  if (w.metrics().resources_lost || w.metrics().resources_duplicated)
    finding("the world lost or duplicated");
#endif
  return 0;
}
