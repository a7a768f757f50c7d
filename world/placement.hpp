// Resource distributions of the dissertation: random, partially clustered, clustered, edges,
// corners; and single random placements for replenishment.
#pragma once

#include <stdexcept>
#include <vector>

#include "core/layout.hpp"
#include "core/rng.hpp"
#include "core/scenario.hpp"
#include "core/spatial_grid.hpp"

namespace swarm::world {

// Accepts positions that are inside the usable area, at least two radii from every placed
// resource and clear of every collection zone (the research code's IsOutOfBounds rules).
class Placer {
 public:
  Placer(const Rect& usable, double radius, const std::vector<DepotSite>& zones,
         const std::vector<Rect>& obstacles = {});
  bool free(const Vec2& p) const;
  void add(const Vec2& p);
  // A uniform random free point, or false after `attempts` tries.
  bool random_point(Rng& rng, int attempts, Vec2& out) const;
  const Rect& usable() const { return usable_; }

 private:
  Rect usable_;
  double radius_;
  std::vector<DepotSite> zones_;
  std::vector<Rect> obstacles_;
  std::vector<Vec2> placed_;
  CellGrid grid_;
};

// Every resource position for the scenario; throws PlacementError naming what did not fit.
std::vector<Vec2> place_resources(const Scenario& s, const Layout& layout, Rng& rng);

// The usable rectangle: forage area shrunk by two resource radii.
Rect resource_area(const Scenario& s, const Layout& layout);

}  // namespace swarm::world
