// The in-process engine: world, robots and depots in one process over the inproc Bus, with the
// same tick protocol the distributed launch uses. Experiments and the GA run on this.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/faults.hpp"
#include "core/layout.hpp"
#include "core/messages.hpp"
#include "core/scenario.hpp"
#include "orchestrator/checker.hpp"
#include "transport/inproc_bus.hpp"
#include "world/world.hpp"

namespace swarm::orchestrator {

struct RunOptions {
  bool keep_event_lines = false;
  bool record_trails = false;
  bool record_frames = false;  // the replay's frames (world/frame.hpp) into RunResult::frames
  // Written with the fraction of the run done (simulated time), for progress bars.
  std::atomic<double>* progress = nullptr;
  // At the start of each tick, before its Senses (the views' frames, and their pace); the
  // second argument reads each depot's live pheromone waypoints, when a frame wants them.
  using Pheromones = std::function<std::vector<std::vector<Waypoint>>()>;
  std::function<void(const world::World& world, const Pheromones& pheromones)> frame = nullptr;
};

struct DepotView {
  Vec2 position{0, 0};
  double radius = 0;
  std::uint32_t load = 0;
  std::vector<Waypoint> waypoints;  // live at the end of the run
};

struct RunResult {
  Scenario scenario;  // as run (seed of this replicate)
  world::WorldMetrics metrics;
  double wall_s = 0;             // whole run, set-up included
  double loop_wall_s = 0;        // the tick loop alone
  double robot_ticks_per_s = 0;  // robots x ticks / loop_wall_s
  transport::InprocBus::Stats bus;
  std::vector<std::string> event_lines;
  std::string frames;  // frames.jsonl: the scene, then a frame every frame period
  std::vector<world::RobotView> robots;
  std::vector<DepotView> depots;
  std::vector<Vec2> resources_on_ground;
  Layout layout;
  std::vector<FaultEvent> faults;     // the scenario's schedule, as run
  std::optional<HistoryCheck> check;  // the history checker's verdict (runs with faults or a log)

  // "Collected" as the scenario counts it (metrics.collected).
  std::uint32_t collected() const { return metrics.collected(scenario.metrics().collected()); }
};

// Runs one scenario (its seed) to its stop rule, with its process faults (kill, stop, cont,
// restart of robots and depots; network and world faults need `swarm launch`). In process, a
// depot's death reaches robots radio.liveliness_lease_s after it (as DDS liveliness would) and a
// restarted body is back, with fresh state, two leases after its kill. Throws ScenarioError,
// PlacementError or InvariantViolation.
RunResult run_in_process(const Scenario& s, const RunOptions& options = {});

}  // namespace swarm::orchestrator
