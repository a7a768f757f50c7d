#include "orchestrator/view_run.hpp"

#include <chrono>
#include <thread>

#include "orchestrator/report.hpp"
#include "world/frame.hpp"

namespace swarm::orchestrator {

RunResult run_in_view(const Scenario& s, RunOptions options, ViewServer& view, double speed) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto last = start - std::chrono::seconds(1);
  world::FrameBuilder frames;
  bool whole = true;
  std::uint64_t changes = 0;  // deaths and rejoins: shown at once
  options.frame = [&](const world::World& w, const RunOptions::Pheromones& pheromones) {
    if (w.tick() == 0) view.publish(world::scene_line(w));
    if (speed > 0)
      std::this_thread::sleep_until(start +
                                    std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(w.sim_time() / speed)));
    const auto now = Clock::now();
    const std::uint64_t changed = w.metrics().deaths + w.metrics().rejoins;
    if (now - last < std::chrono::milliseconds(40) && changed == changes) return;
    last = now;
    changes = changed;
    const auto wall_ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                             std::chrono::system_clock::now().time_since_epoch())
                             .count();
    const auto p = pheromones();
    view.publish(frames.frame(w, whole, wall_ms, nullptr, &p));
    whole = false;
  };
  RunResult r = run_in_process(s, options);
  view.finish(summary_json(r));
  return r;
}

}  // namespace swarm::orchestrator
