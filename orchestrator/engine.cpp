// The engine loop: Sense(t) to every body, every body's step in key order, radio delivery,
// then the world applies Commands(t).
#include "orchestrator/engine.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "agent/logic.hpp"
#include "depot/logic.hpp"
#include "world/placement.hpp"

namespace swarm::orchestrator {

namespace {

// Process faults in simulated time: what happens at which tick, to whom.
struct Scheduled {
  std::uint32_t tick;
  enum What { kFault, kRestartDone } what;
  FaultEvent fault;
  std::uint32_t epoch = 0;  // restarts: the death they follow (a rejoin before voids them)
};

std::vector<Scheduled> in_process_schedule(const Scenario& s) {
  std::vector<std::string> problems;
  std::vector<Scheduled> out;
  const double hz = s.timing().tick_rate_hz();
  const auto faults = fault_schedule(s, &problems);
  for (std::size_t i = 0; i < faults.size(); ++i) {
    const FaultEvent& f = faults[i];
    if (!is_process_fault(f.action) || f.target.kind == FaultTarget::kWorld)
      problems.push_back("faults: " + f.describe() +
                         " needs `swarm launch` (network and world faults have no "
                         "meaning in one process)");
    out.push_back(
        {static_cast<std::uint32_t>(std::ceil(f.at_s * hz - 1e-9)), Scheduled::kFault, f, 0});
  }
  if (!problems.empty()) throw ScenarioError(problems);
  return out;
}

}  // namespace

RunResult run_in_process(const Scenario& s, const RunOptions& options) {
  check(s);
  const auto t0 = std::chrono::steady_clock::now();
  const Layout layout = make_layout(s);
  std::vector<Scheduled> schedule = in_process_schedule(s);
  world::WorldOptions wopt;
  wopt.keep_event_lines = options.keep_event_lines || !schedule.empty();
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
  const auto lease_ticks = static_cast<std::uint32_t>(
      std::max(1.0, std::round(s.radio().liveliness_lease_s() * s.timing().tick_rate_hz())));
  std::vector<std::uint32_t> epoch(keys.size(),
                                   0);  // deaths so far: a restart due for an earlier death is void
  std::size_t next_fault = 0;
  // Applies what is due at tick t; the schedule grows as restarts schedule their return, always
  // for later ticks, so one sort per call keeps the due part in order.
  auto apply_due = [&](std::uint32_t t) {
    std::stable_sort(schedule.begin() + next_fault, schedule.end(),
                     [](const Scheduled& a, const Scheduled& b) { return a.tick < b.tick; });
    while (next_fault < schedule.size() && schedule[next_fault].tick <= t) {
      Scheduled e = schedule[next_fault++];
      FaultTarget& target = e.fault.target;
      if (target.kind == FaultTarget::kRobot && target.index == FaultTarget::kCarrying) {
        std::vector<std::uint32_t> carrying;
        for (std::uint32_t i = 0; i < robots.size(); ++i)
          if (w.alive(i) && w.carrying(i)) carrying.push_back(i);
        const auto carrier = resolve_carrying(carrying, [](std::uint32_t) { return true; });
        if (!carrier) {  // nobody carries yet: try again next tick
          schedule.push_back({t + 1, e.what, e.fault, e.epoch});
          continue;
        }
        target.index = *carrier;
      }
      const bool depot = target.kind == FaultTarget::kDepot;
      const std::size_t k = depot ? robots.size() + target.index : target.index;
      if (e.what == Scheduled::kRestartDone) {
        if (w.alive(k) || epoch[k] != e.epoch) continue;
        // A new process: fresh logic, the world's truth for its body.
        if (depot)
          depots[target.index] =
              depot::DepotLogic(s, target.index, depot::site_info(layout, target.index));
        else
          robots[target.index] =
              agent::RobotLogic(s, target.index, agent::site_info(layout, target.index));
        w.set_alive(k, true, "restarted");
        continue;
      }
      w.note("fault", std::string(fault_action_name(e.fault.action)) + " " + target.name());
      switch (e.fault.action) {
        case FaultAction::kKill:
        case FaultAction::kStop:
        case FaultAction::kRestart: {
          if (!w.alive(k)) {
            // Dead already (killed, stopped): a restart starts a new process, back as from a live
            // one.
            if (e.fault.action == FaultAction::kRestart)
              schedule.push_back({t + 2 * lease_ticks, Scheduled::kRestartDone, e.fault, epoch[k]});
            break;
          }
          ++epoch[k];
          w.set_alive(k, false, e.fault.action == FaultAction::kStop ? "stopped" : "killed");
          if (e.fault.action == FaultAction::kRestart)
            schedule.push_back({t + 2 * lease_ticks, Scheduled::kRestartDone, e.fault, epoch[k]});
          break;
        }
        case FaultAction::kCont:
          if (w.alive(k)) break;
          w.set_alive(k, true, "continued");
          break;
        default:
          break;
      }
    }
  };
  const auto loop_start = std::chrono::steady_clock::now();

  while (!w.finished()) {
    const std::uint32_t t = w.tick();
    if (next_fault < schedule.size()) apply_due(t);
    // Sense and step in one pass, so each body's Sense is used while in cache: nothing a body
    // sends is delivered before end_tick, so the order within the tick cannot matter.
    for (std::size_t i = 0; i < keys.size(); ++i) {
      w.sense(i, sense);
      bus.lend(sense);
      if (w.alive(i)) {
        if (i < robots.size())
          transport::step_body(*links[i], robots[i], t, inbox, outbox);
        else
          transport::step_body(*links[i], depots[i - robots.size()], t, inbox, outbox);
      } else {
        links[i]->inbox(sense, inbox);  // a dead body hears nothing: drop what arrived for it
      }
    }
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
  r.faults = fault_schedule(s);
  if (wopt.keep_event_lines) r.check = check_history(w.events().lines(), s.timing().tick_rate_hz());
  if (options.progress) options.progress->store(1.0);
  return r;
}

}  // namespace swarm::orchestrator
