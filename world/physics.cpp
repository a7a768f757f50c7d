// Bullet collision world for planar discs and walls, with a positional contact response.
#include "world/physics.hpp"

#include <LinearMath/btQuickprof.h>
#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>

#include "world/grid_broadphase.hpp"

namespace swarm::world {
namespace {

constexpr int kSolidGroup = 1 << 6;
constexpr int kWallGroup = 1 << 7;
constexpr int kWallHandle = -1;
constexpr double kWideBody = 2.0;  // m: wider bodies (walls, obstacles) stay out of the grid

void no_profile_enter(const char*) {}
void no_profile_leave() {}

// Bullet's built-in profiler costs more than the collision tests here; switch it off once.
void disable_bullet_profiler() {
  static std::once_flag once;
  std::call_once(once, [] {
    btSetCustomEnterProfileZoneFunc(no_profile_enter);
    btSetCustomLeaveProfileZoneFunc(no_profile_leave);
  });
}

// A uniform grid over the arena's bounds: linear in the bodies at the ch. 6 density, where sweep
// and prune pays for the bodies per metre of an axis (sqrt N) and the dynamic tree log N.
std::unique_ptr<btBroadphaseInterface> make_broadphase(const Rect& arena) {
  const double m = 1.0 + 0.05 * std::max(arena.width(), arena.height());
  const btVector3 lo(arena.min_x - m, arena.min_y - m, -2), hi(arena.max_x + m, arena.max_y + m, 2);
  return std::make_unique<GridBroadphase>(lo, hi, kWideBody);
}

}  // namespace

struct Physics::Impl {
  Impl(const Rect& arena) : broadphase(make_broadphase(arena)) {}
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  std::unique_ptr<btBroadphaseInterface> broadphase;
  btCollisionWorld world{&dispatcher, broadphase.get(), &config};
  std::vector<std::unique_ptr<btCollisionObject>> walls;
  std::map<double, std::unique_ptr<btSphereShape>> shapes;  // by radius
  std::vector<std::unique_ptr<btCollisionObject>> bodies;   // by handle; null: not solid
  std::vector<Vec2> correction;
  std::vector<Vec2> placed;  // where Bullet holds each body now (NaN: never placed by resolve)
  std::unique_ptr<btBoxShape> shape_x, shape_y;  // walls along x (top, bottom) and along y
  std::vector<std::unique_ptr<btCollisionShape>> wall_shapes;  // obstacles and markers
};

Physics::Physics(const Rect& arena) : impl_(std::make_unique<Impl>(arena)) {
  disable_bullet_profiler();
  impl_->world.setForceUpdateAllAabbs(false);  // only active (moved) bodies get new boxes
  const double t = 0.05;                       // wall half-thickness
  const double w = arena.width(), h = arena.height();
  impl_->shape_x = std::make_unique<btBoxShape>(btVector3(w / 2 + 2 * t, t, 0.5));
  impl_->shape_y = std::make_unique<btBoxShape>(btVector3(t, h / 2 + 2 * t, 0.5));
  const double cx = (arena.min_x + arena.max_x) / 2, cy = (arena.min_y + arena.max_y) / 2;
  const btVector3 origins[4] = {{cx, arena.max_y + t, 0},
                                {cx, arena.min_y - t, 0},
                                {arena.min_x - t, cy, 0},
                                {arena.max_x + t, cy, 0}};
  for (int i = 0; i < 4; ++i) {
    auto o = std::make_unique<btCollisionObject>();
    o->setCollisionShape(i < 2 ? impl_->shape_x.get() : impl_->shape_y.get());
    btTransform tr;
    tr.setIdentity();
    tr.setOrigin(origins[i]);
    o->setWorldTransform(tr);
    o->setUserIndex(kWallHandle);
    o->setCollisionFlags(btCollisionObject::CF_STATIC_OBJECT);
    impl_->world.addCollisionObject(o.get(), kWallGroup, kSolidGroup);
    impl_->walls.push_back(std::move(o));
  }
}

Physics::~Physics() {
  for (auto& b : impl_->bodies)
    if (b) impl_->world.removeCollisionObject(b.get());
  for (auto& w : impl_->walls) impl_->world.removeCollisionObject(w.get());
}

void Physics::add_box(const Rect& box) {
  auto shape = std::make_unique<btBoxShape>(btVector3(box.width() / 2, box.height() / 2, 0.5));
  add_wall(shape.get(), Vec2((box.min_x + box.max_x) / 2, (box.min_y + box.max_y) / 2));
  impl_->wall_shapes.push_back(std::move(shape));
}

void Physics::add_post(const Vec2& centre, double radius) {
  auto shape = std::make_unique<btSphereShape>(radius);
  add_wall(shape.get(), centre);
  impl_->wall_shapes.push_back(std::move(shape));
}

void Physics::add_wall(btCollisionShape* shape, const Vec2& centre) {
  auto o = std::make_unique<btCollisionObject>();
  o->setCollisionShape(shape);
  btTransform tr;
  tr.setIdentity();
  tr.setOrigin(btVector3(centre.x(), centre.y(), 0));
  o->setWorldTransform(tr);
  o->setUserIndex(kWallHandle);
  o->setCollisionFlags(btCollisionObject::CF_STATIC_OBJECT);
  impl_->world.addCollisionObject(o.get(), kWallGroup, kSolidGroup);
  impl_->walls.push_back(std::move(o));
}

std::size_t Physics::size() const {
  return impl_->bodies.size();
}

std::size_t Physics::add_disc(const Vec2& p, double radius, bool solid) {
  const std::size_t handle = impl_->bodies.size();
  impl_->correction.emplace_back(0, 0);
  impl_->placed.emplace_back(std::nan(""), std::nan(""));
  // A body that touches nothing stays out of Bullet: it would only be moved and bounded each tick.
  if (!solid) {
    impl_->bodies.push_back(nullptr);
    return handle;
  }
  // One shape per radius, shared: a tick reads each body's shape, so fewer of them stay cached.
  auto& shape = impl_->shapes[radius];
  if (!shape) shape = std::make_unique<btSphereShape>(radius);
  auto o = std::make_unique<btCollisionObject>();
  o->setCollisionShape(shape.get());
  btTransform tr;
  tr.setIdentity();
  tr.setOrigin(btVector3(p.x(), p.y(), 0));
  o->setWorldTransform(tr);
  o->setUserIndex(static_cast<int>(handle));
  impl_->world.addCollisionObject(o.get(), kSolidGroup, kSolidGroup | kWallGroup);
  impl_->bodies.push_back(std::move(o));
  return handle;
}

int Physics::resolve(std::vector<Vec2>& positions) {
  auto& I = *impl_;
  // A body that has not moved since the last pass sleeps: Bullet keeps its box and skips the
  // narrowphase of pairs where both sleep, whose contacts are the ones it already holds. Exact,
  // and the later contact passes then pay mostly for the bodies they moved.
  for (std::size_t i = 0; i < I.bodies.size(); ++i) {
    I.correction[i] = Vec2(0, 0);
    if (!I.bodies[i]) continue;
    if (positions[i] == I.placed[i]) {
      I.bodies[i]->forceActivationState(ISLAND_SLEEPING);
      continue;
    }
    btTransform tr;
    tr.setIdentity();
    tr.setOrigin(btVector3(positions[i].x(), positions[i].y(), 0));
    I.bodies[i]->setWorldTransform(tr);
    I.bodies[i]->forceActivationState(ACTIVE_TAG);
    I.placed[i] = positions[i];
  }
  I.world.performDiscreteCollisionDetection();
  int contacts = 0;
  const int manifolds = I.dispatcher.getNumManifolds();
  for (int m = 0; m < manifolds; ++m) {
    btPersistentManifold* mf = I.dispatcher.getManifoldByIndexInternal(m);
    const int a = mf->getBody0()->getUserIndex();
    const int b = mf->getBody1()->getUserIndex();
    for (int c = 0; c < mf->getNumContacts(); ++c) {
      const btManifoldPoint& pt = mf->getContactPoint(c);
      const double depth = -pt.getDistance();
      if (depth <= 0) continue;
      ++contacts;
      // The normal points from body 1 towards body 0.
      const Vec2 n(pt.m_normalWorldOnB.x(), pt.m_normalWorldOnB.y());
      const double share_a = (a == kWallHandle) ? 0.0 : (b == kWallHandle ? 1.0 : 0.5);
      const double share_b = 1.0 - share_a;
      if (a != kWallHandle) I.correction[a] += share_a * depth * n;
      if (b != kWallHandle) I.correction[b] -= share_b * depth * n;
    }
  }
  for (std::size_t i = 0; i < I.bodies.size(); ++i)
    if (I.bodies[i]) positions[i] += I.correction[i];  // only solid bodies are in Bullet
  return contacts;
}

}  // namespace swarm::world
