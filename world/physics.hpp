// Bodies in the plane (Bullet): robots and depots as discs, walls as boxes; only physics.cpp and
// grid_broadphase.cpp see Bullet types.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "core/geometry.hpp"

class btCollisionShape;  // Bullet's, declared only: this header includes no Bullet

namespace swarm::world {

// Contact geometry from Bullet's collision pipeline; the response is positional: overlapping
// solid bodies are pushed apart along the contact normal (robots are slow and light, so a
// velocity-level solver would add cost without changing outcomes). In the plane z = 0 a sphere
// is a cylinder, and Bullet's sphere-sphere and sphere-box tests are exact and cheap.
class Physics {
 public:
  explicit Physics(const Rect& arena);
  ~Physics();
  Physics(const Physics&) = delete;
  Physics& operator=(const Physics&) = delete;

  // Handles are dense and in insertion order; solid bodies collide with walls and each other,
  // others keep a handle but never touch anything (Bullet does not hold them).
  std::size_t add_disc(const Vec2& p, double radius, bool solid);
  // A static box, like a wall: solid bodies are pushed out of it (ch. 7 obstacles).
  void add_box(const Rect& box);
  // A static cylinder, like a wall (a zone's marker).
  void add_post(const Vec2& centre, double radius);
  // Moves every body to `positions[handle]`, then corrects overlaps in place.
  // Returns the number of penetrating contacts found.
  int resolve(std::vector<Vec2>& positions);
  std::size_t size() const;

 private:
  struct Impl;
  void add_wall(::btCollisionShape* shape, const Vec2& centre);
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarm::world
