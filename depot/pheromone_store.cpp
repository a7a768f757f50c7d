// Pheromone waypoints stored as (place, time laid): strength is computed, never integrated, so
// it is exact at any tick rate.
#include "depot/pheromone_store.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::depot {

void PheromoneStore::add(const Vec2& position, std::uint32_t density, double laid_s) {
  entries_.push_back({position, density, laid_s});
}

double PheromoneStore::strength(double laid_s, double now_s) const {
  return std::exp(-decay_rate_ * (now_s - laid_s));
}

void PheromoneStore::evaporate(double now_s) {
  entries_.erase(
      std::remove_if(entries_.begin(), entries_.end(),
                     [&](const Entry& e) { return strength(e.laid_s, now_s) < kThreshold; }),
      entries_.end());
}

void PheromoneStore::live(double now_s, std::vector<Waypoint>& out) const {
  out.clear();
  for (const auto& e : entries_) {
    const double s = strength(e.laid_s, now_s);
    if (s >= kThreshold) out.push_back({e.position, s, e.density});
  }
}

}  // namespace swarm::depot
