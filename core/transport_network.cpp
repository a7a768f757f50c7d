// Builds the explosion (MPFA) and hierarchical (MPFA_T) transport networks of ch. 6.
#include "core/transport_network.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swarm::network {
namespace {

// m with m * m == b: the side of the grid each zone's cell is split into.
std::uint32_t grid_factor(std::uint32_t branching) {
  const auto m = static_cast<std::uint32_t>(std::lround(std::sqrt(static_cast<double>(branching))));
  if (m < 2 || m * m != branching)
    throw std::invalid_argument("branching factor must be a perfect square >= 4");
  return m;
}

std::uint64_t ipow(std::uint64_t base, std::uint32_t exponent) {
  std::uint64_t r = 1;
  for (std::uint32_t i = 0; i < exponent; ++i) r *= base;
  return r;
}

// Levels of a tree with `regions` leaves; throws unless regions is a power of b.
std::uint32_t levels_for(std::uint32_t regions, std::uint32_t branching) {
  grid_factor(branching);
  if (regions == 0) throw std::invalid_argument("regions must be at least 1");
  std::uint32_t levels = 0;
  std::uint64_t p = 1;
  while (p < regions) {
    p *= branching;
    ++levels;
  }
  if (p != regions) throw std::invalid_argument("regions must be a power of the branching factor");
  return levels;
}

// Grid cell (column, row) of the j-th zone of `level`: j's base-b digits, most significant
// first, each choose one of the m x m sub-cells (x = digit % m, y = digit / m).
std::pair<std::uint64_t, std::uint64_t> cell_of(std::uint64_t j, std::uint32_t level,
                                                std::uint32_t b, std::uint32_t m) {
  std::uint64_t cx = 0, cy = 0;
  for (std::uint32_t k = level; k-- > 0;) {
    const std::uint64_t digit = (j / ipow(b, k)) % b;
    cx = cx * m + digit % m;
    cy = cy * m + digit / m;
  }
  return {cx, cy};
}

Rect cell_rect(const NetworkSpec& spec, std::uint64_t cx, std::uint64_t cy, std::uint64_t side) {
  const double w = spec.arena_width_m / static_cast<double>(side);
  const double h = spec.arena_height_m / static_cast<double>(side);
  const double x0 = -spec.arena_width_m / 2 + static_cast<double>(cx) * w;
  const double y0 = -spec.arena_height_m / 2 + static_cast<double>(cy) * h;
  return {x0, y0, x0 + w, y0 + h};
}

Vec2 cell_centre(const NetworkSpec& spec, std::uint64_t cx, std::uint64_t cy, std::uint64_t side) {
  // Computed from the index, not as a mean of children, so equal cells get equal rounding.
  const double w = spec.arena_width_m / static_cast<double>(side);
  const double h = spec.arena_height_m / static_cast<double>(side);
  return {-spec.arena_width_m / 2 + (static_cast<double>(cx) + 0.5) * w,
          -spec.arena_height_m / 2 + (static_cast<double>(cy) + 0.5) * h};
}

// zones[0] is the root (no depots); the weights are those of zones 1..n-1.
void apportion_depots(std::vector<Zone>& zones, const std::vector<double>& w, std::uint32_t total) {
  const std::vector<std::uint32_t> n = apportion(w, total, 1);
  for (std::size_t i = 0; i < n.size(); ++i) zones[i + 1].depots = n[i];
}

}  // namespace

const std::vector<Table62Row>& table_6_2() {
  // Table 6.2 verbatim, except Set II's v_d: the table prints "proportional to A^(1/6)"; the
  // constant is taken so that v_d = 0.16 m/s at A = 1 m^2 (Set I's speed), i.e. 0.16 * l.
  static const std::vector<Table62Row> rows = {
      // set v_d   scales C  scales l  N_r  side  T     N_s   N_d   total MPFA MPFA_T L
      {1, 0.16, false, 4, false, 1, 1, 1, 1, 4, 0, 4, 1, 1, 0},
      {1, 0.16, false, 4, false, 2, 4, 4, 16, 16, 4, 20, 5, 5, 1},
      {1, 0.16, false, 4, false, 4, 16, 16, 256, 64, 48, 112, 17, 21, 2},
      {1, 0.16, false, 4, false, 8, 64, 64, 4096, 256, 896, 1152, 65, 85, 3},
      {2, 0.16, true, 4, false, 1, 1, 1, 1, 4, 0, 4, 1, 1, 0},
      {2, 0.32, true, 4, false, 2, 16, 8, 64, 64, 48, 112, 17, 21, 2},
      {2, 0.64, true, 4, false, 4, 256, 64, 4096, 1024, 3840, 4864, 257, 341, 4},
      {3, 0.16, false, 4, true, 5, 4, 10, 100, 16, 16, 32, 5, 5, 1},
      {3, 0.16, false, 4, true, 5, 16, 20, 400, 64, 80, 144, 17, 21, 2},
      {3, 0.16, false, 4, true, 5, 64, 40, 1600, 256, 336, 592, 65, 85, 3},
      {3, 0.16, false, 4, true, 5, 256, 80, 6400, 1024, 1360, 2384, 257, 341, 4},
  };
  return rows;
}

NetworkSpec network_spec(const Table62Row& row) {
  NetworkSpec s;
  s.regions = row.regions;
  s.arena_width_m = s.arena_height_m = row.arena_side_m;
  s.branching = 4;
  s.scale_capacity = row.capacity_scales;
  s.base_capacity = row.capacity;
  s.total_delivery_depots = row.delivery_depots;
  return s;
}

const Table62Row* find_table_6_2_row(const NetworkSpec& spec) {
  if (spec.branching != 4 || spec.base_capacity != 4) return nullptr;
  for (const Table62Row& row : table_6_2()) {
    if (row.regions == spec.regions && row.capacity_scales == spec.scale_capacity &&
        std::abs(row.arena_side_m - spec.arena_width_m) < 1e-9 &&
        std::abs(row.arena_side_m - spec.arena_height_m) < 1e-9)
      return &row;  // the first match: Sets I and II share the 1 x 1 row, both N_d = 0
  }
  return nullptr;
}

std::uint32_t network_levels(const NetworkSpec& spec) {
  if (!(spec.arena_width_m > 0) || !(spec.arena_height_m > 0))
    throw std::invalid_argument("arena width and height must be positive");
  if (!(spec.base_capacity > 0)) throw std::invalid_argument("base capacity must be positive");
  return levels_for(spec.regions, spec.branching);
}

std::uint32_t collection_zones_eq_6_2(std::uint32_t regions, std::uint32_t branching) {
  const std::uint32_t levels = levels_for(regions, branching);
  std::uint64_t n = 0;
  for (std::uint32_t i = 0; i < levels; ++i) n += regions / ipow(branching, i);
  return static_cast<std::uint32_t>(n);
}

double zone_capacity(const NetworkSpec& spec, std::uint32_t level) {
  const std::uint32_t levels = network_levels(spec);
  if (level > levels) throw std::invalid_argument("level beyond the leaves");
  if (level == 0) return 0;  // the central zone sends no depots anywhere
  if (!spec.scale_capacity) return spec.base_capacity;
  // Ch. 6.6.4: C grows by a*b per level towards the centre, a = sqrt(b) the route growth, so
  // every zone needs the same number of depots (4, 32, 256, 2048 for b = 4).
  const std::uint64_t factor =
      static_cast<std::uint64_t>(spec.branching) * grid_factor(spec.branching);
  return spec.base_capacity * static_cast<double>(ipow(factor, levels - level));
}

std::uint32_t delivery_depots(const NetworkSpec& spec) {
  if (spec.total_delivery_depots > 0) return spec.total_delivery_depots;
  const std::uint32_t levels = network_levels(spec);
  if (levels == 0) return 0;  // one region: the collection zone is the central one
  if (const Table62Row* row = find_table_6_2_row(spec)) return row->delivery_depots;
  if (spec.scale_capacity)
    return spec.branching * collection_zones_eq_6_2(spec.regions, spec.branching);
  // Eq. 6.1's N_d^i is proportional to b^L d_i and d_i doubles (x m) per level up, so with one
  // depot per leaf zone: sum_{k<L} N_r m^k.
  const std::uint32_t m = grid_factor(spec.branching);
  std::uint64_t n = 0;
  for (std::uint32_t k = 0; k < levels; ++k) n += spec.regions * ipow(m, k);
  return static_cast<std::uint32_t>(n);
}

std::vector<Vec2> region_centres(const NetworkSpec& spec) {
  const std::uint32_t levels = network_levels(spec);
  const std::uint32_t b = spec.branching, m = grid_factor(b);
  const std::uint64_t side = ipow(m, levels);
  std::vector<Vec2> out;
  out.reserve(spec.regions);
  for (std::uint32_t r = 0; r < spec.regions; ++r) {
    const auto [cx, cy] = cell_of(r, levels, b, m);
    out.push_back(cell_centre(spec, cx, cy, side));
  }
  return out;
}

Rect region_rect(const NetworkSpec& spec, std::uint32_t region) {
  const std::uint32_t levels = network_levels(spec);
  if (region >= spec.regions) throw std::invalid_argument("no such region");
  const std::uint32_t m = grid_factor(spec.branching);
  const auto [cx, cy] = cell_of(region, levels, spec.branching, m);
  return cell_rect(spec, cx, cy, ipow(m, levels));
}

std::uint32_t region_of(const NetworkSpec& spec, const Vec2& p) {
  const std::uint32_t levels = network_levels(spec);
  const std::uint32_t b = spec.branching, m = grid_factor(b);
  const auto side = static_cast<std::int64_t>(ipow(m, levels));
  auto cell = [side](double v, double extent) {
    const auto c = static_cast<std::int64_t>(
        std::floor((v + extent / 2) / extent * static_cast<double>(side)));
    return static_cast<std::uint64_t>(std::clamp<std::int64_t>(c, 0, side - 1));
  };
  const std::uint64_t cx = cell(p.x(), spec.arena_width_m), cy = cell(p.y(), spec.arena_height_m);
  // Interleave the base-m digits of column and row back into the region's base-b digits.
  std::uint64_t r = 0;
  for (std::uint32_t k = levels; k-- > 0;) {
    const std::uint64_t mk = ipow(m, k);
    r = r * b + ((cy / mk) % m) * m + (cx / mk) % m;
  }
  return static_cast<std::uint32_t>(r);
}

std::vector<std::uint32_t> apportion(const std::vector<double>& weights, std::uint32_t total,
                                     std::uint32_t minimum) {
  const std::size_t n = weights.size();
  std::vector<std::uint32_t> out(n, minimum);
  for (double w : weights)
    if (!(w >= 0) || !std::isfinite(w))
      throw std::invalid_argument("weights must be finite and >= 0");
  if (n == 0 || static_cast<std::uint64_t>(total) <= static_cast<std::uint64_t>(minimum) * n)
    return out;

  std::vector<bool> pinned(n, false);
  std::vector<double> quota(n, 0);
  std::uint64_t remaining = total;
  for (;;) {
    std::size_t free_count = 0;
    double weight_sum = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (!pinned[i]) ++free_count, weight_sum += weights[i];
    bool pinned_more = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (pinned[i]) continue;
      // All-zero weights share equally: there is nothing else to go by.
      const double share =
          weight_sum > 0 ? weights[i] / weight_sum : 1.0 / static_cast<double>(free_count);
      quota[i] = static_cast<double>(remaining) * share;
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!pinned[i] && quota[i] < minimum) {
        pinned[i] = true;
        pinned_more = true;
        remaining -= minimum;
      }
    }
    // Terminates: each round pins one more, and remaining > minimum * free_count keeps one free.
    if (!pinned_more) break;
  }

  std::vector<std::size_t> free_zones;
  std::uint64_t floors = 0;
  std::vector<std::int64_t> fraction(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (pinned[i]) continue;
    double q = quota[i];
    // Snap rounding noise (e.g. 1.9999999999 for an exact 2) so symmetric zones tie exactly.
    const double nearest = std::round(q);
    if (std::abs(q - nearest) < 1e-9 * std::max(1.0, q)) q = nearest;
    const double f = std::floor(q);
    out[i] = static_cast<std::uint32_t>(f);
    floors += out[i];
    fraction[i] = std::llround((q - f) * 1e9);
    free_zones.push_back(i);
  }
  std::stable_sort(free_zones.begin(), free_zones.end(),
                   [&](std::size_t a, std::size_t b) { return fraction[a] > fraction[b]; });
  const std::uint64_t leftover = remaining > floors ? remaining - floors : 0;
  for (std::uint64_t k = 0; k < leftover && k < free_zones.size(); ++k) ++out[free_zones[k]];
  return out;
}

std::vector<Zone> hierarchical_network(const NetworkSpec& spec) {
  const std::uint32_t levels = network_levels(spec);
  const std::uint32_t b = spec.branching, m = grid_factor(b);
  std::vector<Zone> zones;
  zones.reserve((ipow(b, levels + 1) - 1) / (b - 1));
  for (std::uint32_t level = 0; level <= levels; ++level) {
    const std::uint64_t count = ipow(b, level), side = ipow(m, level);
    const double capacity = zone_capacity(spec, level);
    for (std::uint64_t j = 0; j < count; ++j) {
      Zone z;
      z.index = static_cast<std::uint32_t>(zones.size());
      z.parent = level == 0 ? -1 : static_cast<std::int32_t>((z.index - 1) / b);
      z.level = level;
      const auto [cx, cy] = cell_of(j, level, b, m);
      z.position = cell_centre(spec, cx, cy, side);
      z.capacity = capacity;
      if (z.parent >= 0) z.route_m = (z.position - zones[z.parent].position).norm();
      zones.push_back(z);
    }
  }
  // N_d^i of eq. 6.1 per zone: resources arriving (regions below) * round trip / capacity.
  std::vector<double> weights;
  for (std::size_t i = 1; i < zones.size(); ++i) {
    const double regions_below = static_cast<double>(ipow(b, levels - zones[i].level));
    weights.push_back(regions_below * zones[i].route_m / zones[i].capacity);
  }
  apportion_depots(zones, weights, delivery_depots(spec));
  return zones;
}

std::vector<Zone> explosion_network(const NetworkSpec& spec) {
  const std::uint32_t levels = network_levels(spec);
  std::vector<Zone> zones(1);  // the root: index 0, parent -1, level 0, at the arena centre
  if (levels == 0) return zones;
  const std::vector<Vec2> centres = region_centres(spec);
  std::vector<double> weights;
  for (const Vec2& c : centres) {
    Zone z;
    z.index = static_cast<std::uint32_t>(zones.size());
    z.parent = 0;
    z.level = 1;
    z.position = c;
    z.capacity = spec.base_capacity;
    z.route_m = (c - zones[0].position).norm();
    weights.push_back(z.route_m);  // N_j = (d_j / D) N_d
    zones.push_back(z);
  }
  apportion_depots(zones, weights, delivery_depots(spec));
  return zones;
}

}  // namespace swarm::network
