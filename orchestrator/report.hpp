// Results as a person or a script wants them: JSON summary, CSV rows, per-minute CSV, SVG arena.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "orchestrator/engine.hpp"

namespace swarm::orchestrator {

// One run's summary; the keys are the public result schema (docs/results.md).
nlohmann::json summary_json(const RunResult& r);
// Header and one row of the all-runs CSV, same fields as the JSON scalars.
std::string csv_header();
std::string csv_row(const RunResult& r);
// minute, collected in that minute, cumulative.
std::string per_minute_csv(const RunResult& r);
// The arena at the end: resources left, zones, robot trails, pheromone waypoints.
std::string arena_svg(const RunResult& r);

}  // namespace swarm::orchestrator
