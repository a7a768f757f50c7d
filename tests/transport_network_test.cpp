// depot/transport_network: the MPFA_T hierarchy, the MPFA explosion network and Table 6.2.
#include "core/transport_network.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <stdexcept>
#include <vector>

namespace swarm::network {
namespace {

const double kSqrt2 = std::sqrt(2.0);

const Table62Row& row(std::uint32_t set, std::uint32_t regions) {
  for (const Table62Row& r : table_6_2())
    if (r.set == set && r.regions == regions) return r;
  throw std::logic_error("no such row");
}

// The spec as a caller writes it, N_d left for delivery_depots() to derive.
NetworkSpec derived_spec(const Table62Row& r) {
  NetworkSpec s = network_spec(r);
  s.total_delivery_depots = 0;
  return s;
}

std::uint32_t depot_sum(const std::vector<Zone>& zones) {
  std::uint32_t n = 0;
  for (const Zone& z : zones) n += z.depots;
  return n;
}

void expect_at(const Zone& z, double x, double y) {
  EXPECT_NEAR(z.position.x(), x, 1e-12) << "zone " << z.index;
  EXPECT_NEAR(z.position.y(), y, 1e-12) << "zone " << z.index;
}

TEST(Table62, RowsAreConsistentWithTheText) {
  ASSERT_EQ(table_6_2().size(), 11u);
  for (const Table62Row& r : table_6_2()) {
    SCOPED_TRACE("set " + std::to_string(r.set) + " N_r " + std::to_string(r.regions));
    EXPECT_EQ(r.searching_robots, 4 * r.regions);  // N_s = 4 N_r
    EXPECT_EQ(r.total_robots, r.searching_robots + r.delivery_depots);
    EXPECT_EQ(r.resources, static_cast<std::uint32_t>(r.arena_side_m * r.arena_side_m));  // 1/m^2
    EXPECT_DOUBLE_EQ(r.region_length_m * r.region_length_m * r.regions,
                     r.arena_side_m * r.arena_side_m);
    EXPECT_EQ(r.mpfa_zones, r.regions == 1 ? 1u : r.regions + 1);
    // The table's MPFA_T column counts the central zone, eq. 6.2's N_c does not.
    EXPECT_EQ(r.mpfa_t_zones, collection_zones_eq_6_2(r.regions) + 1);
    EXPECT_EQ(r.levels, network_levels(network_spec(r)));
    if (r.set == 3) {
      EXPECT_EQ(r.delivery_depots, 4 * collection_zones_eq_6_2(r.regions));  // 4 N_c
    }
    if (r.set == 2) {  // v_d = 0.16 A^(1/6)
      EXPECT_NEAR(r.delivery_velocity_mps,
                  0.16 * std::pow(r.arena_side_m * r.arena_side_m, 1.0 / 6), 1e-12);
    }
  }
}

TEST(Table62, Eq62CollectionZones) {
  EXPECT_EQ(collection_zones_eq_6_2(1), 0u);
  EXPECT_EQ(collection_zones_eq_6_2(4), 4u);
  EXPECT_EQ(collection_zones_eq_6_2(16), 20u);
  EXPECT_EQ(collection_zones_eq_6_2(64), 84u);
  EXPECT_EQ(collection_zones_eq_6_2(256), 340u);  // 4/3 (256 - 1)
}

TEST(Table62, DerivedDepotCountsMatchEveryRow) {
  for (const Table62Row& r : table_6_2()) {
    SCOPED_TRACE("set " + std::to_string(r.set) + " N_r " + std::to_string(r.regions));
    const NetworkSpec s = derived_spec(r);
    EXPECT_EQ(delivery_depots(s), r.delivery_depots);
    const auto h = hierarchical_network(s);
    EXPECT_EQ(h.size(), r.mpfa_t_zones);
    EXPECT_EQ(depot_sum(h), r.delivery_depots);
    const auto e = explosion_network(s);
    EXPECT_EQ(e.size(), r.mpfa_zones);
    EXPECT_EQ(depot_sum(e), r.delivery_depots);  // the same N_d for MPFA and MPFA_T
    for (std::size_t i = 1; i < e.size(); ++i) EXPECT_GE(e[i].depots, 1u);
    for (std::size_t i = 1; i < h.size(); ++i) EXPECT_GE(h[i].depots, 1u);
    EXPECT_EQ(h[0].depots, 0u);
    EXPECT_EQ(e[0].depots, 0u);
  }
}

TEST(Table62, FallbackDepotCountsOffTheTable) {
  NetworkSpec s;
  s.regions = 16;
  s.arena_width_m = s.arena_height_m = 32;
  EXPECT_EQ(delivery_depots(s), 48u);  // one per leaf: N_r (sqrt N_r - 1)
  s.scale_capacity = true;
  EXPECT_EQ(delivery_depots(s), 80u);  // 4 N_c
  s.total_delivery_depots = 7;
  EXPECT_EQ(delivery_depots(s), 7u);  // given wins
  s.regions = 1;
  s.total_delivery_depots = 0;
  EXPECT_EQ(delivery_depots(s), 0u);
}

TEST(Hierarchical, SixteenRegionsSetI) {
  const auto z = hierarchical_network(derived_spec(row(1, 16)));  // 16 x 16 m, l = 4
  ASSERT_EQ(z.size(), 21u);
  const std::vector<int> parent = {-1, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4};
  const std::vector<unsigned> level = {0, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2,
                                       2, 2, 2, 2, 2, 2, 2, 2, 2, 2};
  for (std::size_t i = 0; i < z.size(); ++i) {
    EXPECT_EQ(z[i].index, i);
    EXPECT_EQ(z[i].parent, parent[i]) << i;
    EXPECT_EQ(z[i].level, level[i]) << i;
    EXPECT_DOUBLE_EQ(z[i].capacity, i == 0 ? 0.0 : 4.0) << i;
    // Hubs carry 4 leaves' resources twice as far: 8 depots each, 16 * 1 + 4 * 8 = 48.
    EXPECT_EQ(z[i].depots, i == 0 ? 0u : level[i] == 1 ? 8u : 1u) << i;
    EXPECT_NEAR(z[i].route_m, i == 0 ? 0.0 : level[i] == 1 ? 4 * kSqrt2 : 2 * kSqrt2, 1e-12) << i;
  }
  expect_at(z[0], 0, 0);
  expect_at(z[1], -4, -4);
  expect_at(z[2], 4, -4);
  expect_at(z[3], -4, 4);
  expect_at(z[4], 4, 4);
  expect_at(z[5], -6, -6);  // children of zone 1 in Z order
  expect_at(z[6], -2, -6);
  expect_at(z[7], -6, -2);
  expect_at(z[8], -2, -2);
  expect_at(z[9], 2, -6);  // first child of zone 2
  expect_at(z[20], 6, 6);
}

TEST(Hierarchical, SixteenRegionsSetIIHalvesTheGeometry) {
  const auto z = hierarchical_network(derived_spec(row(2, 16)));  // 8 x 8 m, l = 2
  ASSERT_EQ(z.size(), 21u);
  expect_at(z[1], -2, -2);
  expect_at(z[5], -3, -3);
  EXPECT_NEAR(z[1].route_m, 2 * kSqrt2, 1e-12);
  EXPECT_EQ(z[1].depots, 8u);
  EXPECT_EQ(z[5].depots, 1u);
}

TEST(Hierarchical, SixtyFourRegionsSetIII) {
  const auto z = hierarchical_network(derived_spec(row(3, 64)));  // 40 x 40 m, l = 5
  ASSERT_EQ(z.size(), 85u);
  for (std::size_t i = 0; i < z.size(); ++i) {
    const unsigned want_level = i == 0 ? 0 : i <= 4 ? 1 : i <= 20 ? 2 : 3;
    const int want_parent = i == 0 ? -1 : static_cast<int>((i - 1) / 4);
    // 4 * (b sqrt b)^(levels above the leaves): 256, 32, 4.
    const double want_capacity = want_level == 0   ? 0
                                 : want_level == 1 ? 256
                                 : want_level == 2 ? 32
                                                   : 4;
    const double want_route = want_level == 0   ? 0
                              : want_level == 1 ? 10 * kSqrt2
                              : want_level == 2 ? 5 * kSqrt2
                                                : 2.5 * kSqrt2;
    EXPECT_EQ(z[i].level, want_level) << i;
    EXPECT_EQ(z[i].parent, want_parent) << i;
    EXPECT_DOUBLE_EQ(z[i].capacity, want_capacity) << i;
    EXPECT_NEAR(z[i].route_m, want_route, 1e-12) << i;
    EXPECT_EQ(z[i].depots, i == 0 ? 0u : 4u) << i;  // scaled capacity: 4 depots per zone
  }
  // Hand-picked parents: zone 21 is the first leaf, under zone 5, under zone 1.
  EXPECT_EQ(z[21].parent, 5);
  EXPECT_EQ(z[24].parent, 5);
  EXPECT_EQ(z[25].parent, 6);
  EXPECT_EQ(z[84].parent, 20);
  EXPECT_EQ(z[20].parent, 4);
  expect_at(z[1], -10, -10);
  expect_at(z[5], -15, -15);
  expect_at(z[21], -17.5, -17.5);
  expect_at(z[22], -12.5, -17.5);
  expect_at(z[84], 17.5, 17.5);
}

TEST(Hierarchical, SixtyFourRegionsSetI) {
  const auto z = hierarchical_network(derived_spec(row(1, 64)));  // 64 x 64 m, l = 8
  std::map<unsigned, std::uint32_t> per_level;
  for (const Zone& x : z) {
    EXPECT_DOUBLE_EQ(x.capacity, x.level == 0 ? 0.0 : 4.0);
    if (x.level > 0) {
      if (per_level.count(x.level)) {
        EXPECT_EQ(per_level[x.level], x.depots);
      }
      per_level[x.level] = x.depots;
    }
  }
  // 64 * 2 + 16 * 16 + 4 * 128 = 896.
  EXPECT_EQ(per_level[3], 2u);
  EXPECT_EQ(per_level[2], 16u);
  EXPECT_EQ(per_level[1], 128u);
}

TEST(Hierarchical, TwoHundredFiftySixRegionsSetII) {
  const auto z = hierarchical_network(derived_spec(row(2, 256)));
  ASSERT_EQ(z.size(), 341u);
  EXPECT_EQ(z[1].depots, 512u);
  EXPECT_EQ(z[5].depots, 64u);
  EXPECT_EQ(z[21].depots, 8u);
  EXPECT_EQ(z[85].depots, 1u);
  EXPECT_EQ(z[85].level, 4u);
}

TEST(Hierarchical, CapacityPerLevelSetIII) {
  const NetworkSpec s = derived_spec(row(3, 256));
  EXPECT_DOUBLE_EQ(zone_capacity(s, 0), 0);
  EXPECT_DOUBLE_EQ(zone_capacity(s, 1), 2048);
  EXPECT_DOUBLE_EQ(zone_capacity(s, 2), 256);
  EXPECT_DOUBLE_EQ(zone_capacity(s, 3), 32);
  EXPECT_DOUBLE_EQ(zone_capacity(s, 4), 4);
  EXPECT_THROW(zone_capacity(s, 5), std::invalid_argument);
}

TEST(Hierarchical, StructureHoldsForEverySize) {
  for (const Table62Row& r : table_6_2()) {
    const NetworkSpec s = derived_spec(r);
    const auto z = hierarchical_network(s);
    expect_at(z[0], 0, 0);
    EXPECT_EQ(z[0].parent, -1);
    for (std::size_t i = 1; i < z.size(); ++i) {
      EXPECT_EQ(z[i].parent, static_cast<int>((i - 1) / 4));
      EXPECT_EQ(z[i].level, z[z[i].parent].level + 1);
      EXPECT_NEAR(z[i].route_m, (z[i].position - z[z[i].parent].position).norm(), 1e-12);
    }
    // Every non-leaf zone sits at the centre of its 4 children (indices 4i+1 .. 4i+4).
    for (std::size_t i = 0; 4 * i + 4 < z.size(); ++i) {
      Vec2 mean(0, 0);
      for (std::size_t c = 4 * i + 1; c <= 4 * i + 4; ++c) mean += z[c].position / 4;
      EXPECT_NEAR((mean - z[i].position).norm(), 0, 1e-12);
    }
    // The last N_r zones are the leaves at the region centres, in region order.
    const auto centres = region_centres(s);
    for (std::uint32_t reg = 0; reg < s.regions; ++reg) {
      const Zone& leaf = z[leaf_zone_index(z, s.regions, reg)];
      EXPECT_EQ(leaf.level, r.levels);
      EXPECT_NEAR((leaf.position - centres[reg]).norm(), 0, 1e-12);
    }
  }
}

TEST(Explosion, SixteenRegionsSetI) {
  const auto z = explosion_network(derived_spec(row(1, 16)));
  ASSERT_EQ(z.size(), 17u);
  expect_at(z[0], 0, 0);
  EXPECT_EQ(z[0].parent, -1);
  // N_j = (d_j / D) 48 with d in {sqrt 8 (x4), sqrt 40 (x8), sqrt 72 (x4)}: quotas 1.42, 3.17,
  // 4.25; floors give 44 and the 4 largest remainders (the inner zones) get the rest.
  std::map<long, std::uint32_t> by_distance;
  for (std::size_t i = 1; i < z.size(); ++i) {
    EXPECT_EQ(z[i].parent, 0);
    EXPECT_EQ(z[i].level, 1u);
    EXPECT_DOUBLE_EQ(z[i].capacity, 4);
    EXPECT_NEAR(z[i].route_m, z[i].position.norm(), 1e-12);
    const long d2 = std::lround(z[i].route_m * z[i].route_m);
    if (by_distance.count(d2)) {
      EXPECT_EQ(by_distance[d2], z[i].depots) << "symmetric zones differ";
    }
    by_distance[d2] = z[i].depots;
  }
  EXPECT_EQ(by_distance.size(), 3u);
  EXPECT_EQ(by_distance[8], 2u);
  EXPECT_EQ(by_distance[40], 3u);
  EXPECT_EQ(by_distance[72], 4u);
  EXPECT_EQ(depot_sum(z), 48u);
}

TEST(Explosion, AtLeastOneDepotPerZone) {
  NetworkSpec s = derived_spec(row(1, 16));
  s.total_delivery_depots = 20;  // inner quotas 0.59 are pinned to 1, the rest re-shared
  auto z = explosion_network(s);
  std::map<long, std::uint32_t> by_distance;
  for (std::size_t i = 1; i < z.size(); ++i)
    by_distance[std::lround(z[i].route_m * z[i].route_m)] = z[i].depots;
  EXPECT_EQ(by_distance[8], 1u);
  EXPECT_EQ(by_distance[40], 1u);
  EXPECT_EQ(by_distance[72], 2u);
  EXPECT_EQ(depot_sum(z), 20u);

  s.total_delivery_depots = 10;  // fewer depots than zones: one each, 16 in all
  z = explosion_network(s);
  for (std::size_t i = 1; i < z.size(); ++i) EXPECT_EQ(z[i].depots, 1u);
  EXPECT_EQ(depot_sum(z), 16u);
}

TEST(Explosion, LeavesAtRegionCentres) {
  const NetworkSpec s = derived_spec(row(3, 64));
  const auto z = explosion_network(s);
  const auto centres = region_centres(s);
  ASSERT_EQ(z.size(), 65u);
  for (std::uint32_t r = 0; r < s.regions; ++r) {
    const Zone& leaf = z[leaf_zone_index(z, s.regions, r)];
    EXPECT_EQ(leaf.index, r + 1);
    EXPECT_NEAR((leaf.position - centres[r]).norm(), 0, 1e-12);
  }
  EXPECT_EQ(depot_sum(z), 336u);
}

TEST(Explosion, OneRegionIsJustTheCentre) {
  const auto z = explosion_network(derived_spec(row(1, 1)));
  ASSERT_EQ(z.size(), 1u);
  EXPECT_EQ(z[0].depots, 0u);
  const auto h = hierarchical_network(derived_spec(row(1, 1)));
  ASSERT_EQ(h.size(), 1u);
  expect_at(h[0], 0, 0);
}

TEST(Regions, CentresRectsAndLookupAgree) {
  NetworkSpec s;
  s.regions = 16;
  s.arena_width_m = 16;
  s.arena_height_m = 8;  // rectangular cells work too
  const auto centres = region_centres(s);
  ASSERT_EQ(centres.size(), 16u);
  EXPECT_NEAR(centres[0].x(), -6, 1e-12);
  EXPECT_NEAR(centres[0].y(), -3, 1e-12);
  EXPECT_NEAR(centres[1].x(), -2, 1e-12);  // Z order: x first within a quadrant
  EXPECT_NEAR(centres[2].y(), -1, 1e-12);
  for (std::uint32_t r = 0; r < 16; ++r) {
    EXPECT_EQ(region_of(s, centres[r]), r);
    const Rect rect = region_rect(s, r);
    EXPECT_TRUE(rect.contains(centres[r]));
    EXPECT_DOUBLE_EQ(rect.width(), 4);
    EXPECT_DOUBLE_EQ(rect.height(), 2);
  }
  EXPECT_EQ(region_of(s, Vec2(-100, -100)), 0u);
  EXPECT_EQ(region_of(s, Vec2(100, 100)), 15u);
}

TEST(Apportion, LargestRemainderWithMinimum) {
  EXPECT_EQ(apportion({1, 1, 1}, 10), (std::vector<std::uint32_t>{4, 3, 3}));  // tie: lower index
  EXPECT_EQ(apportion({0, 1, 3}, 8), (std::vector<std::uint32_t>{1, 2, 5}));
  EXPECT_EQ(apportion({1, 2}, 1), (std::vector<std::uint32_t>{1, 1}));  // minimum wins
  EXPECT_EQ(apportion({0, 0}, 5), (std::vector<std::uint32_t>{3, 2}));  // equal shares
  EXPECT_EQ(apportion({1, 3}, 4, 0), (std::vector<std::uint32_t>{1, 3}));
  EXPECT_TRUE(apportion({}, 5).empty());
  EXPECT_THROW(apportion({-1, 1}, 5), std::invalid_argument);
}

TEST(Spec, InvalidSpecsThrow) {
  NetworkSpec s;
  s.regions = 8;
  EXPECT_THROW(hierarchical_network(s), std::invalid_argument);
  s.regions = 16;
  s.branching = 3;
  EXPECT_THROW(explosion_network(s), std::invalid_argument);
  s.branching = 4;
  s.arena_width_m = 0;
  EXPECT_THROW(hierarchical_network(s), std::invalid_argument);
  s.arena_width_m = 4;
  s.regions = 0;
  EXPECT_THROW(region_centres(s), std::invalid_argument);
}

TEST(Spec, TableLookup) {
  EXPECT_EQ(find_table_6_2_row(derived_spec(row(2, 16))), &row(2, 16));
  NetworkSpec s = derived_spec(row(3, 64));
  s.scale_capacity = false;  // Set III geometry without its capacities is not a table row
  EXPECT_EQ(find_table_6_2_row(s), nullptr);
}

}  // namespace
}  // namespace swarm::network
