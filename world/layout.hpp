// Where things stand at tick 0: arena, collection zones and robot start poses.
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "core/scenario.hpp"

namespace swarm::world {

// A zone takes robots' deliveries; the central depot of mpfa_central takes only full depots'.
enum class DepotRole : std::uint8_t { kZone = 0, kCentral = 1 };

struct DepotSite {
  Vec2 position{0, 0};
  double radius = 0;
  DepotRole role = DepotRole::kZone;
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
  std::vector<Rect> obstacles;  // static boxes (ch. 7 configuration 2)
  std::uint32_t zones = 0;      // depots[0..zones) are zones; any after are central depots
};

// Algorithms whose robots deliver to one central nest: the CPFA and the DDSA.
bool central_nest(const Scenario& s);
// Algorithms whose depots move (they command their motion through the world).
bool moving_depots(const Scenario& s);

// Applies the dissertation's rule for the CPFA on a multi-nest scenario: one central nest whose
// area equals the nests' total (ch. 3.5.2).
Layout make_layout(const Scenario& s);

// Centres of a near-square grid of `count` equal cells filling `area`.
std::vector<Vec2> uniform_positions(std::uint32_t count, const Rect& area);

}  // namespace swarm::world
