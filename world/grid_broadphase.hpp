// A uniform-grid broadphase for Bullet: linear in the bodies at a constant density, where sweep
// and prune grows with the bodies per unit length of an axis and the dynamic tree with log N.
// Only physics.cpp includes this header (it carries Bullet types).
#pragma once

#include <btBulletCollisionCommon.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace swarm::world {

// Bodies no wider than `wide` (m) go into the grid, rebuilt every tick by counting sort over the
// cells of their centres; wider ones (walls, obstacles) are tested against every grid body.
// Pairs live in Bullet's hashed pair cache, added and removed in a fixed order (deterministic):
// the order of a coarse grid of about four bodies per cell. The pairs are searched for in a
// finer one, so a crowd costs each body the few neighbours its box can reach.
class GridBroadphase final : public btBroadphaseInterface {
 public:
  GridBroadphase(const btVector3& world_min, const btVector3& world_max, double wide);
  ~GridBroadphase() override;

  btBroadphaseProxy* createProxy(const btVector3& aabb_min, const btVector3& aabb_max,
                                 int shape_type, void* user, int group, int mask,
                                 btDispatcher* dispatcher) override;
  void destroyProxy(btBroadphaseProxy* proxy, btDispatcher* dispatcher) override;
  void setAabb(btBroadphaseProxy* proxy, const btVector3& aabb_min, const btVector3& aabb_max,
               btDispatcher* dispatcher) override;
  void getAabb(btBroadphaseProxy* proxy, btVector3& aabb_min, btVector3& aabb_max) const override;
  void rayTest(const btVector3& from, const btVector3& to, btBroadphaseRayCallback& callback,
               const btVector3& aabb_min, const btVector3& aabb_max) override;
  void aabbTest(const btVector3& aabb_min, const btVector3& aabb_max,
                btBroadphaseAabbCallback& callback) override;
  void calculateOverlappingPairs(btDispatcher* dispatcher) override;
  btOverlappingPairCache* getOverlappingPairCache() override { return pairs_.get(); }
  const btOverlappingPairCache* getOverlappingPairCache() const override { return pairs_.get(); }
  void getBroadphaseAabb(btVector3& aabb_min, btVector3& aabb_max) const override;
  void printStats() override {}

 private:
  struct Proxy;
  static int cell_of(const btVector3& centre, int axis, const btVector3& min, double cell, int n);
  int cell_of(const btVector3& centre, int axis) const;
  // A grid over the world's box: cells at least `widest` wide, about `per_body` per body.
  struct Cells {
    double size;
    int nx, ny;
  };
  Cells cells_for(double widest, std::size_t bodies, double per_body) const;
  // Counting sort: each cell's first slot in `start` (cells + 1 entries), cursor_ at them.
  void count_into(const std::vector<int>& cell_of_item, std::size_t cells, std::vector<int>& start);
  double split_wide();                         // grid_ and wide_ from the proxies
  void sort_into_cells(double widest);         // cell_, the counting sort, boxes_ in cell order
  void sort_into_search_cells(double widest);  // the finer grid over boxes_
  void pair_grid_bodies();                     // pairs among grid bodies with a moved one
  void pair_wide_bodies();                     // a wide body against the cells its box covers

  std::unique_ptr<btHashedOverlappingPairCache> pairs_;
  btVector3 min_, max_;
  double wide_limit_;
  double cell_ = 1;
  int nx_ = 1, ny_ = 1;
  int next_uid_ = 2;
  std::vector<std::unique_ptr<Proxy>> proxies_;  // in creation order
  // Per tick: the grid bodies sorted by cell (counting sort), and the wide ones.
  struct Box {
    double min_x, min_y, max_x, max_y;
    std::uint32_t k;  // index in grid_
    bool moved;
    std::uint32_t at = 0;  // its place in boxes_ (in search_boxes_)
  };
  std::vector<int> cell_start_, cursor_, cell_index_;
  std::vector<Box> boxes_;  // grid bodies' boxes in cell order: the order pairs are added in
  // The search grid: cells at least as wide as the widest grid body, up to 16 per body.
  double search_cell_ = 1;
  int snx_ = 1, sny_ = 1;
  std::vector<int> search_start_, search_index_;  // search_index_: by position in boxes_
  std::vector<Box> search_boxes_;                 // boxes_ again, by search cell
  std::vector<std::uint8_t> search_moved_;        // a moved body has its centre here
  std::vector<std::uint32_t> found_;              // one body's new partners, positions in boxes_
  std::vector<Proxy*> grid_, wide_;
  std::vector<std::uint32_t> hits_;  // grid bodies overlapping one wide body
};

}  // namespace swarm::world
