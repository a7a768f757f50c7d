// The engine loop: Sense(t) to every body, every body's step in key order, radio delivery,
// then the world applies Commands(t).
#include "orchestrator/engine.hpp"

#include <chrono>

#include "agent/logic.hpp"
#include "depot/logic.hpp"
#include "world/placement.hpp"

namespace swarm::orchestrator {

RunResult run_in_process(const Scenario& s, const RunOptions& options) {
  check(s);
  const auto t0 = std::chrono::steady_clock::now();
  const world::Layout layout = world::make_layout(s);
  world::WorldOptions wopt;
  wopt.keep_event_lines = options.keep_event_lines;
  wopt.record_trails = options.record_trails;
  world::World w(s, layout, wopt);
  transport::InprocBus bus(w.bodies(), s.radio().communication_radius_m(), layout.arena);

  std::vector<agent::RobotLogic> robots;
  for (std::uint32_t i = 0; i < layout.robots.size(); ++i)
    robots.emplace_back(s, i, agent::site_info(layout, i));
  std::vector<depot::DepotLogic> depots;
  for (std::uint32_t j = 0; j < layout.depots.size(); ++j)
    depots.emplace_back(s, j, depot::site_info(layout, j));

  const auto& keys = w.bodies();
  std::vector<transport::BodyLink*> links;
  for (BodyKey k : keys) links.push_back(&bus.body(k));
  transport::WorldLink& world_link = bus.world();
  std::vector<const Command*> commands(keys.size(), nullptr);
  Sense sense;
  Inbox inbox;
  Outbox outbox;
  const double total_ticks = s.stop().duration_s() * s.timing().tick_rate_hz();
  const auto loop_start = std::chrono::steady_clock::now();

  while (!w.finished()) {
    const std::uint32_t t = w.tick();
    for (std::size_t i = 0; i < keys.size(); ++i) {
      w.sense(i, sense);
      world_link.publish(sense);
    }
    for (std::size_t i = 0; i < robots.size(); ++i)
      transport::step_body(*links[i], robots[i], t, inbox, outbox);
    for (std::size_t j = 0; j < depots.size(); ++j)
      transport::step_body(*links[robots.size() + j], depots[j], t, inbox, outbox);
    bus.end_tick(t);
    for (std::size_t i = 0; i < keys.size(); ++i) commands[i] = world_link.command(keys[i], t);
    w.step(commands);
    if (options.progress && (t & 255) == 0) options.progress->store(t / total_ticks);
  }
  const auto loop_end = std::chrono::steady_clock::now();
  w.finish();

  RunResult r;
  r.loop_wall_s = std::chrono::duration<double>(loop_end - loop_start).count();
  r.scenario = s;
  r.metrics = w.metrics();
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.robot_ticks_per_s =
      r.loop_wall_s > 0 ? robots.size() * double(r.metrics.ticks) / r.loop_wall_s : 0;
  r.bus = bus.stats();
  if (options.keep_event_lines) r.event_lines = w.events().lines();
  r.robots = w.robots();
  for (std::uint32_t j = 0; j < layout.depots.size(); ++j) {
    DepotView d;
    d.position = w.depot_position(j);
    d.radius = layout.depots[j].radius;
    d.load = r.metrics.collected_per_zone[j];
    depots[j].pheromones().live(w.sim_time(), d.waypoints);
    r.depots.push_back(std::move(d));
  }
  for (std::uint32_t id = 0; id < w.resources().size(); ++id)
    if (w.resources()[id].state == world::ResourceState::kOnGround)
      r.resources_on_ground.push_back(w.resources()[id].position);
  r.layout = layout;
  if (options.progress) options.progress->store(1.0);
  return r;
}

}  // namespace swarm::orchestrator
