// The history checker (after Jepsen): replays a run's event log, faults included, resource by
// resource, and says what was picked up, delivered, left where, lost or counted twice, and how
// long robots kept heading for a depot after it was killed.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/faults.hpp"

namespace swarm::orchestrator {

struct HistoryCheck {
  std::uint64_t placed = 0;     // initial and spawned
  std::uint64_t picked_up = 0;  // pickups
  std::uint64_t delivered = 0;  // drops robots made into a depot
  std::uint64_t collected = 0;  // as the world's end line says (reached a final depot)
  std::uint64_t on_ground = 0, carried = 0, held = 0;  // at the end; held: in depots, not collected
  std::uint64_t lost = 0;                              // placed but nowhere at the end
  std::uint64_t duplicated = 0;  // a resource taken from where it was not, or more than placed
  std::vector<std::string> anomalies;  // the first few, as "line N: what"
  bool ended = false;                  // the log has its end line
  bool agrees_with_world = false;      // the end line's counts equal the replay's
  std::uint64_t faults = 0;
  std::uint64_t deaths = 0, rejoins = 0;  // bodies the world found dead, and found back
  // Re-routing: from a depot's kill or stop to the last robot heading for it turning away. A
  // robot hears of a death only near the depot (agent/live_depots.hpp), so this includes the trip.
  double max_reroute_s = 0;
  std::uint64_t reroutes = 0;  // robots heading for a depot as it died, or choosing it while dead
  std::uint64_t reroutes_unfinished = 0;  // still heading for a dead depot when the run ended
  std::uint64_t reroutes_outlasted = 0;   // still heading for it when it rejoined: no turn needed
  // Wasted trips: robots choosing a depot already dead, and the robot-seconds spent heading for
  // dead depots by the robots that then turned away or were still on the way at the end.
  std::uint64_t chose_dead = 0;
  double wasted_trip_s = 0;
  std::uint64_t refusals = 0;         // drops a dead depot refused
  std::uint64_t repeat_refusals = 0;  // a robot refused again by the same dead depot
  bool ok() const { return ended && lost == 0 && duplicated == 0 && agrees_with_world; }
};

// `lines`: "<tick> <kind> <fields...>" as world::EventLog writes them, fault lines
// ("<tick> fault <action> <target> ...") merged in at their ticks.
HistoryCheck check_history(const std::vector<std::string>& lines, double tick_rate_hz);
nlohmann::json to_json(const HistoryCheck& c);
// The verdict and the fault schedule into a run summary: faults, checker, max_reroute_s, and
// resources_lost / resources_duplicated as the worse of the world's own audit and the replay.
void add_check(nlohmann::json& j, const HistoryCheck& c, const std::vector<FaultEvent>& faults);

}  // namespace swarm::orchestrator
