// How a searching robot drives: turn-then-go towards a point, turn on the spot, and collision
// avoidance (ch. 4.8.2, 5.7.3) by the rule the scenario names; shared by the CPFA and DDSA
// controllers.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "agent/robot_config.hpp"
#include "core/geometry.hpp"
#include "core/messages.hpp"
#include "core/proximity.hpp"
#include "core/rng.hpp"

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

// CPFA-ARGoS master's rule: a body ahead within the collision-sensing distance makes the robot
// turn away and then drive one avoidance step, whatever its task wanted this tick.
class ConeAvoidance {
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

// The chapter 5-6 research code's rule (BaseController::CollisionDetection and Move, commit
// 1af9bc0): the mean of the proximity readings, when it points within the cone (37.5 degrees)
// of the heading, stops the robot, replaces its plans by one search step forward and turns it by
// that vector's angle, re-checked every tick. Both branches of the code turn clockwise (a
// negative angle given to SetLeftTurn turns right). For a random 0-1 s after a detection, a
// turn is driven forward instead.
class ProximityAvoidance {
 public:
  // Collision time counts only the ticks that detect, as the research code's counter.
  bool active() const { return detected_; }
  void reset() {
    detected_ = false;
    turn_ticks_ = step_ticks_ = 0;
  }

  Motion apply(const RobotConfig& c, const Sense& s, Motion m, Rng& rng) {
    const Vec2 v = proximity::mean_vector(s.proximity);
    const double angle = std::atan2(v.y(), v.x());
    detected_ = v.squaredNorm() > 0 && std::abs(angle) <= c.avoidance_cone;
    if (detected_) {
      turn_ticks_ = ticks(std::abs(angle) / c.rotation_speed, c);
      step_ticks_ = ticks(c.search_step / c.forward_speed, c);
      // (size_t)(U * ticks per second): the last tick whose turns are driven forward.
      const double delay = rng.uniform(c.avoidance_delay_min, c.avoidance_delay_max);
      forward_until_ = s.tick + static_cast<std::uint32_t>(delay * c.tick_rate_hz);
      delayed_ = true;
      if (turn_ticks_ == 0) return {};  // dead ahead: a zero turn is a stop
      --turn_ticks_;
      return {0.0, -c.rotation_speed};
    }
    const bool drive_turns = delayed_ && s.tick <= forward_until_;
    if (turn_ticks_ > 0) {
      --turn_ticks_;
      return drive_turns ? Motion{c.forward_speed, 0.0} : Motion{0.0, -c.rotation_speed};
    }
    if (step_ticks_ > 0) {
      --step_ticks_;
      return {c.forward_speed, 0.0};
    }
    if (drive_turns && m.v == 0 && m.w != 0) return {c.forward_speed, 0.0};  // the task's turns too
    return m;
  }

 private:
  // The research code's timed movements: whole ticks, rounded up.
  static std::uint32_t ticks(double seconds, const RobotConfig& c) {
    return static_cast<std::uint32_t>(std::ceil(seconds * c.tick_rate_hz));
  }
  bool detected_ = false;
  std::uint32_t turn_ticks_ = 0;  // clockwise turn still to do
  std::uint32_t step_ticks_ = 0;  // the forward search step pushed on detection
  std::uint32_t forward_until_ = 0;
  bool delayed_ = false;  // a detection has set forward_until_
};

// The chapter 3-4 research code's rule (iAnt-ARGoS lukey_development @b28a598,
// iAnt_controller.cpp, IsCollisionDetected and ApproachTheTarget): the robot goes on only while
// the mean proximity vector lies within the cone (15 degrees) and is shorter than 0.05, so one
// front ray alone is ignored; otherwise it arcs away from the vector's side on wheels at the
// rotation speed and half of it, re-checked every tick. For U(delay) s after, it does not turn
// towards its target but drives straight on.
class IantAvoidance {
 public:
  bool active() const { return detected_; }
  void reset() {
    detected_ = false;
    delayed_ = false;
  }

  Motion apply(const RobotConfig& c, const Sense& s, Motion m, Rng& rng) {
    const Vec2 v = proximity::mean_vector(s.proximity);
    const double angle = std::atan2(v.y(), v.x());
    detected_ = !(std::abs(angle) <= c.avoidance_cone && v.norm() < kClearLength);
    if (detected_) {
      const double delay = rng.uniform(c.avoidance_delay_min, c.avoidance_delay_max);
      straight_until_ = s.tick + static_cast<std::uint32_t>(delay * c.tick_rate_hz);
      delayed_ = true;
      // Outer wheel at the spin's wheel speed u, inner at u / 2: v = 3u / 4, w = u / (2 axle).
      const double u = c.rotation_speed * kHalfAxle;
      return {0.75 * u, (angle > 0 ? -1 : 1) * u / (4 * kHalfAxle)};
    }
    if (delayed_ && s.tick <= straight_until_) return {c.forward_speed, 0.0};
    return m;
  }

 private:
  static constexpr double kClearLength = 0.05;
  static constexpr double kHalfAxle = 0.07;  // m: half the foot-bot's 0.14 m interwheel distance
  bool detected_ = false;
  bool delayed_ = false;
  std::uint32_t straight_until_ = 0;
};

// The rule the scenario names (robots.collision_rule).
class Avoidance {
 public:
  bool active() const {
    switch (rule_) {
      case scenario::PROXIMITY:
        return proximity_.active();
      case scenario::IANT:
        return iant_.active();
      default:
        return cone_.active();
    }
  }
  void reset() {
    cone_.reset();
    proximity_.reset();
    iant_.reset();
  }
  void set_rule(scenario::CollisionRule rule) { rule_ = rule; }
  // The proximity rule holds in every phase (the ch. 5 code's Move() runs in all of them).
  bool every_phase() const { return rule_ == scenario::PROXIMITY; }
  Motion apply(const RobotConfig& c, const Sense& s, double heading, Motion m, Rng& rng) {
    switch (rule_) {
      case scenario::PROXIMITY:
        return proximity_.apply(c, s, m, rng);
      case scenario::IANT:
        return iant_.apply(c, s, m, rng);
      default:
        return cone_.apply(c, s, heading, m);
    }
  }

 private:
  scenario::CollisionRule rule_ = scenario::CONE;
  ConeAvoidance cone_;
  ProximityAvoidance proximity_;
  IantAvoidance iant_;
};

// The tick's wheels: avoidance overrides the task's motion (while the robot moves and neither
// picks up nor drops, under the cone rule); the activity says which of the two drove it.
inline void drive(Command& cmd, Avoidance& avoidance, const RobotConfig& c, const Sense& s,
                  double heading, Motion m, bool moving, Activity task, Rng& rng) {
  if (avoidance.every_phase() || (moving && !cmd.pickup && !cmd.drop)) {
    m = avoidance.apply(c, s, heading, m, rng);
  } else {
    avoidance.reset();
  }
  cmd.linear_speed = m.v;
  cmd.angular_speed = m.w;
  cmd.activity = avoidance.active() ? Activity::kAvoiding : task;
}

}  // namespace swarm::agent::motion
