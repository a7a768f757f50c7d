// Delivery depot trips: load at the source, drive the right-hand lane, unload, drive back.
#include "depot/transport_depot.hpp"

#include <cmath>

namespace swarm::depot {

const char* haul_name(Haul h) {
  switch (h) {
    case Haul::kLoading:
      return "loading";
    case Haul::kCrossingOut:
      return "crossing_out";
    case Haul::kDelivering:
      return "delivering";
    case Haul::kUnloading:
      return "unloading";
    case Haul::kCrossingBack:
      return "crossing_back";
    case Haul::kReturning:
      return "returning";
  }
  return "?";
}

namespace {
// The right-hand normal of the route from a to b.
Vec2 right_of(const Vec2& a, const Vec2& b) {
  const Vec2 u = b - a;
  const double n = u.norm();
  return n > 1e-12 ? Vec2(u.y() / n, -u.x() / n) : Vec2(0, 0);
}
}  // namespace

TransportDepot::TransportDepot(std::uint32_t /*index: its route says all it needs*/,
                               const TransportConfig& config)
    : config_(config), normal_(right_of(config.source, config.destination)) {
  const Vec2 u(-normal_.y(), normal_.x());  // along the route, source to destination
  dock_source_ = config.source + config.dock_source * u;
  dock_destination_ = config.destination - config.dock_destination * u;
}

bool TransportDepot::blocked_ahead(const Sense& s) const {
  // Along the route from the source: the return lane runs from the destination's dock down to
  // the source's. Near the destination, where the routes of a zone converge, nobody queues.
  const Vec2 u(-normal_.y(), normal_.x());
  const double me = (s.position - config_.source).dot(u);
  const double lane_start = (dock_destination_ - config_.source).dot(u);
  const double lane_end = (dock_source_ - config_.source).dot(u);
  if (me > lane_start - std::min(config_.free_zone, 0.5 * (lane_start - lane_end))) return false;
  // Ahead: within the following distance and a cone around the way down the lane (bodies pushed
  // a little off the lane still count, or the queue behind them presses on).
  const double cos_cone = std::cos(config_.follow_cone);
  for (const auto& n : s.neighbors) {
    const double d = n.offset.norm();
    if (d < 1e-9 || d > config_.follow_distance) continue;
    if (-n.offset.dot(u) >= cos_cone * d) return true;
  }
  return false;
}

Vec2 TransportDepot::load_point() const {
  return dock_source_ - config_.lane_offset * normal_;
}
Vec2 TransportDepot::unload_point() const {
  return dock_destination_ + config_.lane_offset * normal_;
}

bool TransportDepot::at(const Sense& s, const Vec2& p) const {
  return distance_sq(s.position, p) <= config_.arrival_tolerance * config_.arrival_tolerance;
}

// Near enough the dock for the world to transfer; others queueing there push a depot about, so
// an exact point is not required.
bool TransportDepot::docked(const Sense& s, const Vec2& dock) const {
  return distance_sq(s.position, dock) <=
         std::pow(config_.lane_offset + config_.arrival_tolerance, 2);
}

void TransportDepot::start(const Sense& s, double lateral) {
  started_ = true;
  waiting_since_ = s.tick;
  // Traffic rules start a depot on a lane: it drives that lane's way (an outbound one empty).
  if (config_.traffic) haul_ = lateral > 0 ? Haul::kDelivering : Haul::kReturning;
}

bool TransportDepot::advance(const Sense& s, double lateral) {
  switch (haul_) {
    case Haul::kLoading: {
      const bool full = s.load + 1e-9 >= config_.capacity;
      const bool waited = s.load > 0 && s.tick - waiting_since_ >= config_.patience_ticks;
      if (!full && !waited) return false;
      haul_ = Haul::kCrossingOut;
      return true;
    }
    case Haul::kCrossingOut:
      if (!(lateral >= 0.6 * config_.lane_offset)) return false;
      haul_ = Haul::kDelivering;
      return true;
    case Haul::kDelivering:
      if (!at(s, unload_point()) && !(docked(s, dock_destination_) && lateral > 0)) return false;
      haul_ = Haul::kUnloading;
      return true;
    case Haul::kUnloading:
      if (s.load != 0) return false;
      haul_ = Haul::kCrossingBack;
      return true;
    case Haul::kCrossingBack:
      if (!(lateral <= -0.6 * config_.lane_offset)) return false;
      haul_ = Haul::kReturning;
      return true;
    case Haul::kReturning:
      if (!at(s, load_point()) && !(docked(s, dock_source_) && lateral < 0)) return false;
      haul_ = Haul::kLoading;
      waiting_since_ = s.tick;
      return true;
  }
  return false;
}

Command TransportDepot::haul_command(const Sense& s) const {
  Command cmd;
  cmd.linear_speed = config_.speed;
  switch (haul_) {
    case Haul::kLoading:
      cmd.pickup = true;  // the world loads what the zone holds while the depot stands in it
      cmd.goal = load_point();
      cmd.activity = Activity::kAtDepot;
      break;
    case Haul::kCrossingOut:
      cmd.goal = dock_source_ + config_.lane_offset * normal_;
      cmd.activity = Activity::kDeparting;
      break;
    case Haul::kDelivering:
      cmd.goal = unload_point();
      cmd.activity = Activity::kDeparting;
      break;
    case Haul::kUnloading:
      cmd.drop = true;
      cmd.goal = unload_point();
      cmd.activity = Activity::kAtDepot;
      break;
    case Haul::kCrossingBack:
      cmd.goal = dock_destination_ - config_.lane_offset * normal_;
      cmd.activity = Activity::kReturning;
      break;
    case Haul::kReturning:
      cmd.goal = load_point();
      cmd.activity = Activity::kReturning;
      break;
  }
  if (distance_sq(s.position, cmd.goal) < 1e-18) cmd.linear_speed = 0;
  return cmd;
}

void TransportDepot::keep_traffic(const Sense& s, Command& cmd) {
  queued_ = false;
  // Only the return lane queues: there a route's surplus depots wait for loads. Elsewhere a stop
  // would jam the zones where many routes meet (the explosion network's centre); bodies push.
  const bool driving = haul_ == Haul::kReturning && cmd.linear_speed > 0;
  if (!config_.traffic || !driving) {
    blocked_ticks_ = pushing_ticks_ = 0;
  } else if (pushing_ticks_ > 0) {
    --pushing_ticks_;
  } else if (blocked_ahead(s)) {
    queued_ = true;
    cmd.linear_speed = 0;
    if (++blocked_ticks_ >= config_.deadlock_ticks) {
      blocked_ticks_ = 0;
      pushing_ticks_ = config_.push_ticks;
    }
  } else {
    blocked_ticks_ = 0;
  }
}

Command TransportDepot::step(const Sense& s, const Inbox&, Outbox&) {
  // Crossed over: on the far side of the route's centre line, whatever pushed it along.
  const double lateral = (s.position - config_.source).dot(normal_);
  if (!started_) start(s, lateral);
  // Each phase ends on arrival (or a full load); a changed phase is handled in the same tick.
  for (int pass = 0; pass < 3 && advance(s, lateral); ++pass) {
  }
  Command cmd = haul_command(s);
  keep_traffic(s, cmd);
  return cmd;
}

}  // namespace swarm::depot
