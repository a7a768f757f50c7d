// Moving depots: steering by reported sightings (eq. 5.1) or by the oracle, and the central
// delivery trip of ch. 5.7.5.
#include "depot/dynamic_depot.hpp"

namespace swarm::depot {

std::optional<Vec2> weighted_centroid(const std::vector<Waypoint>& points) {
  Vec2 sum(0, 0);
  double weight = 0;
  for (const auto& p : points) {
    const double w = p.density + 1.0;  // the resource found plus the c others sensed near it
    sum += w * p.position;
    weight += w;
  }
  if (weight <= 0) return std::nullopt;
  return Vec2(sum / weight);
}

MovingDepot::MovingDepot(std::uint32_t index, const DepotConfig& zone,
                         const MovingDepotConfig& config)
    : index_(index), zone_(index, zone), config_(config), tick_rate_hz_(zone.tick_rate_hz) {}

std::vector<Waypoint> MovingDepot::sightings(double now_s) const {
  std::vector<Waypoint> out;
  zone_.pheromones().live(now_s, out);
  for (const auto& [robot, w] : fidelity_) out.push_back(w);
  return out;
}

Command MovingDepot::step(const Sense& s, const Inbox& in, Outbox& out) {
  Command cmd = zone_.step(s, in, out);
  const BodyKey me = depot_key(index_);
  // A robot's site-fidelity point counts while it is returning there; a visit without one
  // (it gave up, or follows a pheromone instead) withdraws it.
  for (const auto& p : in.pheromones) {
    if (p.kind != PheromoneKind::kVisit || p.to != me) continue;
    if (p.has_sighting)
      fidelity_[p.sender] = p.sighting;
    else
      fidelity_.erase(p.sender);
  }
  const double now = s.tick / tick_rate_hz_;

  if (config_.capacity > 0) {
    const bool at_centre =
        within_range(s.position, config_.central, config_.central_radius * (1 - 1e-9));
    switch (trip_) {
      case Trip::kForaging:
        if (s.load >= config_.capacity) {
          trip_ = Trip::kToCentral;
          left_from_ = s.position;
        }
        break;
      case Trip::kToCentral:
        if (at_centre) trip_ = Trip::kUnloading;
        break;
      case Trip::kUnloading:
        if (s.load == 0) trip_ = Trip::kBack;
        break;
      case Trip::kBack:
        if (distance_sq(s.position, left_from_) < 1e-12) trip_ = Trip::kForaging;
        break;
    }
    switch (trip_) {
      case Trip::kToCentral:
        cmd.activity = Activity::kDeparting;
        cmd.goal = config_.central;
        cmd.linear_speed = config_.transport_speed;
        return cmd;
      case Trip::kUnloading:
        cmd.activity = Activity::kDeparting;
        cmd.drop = true;
        return cmd;
      case Trip::kBack:
        cmd.activity = Activity::kReturning;
        cmd.goal = left_from_;
        cmd.linear_speed = config_.transport_speed;
        return cmd;
      case Trip::kForaging:
        break;
    }
  }

  if (config_.steering == Steering::kOracle)
    target_ = s.has_oracle_goal ? std::optional<Vec2>(s.oracle_goal) : std::nullopt;
  else
    target_ = weighted_centroid(sightings(now));
  cmd.activity = Activity::kIdle;
  if (target_ && distance_sq(*target_, s.position) > 1e-12) {
    cmd.goal = *target_;
    cmd.linear_speed = config_.speed;
    cmd.activity = Activity::kSearching;
  }
  return cmd;
}

}  // namespace swarm::depot
