// Resource placement: every distribution draws only from the placement stream it is given.
#include "world/placement.hpp"

#include <cmath>
#include <string>

namespace swarm::world {

Placer::Placer(const Rect& usable, double radius, const std::vector<DepotSite>& zones,
               const std::vector<Rect>& obstacles)
    : usable_(usable),
      radius_(radius),
      zones_(zones),
      obstacles_(obstacles),
      grid_(usable, 2 * radius) {}

bool Placer::free(const Vec2& p) const {
  if (!usable_.contains(p)) return false;
  for (const auto& z : zones_)
    if (distance_sq(p, z.position) < std::pow(z.resource_free_radius() + radius_, 2)) return false;
  // Clear of obstacles by two diameters, so that a robot can reach the resource.
  for (const auto& o : obstacles_)
    if (o.inset(-4 * radius_).contains(p)) return false;
  const double min_d2 = 4 * radius_ * radius_;
  bool ok = true;
  grid_.for_each_near(p, 2 * radius_, [&](std::uint32_t id) {
    if (distance_sq(placed_[id], p) < min_d2) ok = false;
  });
  return ok;
}

void Placer::add(const Vec2& p) {
  grid_.insert(static_cast<std::uint32_t>(placed_.size()), p);
  placed_.push_back(p);
}

bool Placer::random_point(Rng& rng, int attempts, Vec2& out) const {
  for (int i = 0; i < attempts; ++i) {
    const Vec2 p(rng.uniform(usable_.min_x, usable_.max_x),
                 rng.uniform(usable_.min_y, usable_.max_y));
    if (free(p)) {
      out = p;
      return true;
    }
  }
  return false;
}

Rect resource_area(const Scenario& s, const Layout& layout) {
  return layout.forage_area.inset(2 * s.resources().radius_m());
}

namespace {

constexpr int kAttempts = 5000;

std::vector<Vec2> grid_cells(const Vec2& corner, std::uint32_t size, std::uint32_t columns,
                             double spacing) {
  std::vector<Vec2> cells;
  for (std::uint32_t k = 0; k < size; ++k)
    cells.push_back(corner + Vec2((k % columns) * spacing, (k / columns) * spacing));
  return cells;
}

bool all_free(const Placer& placer, const std::vector<Vec2>& cells) {
  for (const auto& c : cells)
    if (!placer.free(c)) return false;
  return true;
}

void place_random(Placer& placer, std::uint32_t n, Rng& rng, std::vector<Vec2>& out,
                  const std::string& what) {
  for (std::uint32_t i = 0; i < n; ++i) {
    Vec2 p;
    if (!placer.random_point(rng, kAttempts, p))
      throw PlacementError("could not place " + what + " " + std::to_string(i + 1) + " of " +
                           std::to_string(n) + " after " + std::to_string(kAttempts) +
                           " tries: the forage area is too crowded");
    placer.add(p);
    out.push_back(p);
  }
}

void place_tiers(Placer& placer, const std::vector<ClusterTier>& tiers, double spacing, Rng& rng,
                 std::vector<Vec2>& out) {
  const Rect& u = placer.usable();
  for (std::size_t t = 0; t < tiers.size(); ++t) {
    const auto& tier = tiers[t];
    if (tier.size == 1) {
      place_random(placer, tier.count, rng, out, "single resource");
      continue;
    }
    const std::uint32_t rows = (tier.size + tier.columns - 1) / tier.columns;
    const double span_x = (tier.columns - 1) * spacing, span_y = (rows - 1) * spacing;
    for (std::uint32_t c = 0; c < tier.count; ++c) {
      bool placed = false;
      for (int a = 0; a < kAttempts && !placed; ++a) {
        const Vec2 corner(rng.uniform(u.min_x, u.max_x - span_x),
                          rng.uniform(u.min_y, u.max_y - span_y));
        auto cells = grid_cells(corner, tier.size, tier.columns, spacing);
        if (!all_free(placer, cells)) continue;
        for (const auto& p : cells) {
          placer.add(p);
          out.push_back(p);
        }
        placed = true;
      }
      if (!placed)
        throw PlacementError("could not place cluster " + std::to_string(c + 1) + " of " +
                             std::to_string(tier.count) + " (" + std::to_string(tier.size) +
                             " resources, tier " + std::to_string(t + 1) + ") after " +
                             std::to_string(kAttempts) + " tries: the forage area is too crowded");
    }
  }
}

void place_fixed(Placer& placer, const std::vector<Vec2>& cells, std::vector<Vec2>& out,
                 const std::string& what) {
  for (const auto& p : cells) {
    if (!placer.free(p))
      throw PlacementError(what + ": a resource at (" + std::to_string(p.x()) + ", " +
                           std::to_string(p.y()) +
                           ") falls outside the forage area, on a zone or on another resource");
    placer.add(p);
    out.push_back(p);
  }
}

}  // namespace

std::vector<Vec2> place_resources(const Scenario& s, const Layout& layout, Rng& rng) {
  const auto& r = s.resources();
  Placer placer(resource_area(s, layout), r.radius_m(), layout.depots, layout.obstacles);
  std::vector<Vec2> out;
  out.reserve(r.count());
  const double spacing = r.grid_spacing_m();
  switch (r.distribution()) {
    case scenario::RANDOM:
      place_random(placer, r.count(), rng, out, "resource");
      break;
    case scenario::PARTIALLY_CLUSTERED:
    case scenario::CLUSTERED: {
      const auto tiers = effective_clusters(s);
      if (tiers.empty()) throw PlacementError("resources.clusters: no tiers for this count");
      place_tiers(placer, tiers, spacing, rng, out);
      break;
    }
    case scenario::CORNERS: {
      const auto tiers = effective_clusters(s);
      if (tiers.size() != 1 || tiers[0].count != 4)
        throw PlacementError("resources.clusters: corners needs exactly one tier of 4 clusters");
      const auto& t = tiers[0];
      const std::uint32_t rows = (t.size + t.columns - 1) / t.columns;
      const Vec2 half_span((t.columns - 1) * spacing / 2, (rows - 1) * spacing / 2);
      const double cx = layout.arena.max_x - r.corner_inset_m();
      const double cy = layout.arena.max_y - r.corner_inset_m();
      const Vec2 centres[4] = {{cx, cy}, {-cx, cy}, {-cx, -cy}, {cx, -cy}};
      for (const auto& c : centres)
        place_fixed(placer, grid_cells(c - half_span, t.size, t.columns, spacing), out,
                    "resources.corner_inset_m");
      break;
    }
    case scenario::EDGES: {
      // A line parallel to each wall, edge_inset_m from it, centred on the wall's midpoint.
      const std::uint32_t n = r.count();
      const double ex = layout.arena.max_x - r.edge_inset_m();
      const double ey = layout.arena.max_y - r.edge_inset_m();
      for (int wall = 0; wall < 4; ++wall) {
        const std::uint32_t k = n / 4 + (static_cast<std::uint32_t>(wall) < n % 4 ? 1 : 0);
        const double half = (k - 1) * spacing / 2;
        std::vector<Vec2> cells;
        for (std::uint32_t i = 0; i < k; ++i) {
          const double along = -half + i * spacing;
          switch (wall) {
            case 0:
              cells.emplace_back(along, ey);
              break;
            case 1:
              cells.emplace_back(-ex, along);
              break;
            case 2:
              cells.emplace_back(-along, -ey);
              break;
            default:
              cells.emplace_back(ex, -along);
              break;
          }
        }
        place_fixed(placer, cells, out, "resources.edge_inset_m");
      }
      break;
    }
    default:
      throw PlacementError("resources.distribution: not set");
  }
  return out;
}

}  // namespace swarm::world
