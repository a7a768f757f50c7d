// Planar geometry shared by every layer: vectors, angles, rectangles and the one range test.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace swarm {

using Vec2 = Eigen::Vector2d;

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2.0 * kPi;

// Wraps an angle to [-pi, pi]; std::remainder is exact, so the result is the same everywhere.
inline double wrap_angle(double a) {
  return std::remainder(a, kTwoPi);
}

inline Vec2 unit(double theta) {
  return {std::cos(theta), std::sin(theta)};
}

inline double distance_sq(const Vec2& a, const Vec2& b) {
  const double dx = a.x() - b.x();
  const double dy = a.y() - b.y();
  return dx * dx + dy * dy;
}

// The single definition of "in range": the world's radio manifests, every Bus filter and the
// logic call this, so that they drop exactly the same messages.
inline bool within_range(const Vec2& a, const Vec2& b, double radius) {
  return distance_sq(a, b) <= radius * radius;
}

struct Rect {
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;

  static Rect centred(double width, double height) {
    return {-width / 2, -height / 2, width / 2, height / 2};
  }
  Rect inset(double d) const { return {min_x + d, min_y + d, max_x - d, max_y - d}; }
  double width() const { return max_x - min_x; }
  double height() const { return max_y - min_y; }
  bool contains(const Vec2& p) const {
    return p.x() >= min_x && p.x() <= max_x && p.y() >= min_y && p.y() <= max_y;
  }
  Vec2 clamp(const Vec2& p) const {
    return {std::clamp(p.x(), min_x, max_x), std::clamp(p.y(), min_y, max_y)};
  }
  // Where the ray from `from` (inside) along `theta` leaves the rectangle.
  Vec2 ray_exit(const Vec2& from, double theta) const {
    const Vec2 d = unit(theta);
    double t = 1e300;
    if (d.x() > 1e-12) t = std::min(t, (max_x - from.x()) / d.x());
    if (d.x() < -1e-12) t = std::min(t, (min_x - from.x()) / d.x());
    if (d.y() > 1e-12) t = std::min(t, (max_y - from.y()) / d.y());
    if (d.y() < -1e-12) t = std::min(t, (min_y - from.y()) / d.y());
    return clamp(from + std::max(t, 0.0) * d);
  }
};

}  // namespace swarm
