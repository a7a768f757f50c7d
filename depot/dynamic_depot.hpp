// A depot that moves (mpfa_dynamic, mpfa_global_dynamic, mpfa_central): it exchanges pheromones
// like a static zone and commands its own motion through the world, from what it knows.
#pragma once

#include <cstdint>
#include <map>
#include <optional>

#include "core/messages.hpp"
#include "depot/static_depot.hpp"

namespace swarm::depot {

enum class Steering : std::uint8_t {
  kSightings = 0,  // eq. 5.1 on the sightings robots reported here (mpfa_dynamic)
  kOracle = 1,     // the world's k-means centroid (mpfa_global_dynamic: global information)
};

struct MovingDepotConfig {
  double speed = 0.032;  // m/s while following the resources (0.001 m per tick)
  Steering steering = Steering::kSightings;
  // mpfa_central: when it holds `capacity` resources the depot carries them to the central
  // depot and back; capacity 0 disables this.
  std::uint32_t capacity = 0;
  Vec2 central{0, 0};
  double central_radius = 0.25;
  double transport_speed = 0.16;
};

// Eq. 5.1 as a weighted centroid: sum(w_i p_i) / sum(w_i), w_i the resources sensed at p_i
// (the printed 1/N normalisation is not a position unless the weights sum to N).
std::optional<Vec2> weighted_centroid(const std::vector<Waypoint>& points);

enum class Trip : std::uint8_t { kForaging, kToCentral, kUnloading, kBack };

class MovingDepot {
 public:
  MovingDepot(std::uint32_t index, const DepotConfig& zone, const MovingDepotConfig& config);

  Command step(const Sense& s, const Inbox& in, Outbox& out);

  // The sightings the depot steers by now: live waypoints and robots' site-fidelity points.
  std::vector<Waypoint> sightings(double now_s) const;
  std::optional<Vec2> target() const { return target_; }
  Trip trip() const { return trip_; }
  const PheromoneStore& pheromones() const { return zone_.pheromones(); }

 private:
  std::uint32_t index_;
  StaticDepot zone_;  // the pheromone exchange is the static zone's
  MovingDepotConfig config_;
  std::map<BodyKey, Waypoint> fidelity_;  // by robot: the site it is returning to
  std::optional<Vec2> target_;
  Trip trip_ = Trip::kForaging;
  Vec2 left_from_{0, 0};
  double tick_rate_hz_;
};

}  // namespace swarm::depot
