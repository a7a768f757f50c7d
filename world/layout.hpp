// Where things stand at tick 0: arena, collection zones and robot start poses.
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "core/scenario.hpp"

namespace swarm::world {

struct DepotSite {
  Vec2 position{0, 0};
  double radius = 0;
};

struct RobotStart {
  Vec2 position{0, 0};
  double heading = 0;
  std::uint32_t home_depot = 0;
};

struct Layout {
  Rect arena;
  Rect forage_area;  // arena minus the forage inset: where robots aim
  std::vector<DepotSite> depots;
  std::vector<RobotStart> robots;
};

// Applies the dissertation's rule for the CPFA on a multi-nest scenario: one central nest whose
// area equals the nests' total (ch. 3.5.2).
Layout make_layout(const Scenario& s);

// Centres of a near-square grid of `count` equal cells filling `area`.
std::vector<Vec2> uniform_positions(std::uint32_t count, const Rect& area);

}  // namespace swarm::world
