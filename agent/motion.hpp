// How a searching robot drives: turn-then-go towards a point, turn on the spot, and the
// committed collision-avoidance manoeuvre of ch. 4.8.2. The same rules as the CPFA controller
// shared by the CPFA and DDSA controllers.
#pragma once

#include <algorithm>
#include <cmath>

#include "agent/robot_config.hpp"
#include "core/geometry.hpp"
#include "core/messages.hpp"

namespace swarm::agent::motion {

// Obstacles inside this cone ahead trigger avoidance; the turn puts them outside it (the
// research code's proximity rule, CPFA-ARGoS CollisionDetection).
inline constexpr double kAvoidCone = 37.5 * kPi / 180.0;

// This tick's wheel command: forward speed (m/s) and turn rate (rad/s).
struct Motion {
  double v = 0, w = 0;
};

// Towards `target`: turn on the spot until roughly facing it, then drive while correcting.
inline Motion drive_to(const RobotConfig& c, const Vec2& pos, double heading, const Vec2& target) {
  const Vec2 d = target - pos;
  const double dist = d.norm();
  if (dist < 1e-9) return {};
  const double err = wrap_angle(std::atan2(d.y(), d.x()) - heading);
  const double hz = c.tick_rate_hz;
  const double w = std::clamp(err * hz, -c.rotation_speed, c.rotation_speed);
  if (std::abs(err) > c.angle_tolerance) return {0.0, w};  // turn on the spot first
  return {std::min(c.forward_speed, dist * hz), w};
}

// One tick of a turn on the spot; `remaining` (rad) shrinks towards 0.
inline Motion rotate(const RobotConfig& c, double& remaining) {
  const double hz = c.tick_rate_hz;
  const double w = std::clamp(remaining * hz, -c.rotation_speed, c.rotation_speed);
  remaining -= w / hz;
  if (std::abs(remaining) < 1e-12) remaining = 0;
  return {0.0, w};
}

// The avoidance manoeuvre's state: a robot ahead within the collision-sensing distance makes it
// turn away and then drive one avoidance step, whatever its task wanted this tick.
class Avoidance {
 public:
  bool active() const { return avoiding_; }
  void reset() {
    avoiding_ = false;
    turn_ = drive_ = 0;
  }

  // `m` is what the task wants; the result is what the wheels do.
  Motion apply(const RobotConfig& c, const Sense& s, double heading, Motion m) {
    // Committed: finish the turn, then the short drive (physics resolves any bump), so that a
    // robot in a crowd still makes progress instead of spinning on the spot.
    if (turn_ != 0) return rotate(c, turn_);
    if (drive_ > 0) {
      const double v = std::min(c.forward_speed, drive_ * c.tick_rate_hz);
      drive_ -= v / c.tick_rate_hz;
      if (drive_ < 1e-12) drive_ = 0;
      return {v, 0.0};
    }
    Vec2 ahead_sum(0, 0), repulsion(0, 0);
    bool ahead = false;
    for (const auto& n : s.neighbors) {
      const double d2 = std::max(n.offset.squaredNorm(), 1e-6);
      repulsion -= n.offset / d2;
      const double bearing = wrap_angle(std::atan2(n.offset.y(), n.offset.x()) - heading);
      if (std::abs(bearing) < kAvoidCone) {
        ahead_sum += n.offset;
        ahead = true;
      }
    }
    if (!ahead) {
      avoiding_ = false;
      return m;
    }
    const double b = wrap_angle(std::atan2(ahead_sum.y(), ahead_sum.x()) - heading);
    // Towards the freer side: where the neighbours' repulsion points, else away from the
    // obstacle ahead.
    const double lateral = repulsion.dot(unit(heading + kPi / 2));
    const bool turn_left = lateral != 0 ? lateral > 0 : b < 0;
    turn_ = (turn_left ? 1 : -1) * (kAvoidCone + std::abs(b));
    drive_ = c.avoidance_step;
    avoiding_ = true;
    return rotate(c, turn_);
  }

 private:
  bool avoiding_ = false;
  double turn_ = 0;   // rad still to turn
  double drive_ = 0;  // m still to drive
};

// The tick's wheels: avoidance overrides the task's motion while the robot moves and neither
// picks up nor drops; the activity says which of the two drove it.
inline void drive(Command& cmd, Avoidance& avoidance, const RobotConfig& c, const Sense& s, double heading,
                  Motion m, bool moving, Activity task) {
  if (moving && !cmd.pickup && !cmd.drop) {
    m = avoidance.apply(c, s, heading, m);
  } else {
    avoidance.reset();
  }
  cmd.linear_speed = m.v;
  cmd.angular_speed = m.w;
  cmd.activity = avoidance.active() ? Activity::kAvoiding : task;
}

}  // namespace swarm::agent::motion
