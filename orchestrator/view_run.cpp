#include "orchestrator/view_run.hpp"

#include <chrono>
#include <thread>

#include "orchestrator/report.hpp"
#include "world/frame.hpp"

namespace swarm::orchestrator {

RunResult run_in_view(const Scenario& s, RunOptions options, ViewServer& view, double speed) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  world::FrameBuilder frames;
  world::LivePace pace;
  bool whole = true;
  options.frame = [&](const world::World& w, const RunOptions::Pheromones& pheromones) {
    if (w.tick() == 0) view.publish(world::scene_line(w));
    if (speed > 0)
      std::this_thread::sleep_until(start +
                                    std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(w.sim_time() / speed)));
    if (!pace.due(w, Clock::now())) return;
    const auto wall_ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                             std::chrono::system_clock::now().time_since_epoch())
                             .count();
    const auto p = pheromones();
    view.publish(frames.frame(w, whole, wall_ms, {.pheromones = &p}));
    whole = false;
  };
  RunResult r = run_in_process(s, options);
  view.finish(summary_json(r));
  return r;
}

}  // namespace swarm::orchestrator
