// Where things stand at tick 0: arena, collection zones and robot start poses. Pure: the world,
// the bodies and the launcher all lay a scenario out the same way.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "core/geometry.hpp"
#include "core/scenario.hpp"

namespace swarm {

// A zone takes searching robots' deliveries. Only depots deliver to a hub (ch. 6) or to a
// central depot (mpfa_central, ch. 6). A delivery depot carries resources between zones.
enum class DepotRole : std::uint8_t { kZone = 0, kCentral = 1, kHub = 2, kDelivery = 3 };

struct DepotSite {
  Vec2 position{0, 0};
  double radius = 0;
  DepotRole role = DepotRole::kZone;
  // A resource arriving here is collected: every zone before ch. 6, the centre in ch. 6.
  bool final = true;
  // Delivery depots: the route (depot indices of its source and destination zones), the load
  // it carries and its speed.
  std::int32_t source = -1, destination = -1;
  double capacity = 0;
  double speed = 0;
  bool solid = false;  // collides with robots, depots and walls
  // A solid cylinder at a static zone's centre (depots.marker_radius_m), 0: none.
  double marker = 0;
  double clear = 0;  // depots.clear_radius_m (0: the delivery radius)
  // Resources are placed farther than this (plus their radius) from the centre.
  double resource_free_radius() const { return clear > 0 ? clear : radius; }
};

struct RobotStart {
  Vec2 position{0, 0};
  double heading = 0;
  std::uint32_t home_depot = 0;
  // ch. 6: the robot forages only in its region and delivers only to its region's zone.
  bool region_bound = false;
  Rect region;
};

// The bodies do not fit where the scenario puts them (start rings, resources): says what.
class PlacementError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Layout {
  Rect arena;
  Rect forage_area;  // arena minus the forage inset: where robots aim
  std::vector<DepotSite> depots;
  std::vector<RobotStart> robots;
  std::vector<Rect> obstacles;  // static boxes (ch. 7 configuration 2)
  std::uint32_t zones = 0;      // collection zones robots deliver to (role kZone)
  bool transport = false;       // a ch. 6 delivery network: collected means at the centre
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

}  // namespace swarm
