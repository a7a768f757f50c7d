// After a launch: the world's result, the history (its events with the faults merged in at their
// ticks), the checker's verdict and the bodies' counters, gathered from the run folder.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/faults.hpp"
#include "core/scenario.hpp"

namespace swarm::orchestrator {

// A fault as the launcher applied it (or saw it from outside).
struct FaultRecord {
  FaultEvent fault;
  std::string target;  // robot-carrying resolved
  std::uint32_t tick = 0;
  double wall_s = 0;
  pid_t pid = -1;
  std::string note;  // "new pid 123", "target not running", "external: signal Killed"
};

// "TICK fault ACTION TARGET ...": a fault's line in the history.
std::string fault_line(const FaultRecord& a, double hz);

// A line the launcher adds to the world's frames (docs/view.md), at a tick: a fault it applied,
// the depots' pheromone waypoints.
struct ViewNote {
  std::uint32_t tick = 0;
  std::string line;
};
// {"note": the fault's line, "t", "s"}.
std::string fault_note(const FaultRecord& a, double hz);
// The notes into the world's frames.jsonl, each before the first frame of its tick or later
// (in tick order; notes of one tick as given), so that a replay shows them; nothing when the
// file is not there.
void add_view_notes(const std::string& frames_path, std::vector<ViewNote> notes);

// The world's events (lines "TICK kind ...") with each fault's line before the events of its
// tick.
std::vector<std::string> merge_history(const std::vector<std::string>& events,
                                       const std::vector<FaultRecord>& faults, double hz);
nlohmann::json fault_history_json(const std::vector<FaultRecord>& faults, double hz);

struct Harvest {
  const Scenario& scenario;
  std::string run_dir;
  std::vector<std::string> bodies;  // names of every process but the world
  std::vector<FaultRecord> faults;
  std::size_t faults_pending = 0;
  std::string world_death;           // the world was killed: the result is what the history holds
  std::uint32_t last_tick = 0;       // the world's last clock record
  std::string history_path;          // also copy the history here ("": no)
  std::vector<ViewNote> view_notes;  // for frames.jsonl, besides the faults
};

// The run's result: the world's summary (or, from a killed world, what is known), the history
// checked, the bodies' counters summed. Throws std::runtime_error when the world wrote no
// result it should have.
nlohmann::json harvest(const Harvest& h);

}  // namespace swarm::orchestrator
