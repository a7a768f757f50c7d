// DDSA spiral legs (eqs. 7.1-7.2) and the clamped, resumable waypoint cursor.
#include "agent/ddsa_spiral.hpp"

#include <algorithm>
#include <stdexcept>

namespace swarm::agent {
namespace {

constexpr char kDirections[4] = {'N', 'E', 'S', 'W'};
constexpr std::int64_t kDx[4] = {0, 1, 0, -1};
constexpr std::int64_t kDy[4] = {1, 0, -1, 0};

// Clamped legs shorter than this are empty: nothing to drive, nothing to sweep.
constexpr double kEmptyLeg = 1e-9;

}  // namespace

std::uint32_t ddsa_leg_steps(char dir, std::uint32_t c, std::uint32_t i, std::uint32_t r) {
  if (c == 0 || i == 0 || i > r)
    throw std::invalid_argument("ddsa_leg_steps: need c >= 1 and 1 <= i <= r");
  const std::uint32_t north = c == 1 ? i : (2 * c - 3) * r + 2 * i;  // eq. 7.1
  switch (dir) {
    case 'N':
    case 'E':
      return north;
    case 'S':
    case 'W':
      return c == 1 ? 2 * i : north + r;  // eq. 7.2
  }
  throw std::invalid_argument("ddsa_leg_steps: direction must be N, E, S or W");
}

DdsaSpiral::DdsaSpiral(std::uint32_t robot_i, std::uint32_t robots_r, double gap_m, Vec2 centre,
                       Rect forage_area)
    : i_(robot_i), r_(robots_r), g_(gap_m), centre_(centre), area_(forage_area) {
  if (i_ == 0 || i_ > r_) throw std::invalid_argument("DdsaSpiral: need 1 <= i <= r");
  if (!(g_ > 0)) throw std::invalid_argument("DdsaSpiral: the gap g must be positive");
  if (!(area_.max_x >= area_.min_x && area_.max_y >= area_.min_y))
    throw std::invalid_argument("DdsaSpiral: empty forage area");
  restart();
  passes_ = 0;
}

Vec2 DdsaSpiral::at(std::int64_t sx, std::int64_t sy) const {
  // Whole steps times g from the centre: no drift however long the spiral runs.
  return area_.clamp(centre_ + g_ * Vec2(static_cast<double>(sx), static_cast<double>(sy)));
}

bool DdsaSpiral::circuit_outside(std::uint32_t c) const {
  const double west = centre_.x() - g_ * ring(c - 1);  // its N leg runs on the last W line
  const double north = centre_.y() + g_ * ring(c);
  const double east = centre_.x() + g_ * ring(c);
  const double south = centre_.y() - g_ * ring(c);
  return west < area_.min_x && north > area_.max_y && east > area_.max_x && south < area_.min_y;
}

void DdsaSpiral::set_leg() {
  const auto k = static_cast<std::size_t>(leg_index_ % 4);
  const auto c = static_cast<std::uint32_t>(leg_index_ / 4 + 1);
  leg_.circuit = c;
  leg_.direction = kDirections[k];
  leg_.steps = ddsa_leg_steps(leg_.direction, c, i_, r_);
  to_x_ = from_x_ + kDx[k] * leg_.steps;
  to_y_ = from_y_ + kDy[k] * leg_.steps;
  leg_.from = at(from_x_, from_y_);
  leg_.to = at(to_x_, to_y_);
  resume_along_ = 0;
}

void DdsaSpiral::advance() {
  if (exhausted_) return;
  for (;;) {
    ++leg_index_;
    from_x_ = to_x_;
    from_y_ = to_y_;
    const auto c = static_cast<std::uint32_t>(leg_index_ / 4 + 1);
    // A circuit after one that ran wholly on the boundary would only repeat it.
    if (leg_index_ % 4 == 0 && circuit_outside(c - 1)) {
      exhausted_ = true;
      return;
    }
    set_leg();
    if ((leg_.to - leg_.from).norm() > kEmptyLeg) return;
  }
}

void DdsaSpiral::restart() {
  leg_index_ = 0;
  from_x_ = from_y_ = 0;
  exhausted_ = false;
  ++passes_;
  set_leg();
  if ((leg_.to - leg_.from).norm() <= kEmptyLeg) advance();  // a centre on the boundary
}

void DdsaSpiral::mark(const Vec2& p) {
  const Vec2 d = leg_.to - leg_.from;
  const double len = d.norm();
  resume_along_ = len > 0 ? std::clamp((p - leg_.from).dot(d) / len, 0.0, len) : 0.0;
}

Vec2 DdsaSpiral::resume_point() const {
  const Vec2 d = leg_.to - leg_.from;
  const double len = d.norm();
  return len > 0 ? Vec2(leg_.from + (resume_along_ / len) * d) : leg_.from;
}

}  // namespace swarm::agent
