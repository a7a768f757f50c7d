#include "core/validate.hpp"

#include <cmath>

namespace swarm {
namespace {

bool finite(double x) {
  return std::isfinite(x) && std::abs(x) <= kMaxCoordinate;
}
bool finite(const Vec2& v) {
  return finite(v.x()) && finite(v.y());
}

const char* invalid(const Waypoint& w) {
  if (!finite(w.position)) return "a waypoint position is not a finite coordinate";
  if (!std::isfinite(w.strength) || w.strength < 0 || w.strength > 1)
    return "a waypoint strength is outside [0, 1]";
  return nullptr;
}

// News cannot be newer than the message that carries it.
const char* invalid_news(const std::vector<DepotNews>& news, std::uint32_t tick) {
  if (news.size() > kMaxDepotNews) return "the depot news list is too long";
  for (const auto& n : news)
    if (n.tick > tick) return "a depot news item is newer than its message";
  return nullptr;
}

}  // namespace

const char* invalid(const Command& c) {
  if (!std::isfinite(c.linear_speed) || !std::isfinite(c.angular_speed))
    return "a speed is not finite";
  if (!finite(c.goal)) return "the goal is not a finite coordinate";
  if (static_cast<int>(c.activity) >= kActivityCount)
    return "the activity is not one of the protocol's";
  if (c.sends.size() > kMaxListEntries) return "the send list is too long";
  return nullptr;
}

const char* invalid(const Pheromone& p) {
  if (!finite(p.sender_position)) return "the sender position is not a finite coordinate";
  if (p.kind != PheromoneKind::kVisit && p.kind != PheromoneKind::kReply)
    return "the kind is neither visit nor reply";
  if (p.waypoints.size() > kMaxWaypoints) return "the waypoint list is too long";
  for (const auto& w : p.waypoints)
    if (const char* why = invalid(w)) return why;
  if (p.has_sighting)
    if (const char* why = invalid(p.sighting)) return why;
  return invalid_news(p.news, p.tick);
}

const char* invalid(const DepotStatus& d) {
  if (!finite(d.sender_position) || !finite(d.position))
    return "a position is not a finite coordinate";
  if (!std::isfinite(d.radius) || d.radius < 0) return "the radius is not a finite length";
  return invalid_news(d.news, d.tick);
}

const char* invalid(const Sense& s) {
  if (!finite(s.position) || !finite(s.radio_position) || !std::isfinite(s.heading))
    return "the pose is not finite";
  if (s.has_oracle_goal && !finite(s.oracle_goal)) return "the oracle goal is not finite";
  for (const auto& r : s.resources)
    if (!finite(r.position)) return "a resource position is not finite";
  for (const auto& n : s.neighbors)
    if (!finite(n.offset)) return "a neighbour offset is not finite";
  for (const auto& b : s.beacons)
    if (!finite(b.position) || !std::isfinite(b.radius) || b.radius < 0)
      return "a beacon is not finite";
  if (s.manifest.size() > kMaxListEntries) return "the manifest is too long";
  return nullptr;
}

const char* invalid(const Clock& c) {
  if (static_cast<int>(c.phase) > static_cast<int>(RunPhase::kFinished))
    return "the phase is not one of the protocol's";
  if (!std::isfinite(c.sim_time_s)) return "the time is not finite";
  return nullptr;
}

}  // namespace swarm
