// Depot layouts (uniform grid, explicit, CPFA central nest) and robot start rings.
#include "world/layout.hpp"

#include <cmath>

namespace swarm::world {

std::vector<Vec2> uniform_positions(std::uint32_t count, const Rect& area) {
  std::vector<Vec2> out;
  if (count == 0) return out;
  const bool wide = area.width() >= area.height();
  // An exact factorisation with aspect at most 2 (8 -> 4 x 2); otherwise ceil(sqrt) columns
  // with the last row centred.
  std::uint32_t cols = 0, rows = 0;
  for (std::uint32_t r = static_cast<std::uint32_t>(std::sqrt(count)); r >= 1; --r) {
    if (count % r == 0 && count / r <= 2 * r) {
      rows = r;
      cols = count / r;
      break;
    }
  }
  if (cols == 0) {
    cols = static_cast<std::uint32_t>(std::ceil(std::sqrt(count)));
    rows = (count + cols - 1) / cols;
  }
  const double w = wide ? area.width() : area.height();
  const double h = wide ? area.height() : area.width();
  const double cw = w / cols, ch = h / rows;
  for (std::uint32_t r = 0; r < rows; ++r) {
    const std::uint32_t in_row = std::min(cols, count - r * cols);
    const double row_offset = (cols - in_row) * cw / 2;
    for (std::uint32_t c = 0; c < in_row; ++c) {
      const double u = -w / 2 + row_offset + (c + 0.5) * cw;
      const double v = -h / 2 + (r + 0.5) * ch;
      const double cx = (area.min_x + area.max_x) / 2, cy = (area.min_y + area.max_y) / 2;
      out.push_back(wide ? Vec2(cx + u, cy + v) : Vec2(cx + v, cy + u));
    }
  }
  return out;
}

bool central_nest(const Scenario& s) {
  return s.algorithm() == scenario::CPFA || s.algorithm() == scenario::DDSA;
}

bool moving_depots(const Scenario& s) {
  return s.algorithm() == scenario::MPFA_DYNAMIC || s.algorithm() == scenario::MPFA_GLOBAL_DYNAMIC ||
         s.algorithm() == scenario::MPFA_CENTRAL;
}

Layout make_layout(const Scenario& s) {
  Layout l;
  l.arena = Rect::centred(s.arena().width_m(), s.arena().height_m());
  l.forage_area = l.arena.inset(s.arena().forage_inset_m());
  const auto& d = s.depots();
  if (central_nest(s)) {
    // One central nest with the area of all the scenario's nests together.
    l.depots.push_back({Vec2(0, 0), d.radius_m() * std::sqrt(static_cast<double>(d.count()))});
  } else if (d.placement() == scenario::EXPLICIT) {
    for (const auto& p : d.positions()) l.depots.push_back({Vec2(p.x(), p.y()), d.radius_m()});
  } else {
    for (const Vec2& p : uniform_positions(d.count(), l.arena)) l.depots.push_back({p, d.radius_m()});
  }
  l.zones = static_cast<std::uint32_t>(l.depots.size());
  if (s.algorithm() == scenario::MPFA_CENTRAL)
    l.depots.push_back({Vec2(0, 0), d.central_radius_m(), DepotRole::kCentral});
  for (const auto& o : s.obstacles()) {
    const double cx = o.centre().x(), cy = o.centre().y();
    l.obstacles.push_back({cx - o.width_m() / 2, cy - o.height_m() / 2, cx + o.width_m() / 2,
                           cy + o.height_m() / 2});
  }

  // Robots start evenly shared among the depots, on rings around them, facing outwards; ring
  // spacing keeps them farther apart than the collision-avoidance distance.
  const double r_robot = s.robots().radius_m();
  const double spacing = std::max(2.5 * r_robot, s.robots().collision_sensing_radius_m() + 0.05);
  const std::uint32_t n = s.robots().count();
  const auto nd = l.zones;
  std::vector<std::uint32_t> placed(nd, 0);
  const Rect inside = l.arena.inset(r_robot + 0.01);
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t home = i % nd;
    std::uint32_t j = placed[home]++;
    double ring_r = l.depots[home].radius + r_robot + 0.05;
    std::uint32_t ring = 0;
    while (true) {
      const auto per_ring =
          std::max<std::uint32_t>(1, static_cast<std::uint32_t>(kTwoPi * ring_r / spacing));
      if (j < per_ring) {
        const double angle = kTwoPi * j / per_ring + 0.5 * ring;
        const Vec2 p = inside.clamp(l.depots[home].position + ring_r * unit(angle));
        l.robots.push_back({p, wrap_angle(angle), home});
        break;
      }
      j -= per_ring;
      ring_r += spacing;
      ++ring;
    }
  }
  return l;
}

}  // namespace swarm::world
