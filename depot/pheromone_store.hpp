// A depot's pheromone waypoint list: strengths decay as exp(-lambda_pd t) (eq. 5.4) and
// waypoints below the threshold evaporate.
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "core/messages.hpp"

namespace swarm::depot {

class PheromoneStore {
 public:
  static constexpr double kThreshold = 0.001;

  explicit PheromoneStore(double decay_rate) : decay_rate_(decay_rate) {}

  // A waypoint of strength 1 laid at `laid_s` seconds.
  void add(const Vec2& position, std::uint32_t density, double laid_s);
  // Strength now of a waypoint laid at `laid_s`.
  double strength(double laid_s, double now_s) const;
  // Drops every waypoint whose strength fell below the threshold.
  void evaporate(double now_s);
  // The live waypoints with their strengths now, in the order they were laid.
  void live(double now_s, std::vector<Waypoint>& out) const;
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    Vec2 position;
    std::uint32_t density;
    double laid_s;
  };
  double decay_rate_;
  std::vector<Entry> entries_;
};

}  // namespace swarm::depot
