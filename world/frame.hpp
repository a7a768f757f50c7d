// Frames of a run, for the live view and its replay: what the world arbitrates, a few times a
// second of simulated time. One JSON object per line: first the scene (what never moves), then
// frames: robots, depots, the resources on the ground as changes since the last frame, collected,
// and the timeline's events. The world writes them; `swarm view` draws them.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "world/world.hpp"

namespace swarm::world {

// The arena, obstacles, depot sites and transport links: the scene line.
std::string scene_line(const World& w);

// The replay's frames, every this many ticks: 10 a simulated second, fewer for large swarms.
std::uint32_t frame_period(const World& w);

// What a frame carries beyond the World, where its builder has it (nullptr: not there).
struct FrameExtras {
  const std::vector<std::uint64_t>* late = nullptr;  // real time: late commands, World::bodies()
  // Each depot's live pheromone waypoints: in process only, as the world never sees them.
  const std::vector<std::vector<Waypoint>>* pheromones = nullptr;
  // The world server's timeline lines (ServerCounters::timeline: lapses), oldest first.
  const std::vector<std::string>* timeline = nullptr;
};

class FrameBuilder {
 public:
  // The frame at w's current tick, as a line. Resources are the changes since this builder's last
  // frame, or all of them when `full` (the first frame always is). wall_ms: when it was taken
  // (0 in files, which must not depend on the machine). Events: the timeline's since the last
  // frame, the World's and then the server's.
  std::string frame(const World& w, bool full, std::int64_t wall_ms,
                    const FrameExtras& extras = {});

 private:
  std::vector<std::uint8_t> on_ground_;  // by resource id, as of the last frame
  std::size_t events_seen_ = 0, server_seen_ = 0;
  bool started_ = false;
};

// When a live view gets its next frame: at most every 40 ms of wall clock (`now`, the caller's:
// the world reads no clock), and at once when a body dies or rejoins, so that the view shows a
// death when the world declares it.
class LivePace {
 public:
  bool due(const World& w, std::chrono::steady_clock::time_point now);

 private:
  std::chrono::steady_clock::time_point last_{};
  std::uint64_t changes_ = 0;  // deaths and rejoins so far
};

// Event kinds the timeline shows (deliveries, faults, deaths, rejoins), from an event line.
bool timeline_event(const std::string& line);

}  // namespace swarm::world
