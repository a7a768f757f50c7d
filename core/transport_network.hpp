// The depots' delivery routes of ch. 6: the hierarchical branching network of MPFA_T and the
// explosion network of the MPFA (Fig. 6.1), with the depot counts of eqs. 6.1-6.2/Table 6.2.
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry.hpp"

namespace swarm::network {

// One collection zone. Indices: the root (central collection zone) is 0, then level by level.
// In the hierarchical network each level is in quadtree (Z) order, so the parent of zone i is
// (i - 1) / b as in the research code and the children of zone i are b*i + 1 .. b*i + b.
// In both networks the last N_r zones are the leaf zones, in region order (see region_centres).
struct Zone {
  std::uint32_t index = 0;
  std::int32_t parent = -1;  // -1 for the root (central zone)
  std::uint32_t level = 0;   // 0 = root/central; leaves are at L (hierarchical) or 1 (explosion)
  Vec2 position{0, 0};
  double capacity = 0;       // resources a depot of this zone carries; 0 at the root (no depots)
  std::uint32_t depots = 0;  // delivery depots that shuttle from this zone to its parent
  double route_m = 0;        // distance to the parent (hierarchical) or the centre (explosion)
};

struct NetworkSpec {
  std::uint32_t regions = 1;  // N_r leaf regions, a power of b: 1, 4, 16, 64, 256
  double arena_width_m = 1, arena_height_m = 1;  // arena centred on the origin
  std::uint32_t branching = 4;  // b: a perfect square m*m, each zone's cell split m x m
  bool scale_capacity = false;  // Set III: capacity base * (b*sqrt(b))^(levels above the leaves)
  double base_capacity = 4;     // C at the leaves
  std::uint32_t total_delivery_depots = 0;  // N_d; 0 = delivery_depots() derives it
};

// One row of Table 6.2 (Experimental Setup), values copied from the dissertation.
struct Table62Row {
  std::uint32_t set;               // 1, 2 or 3
  double delivery_velocity_mps;    // v_d; Set II prints only "proportional to A^(1/6)", see .cpp
  bool velocity_scales;            // Set II: v_d proportional to A^(1/6)
  double capacity;                 // C; in Set III the leaf capacity, scaled up level by level
  bool capacity_scales;            // Set III: "vary"
  double region_length_m;          // l
  std::uint32_t regions;           // N_r
  double arena_side_m;             // A = side x side
  std::uint32_t resources;         // T (density 1 per m^2)
  std::uint32_t searching_robots;  // N_s = 4 N_r
  std::uint32_t delivery_depots;   // N_d
  std::uint32_t total_robots;      // N_s + N_d
  std::uint32_t mpfa_zones;        // MPFA collection zones, the central one included
  std::uint32_t mpfa_t_zones;      // MPFA_T collection zones, the central one included
  std::uint32_t levels;            // L
};
const std::vector<Table62Row>& table_6_2();
// The spec of a row (branching 4, N_d from the row).
NetworkSpec network_spec(const Table62Row& row);
// The row whose N_r, square arena, capacity scaling and C = 4, b = 4 match spec; else nullptr.
const Table62Row* find_table_6_2_row(const NetworkSpec& spec);

// L = log_b N_r. Throws std::invalid_argument for a spec that cannot form a network.
std::uint32_t network_levels(const NetworkSpec& spec);
// Eq. 6.2: N_c = sum_{i=0}^{L-1} N_r / b^i, collection zones excluding the central one
// (= 4/3 (N_r - 1) for b = 4).
std::uint32_t collection_zones_eq_6_2(std::uint32_t regions, std::uint32_t branching = 4);
// Capacity of a depot leaving a zone at `level`: base, or scaled for Set III; 0 at the root
// (level 0), which sends no depots.
double zone_capacity(const NetworkSpec& spec, std::uint32_t level);
// N_d: total_delivery_depots if set; else the matching Table 6.2 row; else, with scaled
// capacity, b depots per non-central zone (b N_c, Set III's rule); else one depot per leaf zone
// and the zones above in proportion per eq. 6.1's N_d^i: N_r (m^L - 1)/(m - 1), m = sqrt b.
std::uint32_t delivery_depots(const NetworkSpec& spec);

// Centres of the N_r equal regions, in region order: region r's base-b digits, most significant
// first, pick the quadrant (x = digit % m, y = digit / m) at each level.
std::vector<Vec2> region_centres(const NetworkSpec& spec);
Rect region_rect(const NetworkSpec& spec, std::uint32_t region);
// The region containing p (points outside the arena go to the nearest region).
std::uint32_t region_of(const NetworkSpec& spec, const Vec2& p);
// Index in `network` (either kind, built for `regions` regions) of the leaf zone of `region`.
inline std::uint32_t leaf_zone_index(const std::vector<Zone>& network, std::uint32_t regions,
                                     std::uint32_t region) {
  return static_cast<std::uint32_t>(network.size()) - regions + region;
}

// Splits `total` into integers proportional to `weights`, each at least `minimum`: zones whose
// share falls below the minimum are pinned to it and the rest re-shared; the remainder after
// flooring goes one each to the largest fractional parts (ties: lower index). The sum is
// `total` unless total < minimum * weights.size(), when every entry is `minimum`.
std::vector<std::uint32_t> apportion(const std::vector<double>& weights, std::uint32_t total,
                                     std::uint32_t minimum = 1);

// MPFA_T (Fig. 6.1b): leaf zones at the region centres, each higher zone at the centre of its b
// children, the root at the arena centre. Depots of zone j are N_d shared in proportion to
// N_d^i of eq. 6.1: (regions below j) * route_m / capacity, at least 1 per non-root zone.
std::vector<Zone> hierarchical_network(const NetworkSpec& spec);

// MPFA (Fig. 6.1a): the root plus one leaf zone (level 1) per region centre, each routed
// straight to the centre; depots N_j = (d_j / D) N_d, at least 1 (ch. 6.7), by apportion().
// Capacity is base_capacity (scaling applies to levels, and this network has one).
// With one region the only zone is the root.
std::vector<Zone> explosion_network(const NetworkSpec& spec);

}  // namespace swarm::network
