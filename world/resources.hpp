// Ground truth of every resource: where it is and who has it (on ground, carried, held, delivered).
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "core/spatial_grid.hpp"

namespace swarm::world {

enum class ResourceState : std::uint8_t { kOnGround = 0, kCarried = 1, kHeld = 2, kDelivered = 3 };

struct Resource {
  Vec2 position{0, 0};
  ResourceState state = ResourceState::kOnGround;
  std::uint32_t holder = 0;  // robot index (carried) or depot index (held, delivered)
};

struct ResourceCounts {
  std::uint64_t on_ground = 0, carried = 0, held = 0, delivered = 0;
  std::uint64_t total() const { return on_ground + carried + held + delivered; }
};

class ResourceField {
 public:
  ResourceField(const Rect& bounds, double query_radius) : grid_(bounds, query_radius) {}

  std::uint32_t add(const Vec2& p);
  void pick_up(std::uint32_t id, std::uint32_t robot);
  void put_down(std::uint32_t id, const Vec2& p);
  void deliver(std::uint32_t id, std::uint32_t depot);

  Resource operator[](std::uint32_t id) const {
    return {places_[id].position, states_[id], places_[id].holder};
  }
  std::uint32_t size() const { return static_cast<std::uint32_t>(states_.size()); }
  // Recounted from the items themselves: the conservation invariant's primary data.
  ResourceCounts recount() const;

  // f(id, distance_sq) for every resource on the ground within r of centre.
  template <class F>
  void for_each_within(const Vec2& centre, double r, F&& f) const {
    const double r2 = r * r;
    grid_.for_each_near(centre, r, [&](std::uint32_t id) {
      const double d2 = distance_sq(places_[id].position, centre);
      if (d2 <= r2) f(id, d2);
    });
  }
  std::uint32_t count_within(const Vec2& centre, double r, std::uint32_t except) const;
  bool any_within(const Vec2& centre, double r) const;

 private:
  struct Place {
    Vec2 position;
    std::uint32_t holder;
  };
  std::vector<Place> places_;
  // Apart from the places: the per-tick recount reads one byte per resource ever placed.
  std::vector<ResourceState> states_;
  CellGrid grid_;
};

}  // namespace swarm::world
