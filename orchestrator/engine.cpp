// The engine loop: Sense(t) to every body, every body's step in key order, radio delivery,
// then the world applies Commands(t).
#include "orchestrator/engine.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "agent/logic.hpp"
#include "core/fault_driver.hpp"
#include "depot/logic.hpp"
#include "world/frame.hpp"
#include "world/placement.hpp"

namespace swarm::orchestrator {

namespace {

// The scenario's faults, refused where they need processes.
std::vector<FaultEvent> in_process_schedule(const Scenario& s) {
  std::vector<std::string> problems;
  const auto faults = fault_schedule(s, &problems);
  for (const FaultEvent& f : faults)
    if (!is_process_fault(f.action) || f.target.kind == FaultTarget::kWorld)
      problems.push_back("faults: " + f.describe() +
                         " needs `swarm launch` (network and world faults have no "
                         "meaning in one process)");
  if (!problems.empty()) throw ScenarioError(problems);
  return faults;
}

// The engine's bodies as a fault's subject: a killed or stopped body is dead to the world; a
// restarted one comes back, with fresh logic, two leases after the fault.
class InProcessFaults final : public FaultSubject {
 public:
  InProcessFaults(const Scenario& s, const Layout& layout, world::World& w,
                  std::vector<agent::RobotLogic>& robots, std::vector<depot::DepotLogic>& depots)
      : s_(s),
        layout_(layout),
        w_(w),
        robots_(robots),
        depots_(depots),
        epoch_(w.bodies().size(), 0),
        lease_ticks_(static_cast<std::uint32_t>(std::max(
            1.0, std::round(s.radio().liveliness_lease_s() * s.timing().tick_rate_hz())))) {}

  std::vector<std::uint32_t> carrying() const override {
    std::vector<std::uint32_t> out;
    for (std::uint32_t i = 0; i < robots_.size(); ++i)
      if (w_.alive(i) && w_.carrying(i)) out.push_back(i);
    return out;
  }
  bool may_fault(std::uint32_t) const override { return true; }
  void apply(const FaultEvent& f, double tick) override;
  // Brings back the restarted bodies due at tick `t`.
  void return_due(std::uint32_t t);
  bool idle() const { return next_return_ == returns_.size(); }

 private:
  struct Return {
    std::uint32_t tick;
    FaultTarget target;
    std::uint32_t epoch;  // the death it follows: a rejoin before it voids it
  };
  std::size_t index_of(const FaultTarget& t) const {
    return t.kind == FaultTarget::kDepot ? robots_.size() + t.index : t.index;
  }

  const Scenario& s_;
  const Layout& layout_;
  world::World& w_;
  std::vector<agent::RobotLogic>& robots_;
  std::vector<depot::DepotLogic>& depots_;
  std::vector<std::uint32_t> epoch_;  // deaths so far, per body
  std::uint32_t lease_ticks_;
  std::vector<Return> returns_;  // in tick order: every one is lease_ticks_ after its fault
  std::size_t next_return_ = 0;
};

void InProcessFaults::apply(const FaultEvent& f, double tick) {
  const auto t = static_cast<std::uint32_t>(tick);
  const std::size_t k = index_of(f.target);
  w_.note("fault", std::string(fault_action_name(f.action)) + " " + f.target.name());
  if (f.action == FaultAction::kCont) {
    if (!w_.alive(k)) w_.set_alive(k, true, "continued");
    return;
  }
  // kill, stop, restart; a restart of a body dead already starts a new process all the same.
  if (w_.alive(k)) {
    ++epoch_[k];
    w_.set_alive(k, false, f.action == FaultAction::kStop ? "stopped" : "killed");
  }
  if (f.action == FaultAction::kRestart)
    returns_.push_back({t + 2 * lease_ticks_, f.target, epoch_[k]});
}

void InProcessFaults::return_due(std::uint32_t t) {
  for (; next_return_ < returns_.size() && returns_[next_return_].tick <= t; ++next_return_) {
    const Return& r = returns_[next_return_];
    const std::size_t k = index_of(r.target);
    if (w_.alive(k) || epoch_[k] != r.epoch) continue;
    // A new process: fresh logic, the world's truth for its body.
    const std::uint32_t j = r.target.index;
    if (r.target.kind == FaultTarget::kDepot)
      depots_[j] = depot::DepotLogic(s_, j, depot::site_info(layout_, j));
    else
      robots_[j] = agent::RobotLogic(s_, j, agent::site_info(layout_, j));
    w_.set_alive(k, true, "restarted");
  }
}

// What the arena holds at the end, for pictures: robots, depots with their live pheromone
// waypoints, resources still on the ground.
void add_final_state(RunResult& r, const world::World& w, std::vector<depot::DepotLogic>& depots,
                     const Layout& layout) {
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
}

std::vector<std::vector<Waypoint>> live_pheromones(const std::vector<depot::DepotLogic>& depots,
                                                   double now_s) {
  std::vector<std::vector<Waypoint>> out(depots.size());
  for (std::size_t j = 0; j < depots.size(); ++j) depots[j].pheromones().live(now_s, out[j]);
  return out;
}

// The replay's frames: the scene at tick 0, a frame every frame period.
void record_frame(const world::World& w, world::FrameBuilder& frames,
                  const RunOptions::Pheromones& pheromones, std::string& out) {
  if (w.tick() == 0) out += world::scene_line(w);
  if (w.tick() % world::frame_period(w) != 0) return;
  const auto p = pheromones();
  out += frames.frame(w, false, 0, {.pheromones = &p});
}

}  // namespace

RunResult run_in_process(const Scenario& s, const RunOptions& options) {
  check(s);
  const auto t0 = std::chrono::steady_clock::now();
  const Layout layout = make_layout(s);
  FaultDriver faults(in_process_schedule(s), s.timing().tick_rate_hz());
  world::WorldOptions wopt;
  wopt.keep_event_lines =
      options.keep_event_lines || faults.pending() > 0 || options.frame || options.record_frames;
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
  InProcessFaults subject(s, layout, w, robots, depots);
  RunResult r;
  world::FrameBuilder frames;
  const auto loop_start = std::chrono::steady_clock::now();

  while (!w.finished()) {
    const std::uint32_t t = w.tick();
    if (faults.pending() > 0) faults.apply_due(t, subject);
    if (!subject.idle()) subject.return_due(t);
    if (options.frame || options.record_frames) {
      const RunOptions::Pheromones pheromones = [&] {
        return live_pheromones(depots, w.sim_time());
      };
      if (options.frame) options.frame(w, pheromones);
      if (options.record_frames) record_frame(w, frames, pheromones, r.frames);
    }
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

  r.loop_wall_s = std::chrono::duration<double>(loop_end - loop_start).count();
  r.scenario = s;
  r.metrics = w.metrics();
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.robot_ticks_per_s =
      r.loop_wall_s > 0 ? robots.size() * double(r.metrics.ticks) / r.loop_wall_s : 0;
  r.bus = bus.stats();
  if (options.keep_event_lines) r.event_lines = w.events().lines();
  add_final_state(r, w, depots, layout);
  r.faults = fault_schedule(s);
  if (wopt.keep_event_lines) r.check = check_history(w.events().lines(), s.timing().tick_rate_hz());
  if (options.progress) options.progress->store(1.0);
  return r;
}

}  // namespace swarm::orchestrator
