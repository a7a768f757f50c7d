// The foot-bot's ring of proximity sensors, as ARGoS models it (plugins/robots/foot-bot,
// footbot_entity.cpp and footbot_proximity_default_sensor.cpp): the world measures what each
// ray reads, the chapter 5-6 collision rule (agent/motion.hpp) decides from the readings.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <utility>

#include "core/geometry.hpp"

namespace swarm::proximity {

inline constexpr std::size_t kRays = 24;
inline constexpr double kRange = 0.1;  // m beyond the body's rim

// Ray i points this far from the heading (counter-clockwise): 7.5 + 15 i degrees.
inline double ray_angle(std::size_t i) {
  return kPi / 24 + static_cast<double>(i) * kPi / 12;
}

// unit(ray_angle(i)), computed once: the robot-frame direction of each ray.
inline const Vec2& ray_direction(std::size_t i) {
  static const auto table = [] {
    std::array<Vec2, kRays> t;
    for (std::size_t k = 0; k < kRays; ++k) t[k] = unit(ray_angle(k));
    return t;
  }();
  return table[i];
}

// ARGoS's foot-bot reading of an obstacle `d` metres along a ray from the rim: 1 at contact,
// about 0.1 at the end of the ray, 0 when nothing is hit.
inline double reading(double d) {
  if (d < 0.009889556) return 1.0;
  return 0.0100527 / (d + 0.000163144);
}

// Distance along a ray from `origin` in direction `u` (unit) to a disc, or -1 when the ray
// misses it within kRange. A ray that starts inside the disc hits at once.
inline double hit_disc(const Vec2& origin, const Vec2& u, const Vec2& centre, double radius) {
  const Vec2 m = origin - centre;
  const double c = m.squaredNorm() - radius * radius;
  if (c <= 0) return 0.0;
  const double b = m.dot(u);
  const double disc = b * b - c;
  if (b >= 0 || disc < 0) return -1.0;
  const double t = -b - std::sqrt(disc);
  return t <= kRange ? t : -1.0;
}

// The same for an axis-aligned box (the slab test).
inline double hit_box(const Vec2& origin, const Vec2& u, const Rect& box) {
  if (box.contains(origin)) return 0.0;
  double lo = 0, hi = kRange;
  for (int k = 0; k < 2; ++k) {
    const double o = origin[k], d = u[k];
    const double mn = k == 0 ? box.min_x : box.min_y, mx = k == 0 ? box.max_x : box.max_y;
    if (std::abs(d) < 1e-12) {
      if (o < mn || o > mx) return -1.0;
      continue;
    }
    double t0 = (mn - o) / d, t1 = (mx - o) / d;
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
    if (lo > hi) return -1.0;
  }
  return lo;
}

// One robot's ring at one tick: each ray keeps the nearest body it meets.
class Ring {
 public:
  Ring(const Vec2& centre, double heading, double rim)
      : centre_(centre), heading_(heading), rim_(rim) {
    for (double& h : hit_) h = -1;
  }
  // Bodies farther than this from the centre (plus their radius) meet no ray.
  double reach() const { return rim_ + kRange; }
  void disc(const Vec2& c, double radius) {
    if (distance_sq(c, centre_) > (reach() + radius) * (reach() + radius)) return;
    aim();
    for (std::size_t i = 0; i < kRays; ++i) keep(i, hit_disc(origin(i), dir_[i], c, radius));
  }
  void box(const Rect& b) {
    if (distance_sq(b.clamp(centre_), centre_) > reach() * reach()) return;
    aim();
    for (std::size_t i = 0; i < kRays; ++i) keep(i, hit_box(origin(i), dir_[i], b));
  }
  template <class Out>
  void read(Out& out) const {
    for (double t : hit_) out.push_back(t < 0 ? 0.0 : reading(t));
  }

 private:
  // The rays' world directions, worked out only once a body is within reach (most ticks none is).
  void aim() {
    if (aimed_) return;
    for (std::size_t i = 0; i < kRays; ++i) dir_[i] = unit(heading_ + ray_angle(i));
    aimed_ = true;
  }
  Vec2 origin(std::size_t i) const { return centre_ + rim_ * dir_[i]; }
  void keep(std::size_t i, double t) {
    if (t >= 0 && (hit_[i] < 0 || t < hit_[i])) hit_[i] = t;
  }
  Vec2 centre_;
  double heading_;
  double rim_;
  bool aimed_ = false;
  Vec2 dir_[kRays];
  double hit_[kRays];
};

// The mean of the readings as vectors along their rays, in the robot's frame (x ahead):
// BaseController::GetCollisionVector of the chapter 5-6 code.
template <class Readings>
Vec2 mean_vector(const Readings& r) {
  Vec2 sum(0, 0);
  if (r.size() == 0) return sum;
  for (std::size_t i = 0; i < r.size(); ++i)
    if (r[i] != 0) sum += r[i] * ray_direction(i);  // a zero reading adds nothing
  return sum / static_cast<double>(r.size());
}

}  // namespace swarm::proximity
