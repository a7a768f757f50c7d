// Resource bookkeeping with a grid of the ones on the ground.
#include "world/resources.hpp"

#include <stdexcept>
#include <string>

namespace swarm::world {

std::uint32_t ResourceField::add(const Vec2& p) {
  const auto id = static_cast<std::uint32_t>(states_.size());
  places_.push_back({p, 0});
  states_.push_back(ResourceState::kOnGround);
  grid_.insert(id, p);
  return id;
}

void ResourceField::pick_up(std::uint32_t id, std::uint32_t robot) {
  Place& r = places_.at(id);
  if (states_[id] != ResourceState::kOnGround)
    throw std::logic_error("resource " + std::to_string(id) + " picked up but not on the ground");
  grid_.remove(id, r.position);
  states_[id] = ResourceState::kCarried;
  r.holder = robot;
}

void ResourceField::put_down(std::uint32_t id, const Vec2& p) {
  Place& r = places_.at(id);
  states_[id] = ResourceState::kOnGround;
  r.position = p;
  r.holder = 0;
  grid_.insert(id, p);
}

void ResourceField::deliver(std::uint32_t id, std::uint32_t depot) {
  Place& r = places_.at(id);
  states_[id] = ResourceState::kDelivered;
  r.holder = depot;
}

ResourceCounts ResourceField::recount() const {
  std::uint64_t n[4] = {0, 0, 0, 0};
  for (ResourceState st : states_) ++n[static_cast<std::uint8_t>(st) & 3];
  ResourceCounts c;
  c.on_ground = n[static_cast<int>(ResourceState::kOnGround)];
  c.carried = n[static_cast<int>(ResourceState::kCarried)];
  c.held = n[static_cast<int>(ResourceState::kHeld)];
  c.delivered = n[static_cast<int>(ResourceState::kDelivered)];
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
