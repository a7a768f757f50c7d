// A run's summary as JSON: the public result schema shared by `swarm run` and `swarm launch`.
#pragma once

#include <nlohmann/json.hpp>

#include "core/layout.hpp"
#include "core/scenario.hpp"
#include "world/world.hpp"

namespace swarm::world {

// scenario, algorithm, distribution, seed, robots, depots and every WorldMetrics field.
nlohmann::json run_summary(const Scenario& s, const Layout& layout, const WorldMetrics& m);

}  // namespace swarm::world
