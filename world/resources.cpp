// Resource bookkeeping with a grid of the ones on the ground.
#include "world/resources.hpp"

#include <stdexcept>
#include <string>

namespace swarm::world {

std::uint32_t ResourceField::add(const Vec2& p) {
  const auto id = static_cast<std::uint32_t>(items_.size());
  items_.push_back({p, ResourceState::kOnGround, 0});
  grid_.insert(id, p);
  return id;
}

void ResourceField::pick_up(std::uint32_t id, std::uint32_t robot) {
  Resource& r = items_.at(id);
  if (r.state != ResourceState::kOnGround)
    throw std::logic_error("resource " + std::to_string(id) + " picked up but not on the ground");
  grid_.remove(id, r.position);
  r.state = ResourceState::kCarried;
  r.holder = robot;
}

void ResourceField::put_down(std::uint32_t id, const Vec2& p) {
  Resource& r = items_.at(id);
  r.state = ResourceState::kOnGround;
  r.position = p;
  r.holder = 0;
  grid_.insert(id, p);
}

void ResourceField::deliver(std::uint32_t id, std::uint32_t depot) {
  Resource& r = items_.at(id);
  r.state = ResourceState::kDelivered;
  r.holder = depot;
}

ResourceCounts ResourceField::recount() const {
  ResourceCounts c;
  for (const auto& r : items_) {
    switch (r.state) {
      case ResourceState::kOnGround: ++c.on_ground; break;
      case ResourceState::kCarried: ++c.carried; break;
      case ResourceState::kHeld: ++c.held; break;
      case ResourceState::kDelivered: ++c.delivered; break;
    }
  }
  return c;
}

std::uint32_t ResourceField::count_within(const Vec2& centre, double r,
                                          std::uint32_t except) const {
  std::uint32_t n = 0;
  for_each_within(centre, r, [&](std::uint32_t id, double) { n += id != except; });
  return n;
}

bool ResourceField::any_within(const Vec2& centre, double r) const {
  bool found = false;
  for_each_within(centre, r, [&](std::uint32_t, double) { found = true; });
  return found;
}

}  // namespace swarm::world
