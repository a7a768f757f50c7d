// Depot layouts (uniform grid, explicit, CPFA central nest) and robot start rings.
#include "core/layout.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/rng.hpp"
#include "core/spatial_grid.hpp"
#include "core/transport_network.hpp"

namespace swarm {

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
  return s.algorithm() == scenario::MPFA_DYNAMIC ||
         s.algorithm() == scenario::MPFA_GLOBAL_DYNAMIC || s.algorithm() == scenario::MPFA_CENTRAL;
}

namespace {

// Traffic rules (ch. 6): a route's delivery depots start evenly spread along its return lane,
// queued for their source zone (the lanes and docks of depot/transport_depot.hpp). What the lane
// cannot hold at a following distance apart starts evenly on the outbound lane, empty.
Vec2 lane_slot(const Scenario& s, const DepotSite& source, const DepotSite& destination,
               std::uint32_t k, std::uint32_t n) {
  const Vec2 route = destination.position - source.position;
  const double d = route.norm();
  if (d < 1e-9) return source.position;
  const Vec2 u = route / d, right(u.y(), -u.x());
  const double dock = transport_dock_distance(s, source.radius),
               lane = s.transport().lane_offset_m();
  const double length = std::max(d - dock - transport_dock_distance(s, destination.radius), 0.0);
  const double apart = std::max(2.5 * s.transport().depot_radius_m(),
                                s.robots().collision_sensing_radius_m() + 0.05);
  const auto room = std::max<std::uint32_t>(1, static_cast<std::uint32_t>(length / apart));
  const std::uint32_t back = std::min(n, room);
  if (k < back) return source.position + dock * u - lane * right + (k + 0.5) * length / back * u;
  return source.position + dock * u + lane * right + (k - back + 0.5) * length / (n - back) * u;
}

// Bodies on rings around a centre, `spacing` apart, starting just outside `inner`.
Vec2 ring_slot(const Vec2& centre, double inner, double spacing, std::uint32_t j, double& angle) {
  double ring_r = inner;
  std::uint32_t ring = 0;
  while (true) {
    const auto per_ring =
        std::max<std::uint32_t>(1, static_cast<std::uint32_t>(kTwoPi * ring_r / spacing));
    if (j < per_ring) {
      angle = kTwoPi * j / per_ring + 0.5 * ring;
      return centre + ring_r * unit(angle);
    }
    j -= per_ring;
    ring_r += spacing;
    ++ring;
  }
}

// ch. 6: zones of the network, then their delivery depots; robots bound to regions.
void transport_layout(const Scenario& s, Layout& l) {
  const auto& t = s.transport();
  network::NetworkSpec spec;
  spec.regions = t.regions();
  spec.arena_width_m = s.arena().width_m();
  spec.arena_height_m = s.arena().height_m();
  spec.scale_capacity = t.scale_capacity();
  spec.base_capacity = t.base_capacity();
  spec.total_delivery_depots = t.delivery_depots();
  const auto net = s.algorithm() == scenario::MPFA_T ? network::hierarchical_network(spec)
                                                     : network::explosion_network(spec);
  l.transport = true;
  const auto leaves = static_cast<std::uint32_t>(net.size()) - spec.regions;
  const std::uint32_t levels = network::network_levels(spec);
  for (const auto& z : net) {
    DepotSite d;
    d.position = z.position;
    const bool leaf = z.index >= leaves;
    // The ch. 6 code's zones grow towards the centre (transport.zone_radius_by_level).
    const double above_leaves = leaf ? 0.0 : static_cast<double>(levels - z.level);
    d.radius =
        s.depots().radius_m() * (t.zone_radius_by_level() ? std::sqrt(1 + above_leaves) : 1.0);
    d.role = leaf ? DepotRole::kZone : (z.parent < 0 ? DepotRole::kCentral : DepotRole::kHub);
    d.final = z.parent < 0;
    l.depots.push_back(d);
  }
  l.zones = spec.regions;
  // Robots take the first ring slots around their zone, the zone's depots the next ones.
  const double r_depot = t.depot_radius_m();
  const double r_robot = s.robots().radius_m();
  const double spacing =
      std::max({2.5 * r_depot, 2.5 * r_robot, s.robots().collision_sensing_radius_m() + 0.05});
  // Just outside a zone's rim.
  const auto inner = [&](const DepotSite& zone) {
    return zone.radius + std::max(r_depot, r_robot) + 0.05;
  };
  const std::uint32_t per_region = (s.robots().count() + spec.regions - 1) / spec.regions;
  for (const auto& z : net) {
    if (z.parent < 0) continue;
    for (std::uint32_t k = 0; k < z.depots; ++k) {
      DepotSite d;
      double angle = 0;
      d.position = l.forage_area.clamp(
          t.traffic_rules() ? lane_slot(s, l.depots[z.index],
                                        l.depots[static_cast<std::size_t>(z.parent)], k, z.depots)
                            : ring_slot(z.position, inner(l.depots[z.index]), spacing,
                                        (z.index >= leaves ? per_region : 0) + k, angle));
      d.radius = r_depot;
      d.role = DepotRole::kDelivery;
      d.final = false;
      d.source = static_cast<std::int32_t>(z.index);
      d.destination = z.parent;
      d.capacity = z.capacity;
      d.speed = t.depot_speed_mps();
      d.solid = !t.ideal();
      l.depots.push_back(d);
    }
  }
  const auto regions = network::region_centres(spec);
  std::vector<std::uint32_t> placed(spec.regions, 0);
  for (std::uint32_t i = 0; i < s.robots().count(); ++i) {
    const std::uint32_t region = i % spec.regions;
    const std::uint32_t home = network::leaf_zone_index(net, spec.regions, region);
    RobotStart r;
    double angle = 0;
    r.position = l.arena.inset(r_robot + 0.01)
                     .clamp(ring_slot(l.depots[home].position, inner(l.depots[home]), spacing,
                                      placed[region]++, angle));
    r.heading = wrap_angle(angle);
    r.home_depot = home;
    r.region_bound = true;
    r.region = network::region_rect(spec, region);
    l.robots.push_back(r);
  }
}

// The ch. 5 code's <distribute>: robots evenly shared among the zones, each uniform in a square
// around its zone at a uniform heading, redrawn where it would overlap a body (ARGoS's
// max_trials, 100).
// Start rings hold any number of robots, but the arena does not: rings clamped to the walls or
// grown into a neighbouring zone's put robots on top of each other, which the physics would then
// scatter in the first tick. Refused, naming the first two robots that would overlap.
void check_rings_fit(const Scenario& s, const Layout& l) {
  const double d = 2 * s.robots().radius_m();
  CellGrid grid(l.arena, d);
  for (std::uint32_t i = 0; i < l.robots.size(); ++i) {
    const Vec2& p = l.robots[i].position;
    std::optional<std::uint32_t> on;
    grid.for_each_near(p, d, [&](std::uint32_t k) {
      if (!on && distance_sq(p, l.robots[k].position) < d * d * (1 - 1e-9)) on = k;
    });
    if (on)
      throw PlacementError("robots.count: " + std::to_string(l.robots.size()) +
                           " robots do not fit on the start rings around their zones in this " +
                           "arena: robot " + std::to_string(i) + " would start on robot " +
                           std::to_string(*on) +
                           "; fewer robots, a larger arena, or robots.start_square_m");
    grid.insert(i, p);
  }
}

void square_starts(const Scenario& s, Layout& l) {
  const double r = s.robots().radius_m();
  const bool one_nest = central_nest(s) && s.robots().central_start_square_m() > 0;
  const double side = one_nest ? s.robots().central_start_square_m() : s.robots().start_square_m();
  const Rect inside = l.arena.inset(r + 0.01);
  Rng rng(s.seed(), Stream::kStart, 0);
  const auto clear = [&](const Vec2& p) {
    for (const auto& o : l.robots)
      if (distance_sq(o.position, p) < 4 * r * r) return false;
    for (const auto& z : l.depots)
      if (z.marker > 0 && distance_sq(z.position, p) < std::pow(z.marker + r, 2)) return false;
    for (const auto& b : l.obstacles)
      if (p.x() > b.min_x - r && p.x() < b.max_x + r && p.y() > b.min_y - r && p.y() < b.max_y + r)
        return false;
    return inside.contains(p);
  };
  for (std::uint32_t i = 0; i < s.robots().count(); ++i) {
    RobotStart start;
    start.home_depot = i % l.zones;
    const Vec2 c = l.depots[start.home_depot].position;
    int trial = 0;
    do {
      if (++trial > 100)
        throw PlacementError(
            std::string(one_nest ? "robots.central_start_square_m" : "robots.start_square_m") +
            ": no room for robot " + std::to_string(i) + " of " +
            std::to_string(s.robots().count()) + " in a square of " + std::to_string(side) +
            " m around its zone after 100 draws; make the square larger");
      start.position = c + Vec2(rng.uniform(-side / 2, side / 2), rng.uniform(-side / 2, side / 2));
    } while (!clear(start.position));
    start.heading = rng.uniform(-kPi, kPi);
    l.robots.push_back(start);
  }
}

}  // namespace

Layout make_layout(const Scenario& s) {
  Layout l;
  l.arena = Rect::centred(s.arena().width_m(), s.arena().height_m());
  l.forage_area = l.arena.inset(s.arena().forage_inset_m());
  const auto& d = s.depots();
  for (const auto& o : s.obstacles()) {
    const double cx = o.centre().x(), cy = o.centre().y();
    l.obstacles.push_back(
        {cx - o.width_m() / 2, cy - o.height_m() / 2, cx + o.width_m() / 2, cy + o.height_m() / 2});
  }
  if (s.algorithm() == scenario::MPFA_EXPLOSION || s.algorithm() == scenario::MPFA_T) {
    transport_layout(s, l);
    check_rings_fit(s, l);
    return l;
  }
  if (central_nest(s)) {
    // One central nest: with the area of all the scenario's nests together (ch. 3.5.2), or as
    // the ch. 5 code had it, of one zone's size.
    const double scale =
        d.cpfa_nest() == scenario::ONE_ZONE ? 1.0 : std::sqrt(static_cast<double>(d.count()));
    l.depots.push_back({Vec2(0, 0), d.radius_m() * scale});
  } else if (d.placement() == scenario::EXPLICIT) {
    for (const auto& p : d.positions()) l.depots.push_back({Vec2(p.x(), p.y()), d.radius_m()});
  } else {
    for (const Vec2& p : uniform_positions(d.count(), l.arena))
      l.depots.push_back({p, d.radius_m()});
  }
  l.zones = static_cast<std::uint32_t>(l.depots.size());
  // Markers stand only at zones that never move (the moving depots of ch. 5 are bare floor).
  for (auto& z : l.depots) {
    if (!moving_depots(s) && s.algorithm() != scenario::MPFA_GLOBAL_STATIC)
      z.marker = d.marker_radius_m();
    z.clear = d.clear_radius_m();
  }
  if (s.algorithm() == scenario::MPFA_CENTRAL) {
    DepotSite c;
    c.position = Vec2(0, 0);
    c.radius = d.central_radius_m();
    c.role = DepotRole::kCentral;
    c.final = false;  // ch. 5.7.5 counts collection at the zones; the centre's count is reported
    l.depots.push_back(c);
  }

  if (s.robots().start_square_m() > 0) {
    square_starts(s, l);
    return l;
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
    double angle = 0;
    RobotStart r;
    r.position =
        inside.clamp(ring_slot(l.depots[home].position, l.depots[home].radius + r_robot + 0.05,
                               spacing, placed[home]++, angle));
    r.heading = wrap_angle(angle);
    r.home_depot = home;
    l.robots.push_back(r);
  }
  check_rings_fit(s, l);
  return l;
}

}  // namespace swarm
