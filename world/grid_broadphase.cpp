// Uniform-grid broadphase: a counting sort of the bodies into cells each tick, then AABB tests
// against the 3 x 3 cells around each body.
#include "world/grid_broadphase.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace swarm::world {

struct GridBroadphase::Proxy : btBroadphaseProxy {
  using btBroadphaseProxy::btBroadphaseProxy;
  bool moved = true;  // its box changed since the last calculateOverlappingPairs
};

namespace {

bool overlap(const btBroadphaseProxy* a, const btBroadphaseProxy* b) {
  return TestAabbAgainstAabb2(a->m_aabbMin, a->m_aabbMax, b->m_aabbMin, b->m_aabbMax);
}

double extent(const btBroadphaseProxy* p) {
  return std::max(p->m_aabbMax.x() - p->m_aabbMin.x(), p->m_aabbMax.y() - p->m_aabbMin.y());
}

// Removes the pairs whose boxes no longer overlap.
struct StalePairs final : btOverlapCallback {
  bool processOverlap(btBroadphasePair& pair) override {
    return !overlap(pair.m_pProxy0, pair.m_pProxy1);
  }
};

}  // namespace

GridBroadphase::GridBroadphase(const btVector3& world_min, const btVector3& world_max, double wide)
    : pairs_(std::make_unique<btHashedOverlappingPairCache>()),
      min_(world_min),
      max_(world_max),
      wide_limit_(wide) {}

GridBroadphase::~GridBroadphase() = default;

btBroadphaseProxy* GridBroadphase::createProxy(const btVector3& aabb_min, const btVector3& aabb_max,
                                               int, void* user, int group, int mask,
                                               btDispatcher*) {
  auto p = std::make_unique<Proxy>(aabb_min, aabb_max, user, group, mask);
  p->m_uniqueId = next_uid_++;
  proxies_.push_back(std::move(p));
  return proxies_.back().get();
}

void GridBroadphase::destroyProxy(btBroadphaseProxy* proxy, btDispatcher* dispatcher) {
  pairs_->removeOverlappingPairsContainingProxy(proxy, dispatcher);
  const auto it = std::find_if(proxies_.begin(), proxies_.end(),
                               [&](const auto& p) { return p.get() == proxy; });
  if (it != proxies_.end()) proxies_.erase(it);
}

void GridBroadphase::setAabb(btBroadphaseProxy* proxy, const btVector3& aabb_min,
                             const btVector3& aabb_max, btDispatcher*) {
  const auto differs = [](const btVector3& a, const btVector3& b) {
    return a.x() != b.x() || a.y() != b.y() || a.z() != b.z();
  };
  if (differs(proxy->m_aabbMin, aabb_min) || differs(proxy->m_aabbMax, aabb_max))
    static_cast<Proxy*>(proxy)->moved = true;
  proxy->m_aabbMin = aabb_min;
  proxy->m_aabbMax = aabb_max;
}

void GridBroadphase::getAabb(btBroadphaseProxy* proxy, btVector3& aabb_min,
                             btVector3& aabb_max) const {
  aabb_min = proxy->m_aabbMin;
  aabb_max = proxy->m_aabbMax;
}

void GridBroadphase::rayTest(const btVector3&, const btVector3&, btBroadphaseRayCallback& callback,
                             const btVector3&, const btVector3&) {
  for (const auto& p : proxies_) callback.process(p.get());  // every body is a candidate
}

void GridBroadphase::aabbTest(const btVector3& aabb_min, const btVector3& aabb_max,
                              btBroadphaseAabbCallback& callback) {
  for (const auto& p : proxies_)
    if (TestAabbAgainstAabb2(aabb_min, aabb_max, p->m_aabbMin, p->m_aabbMax))
      callback.process(p.get());
}

void GridBroadphase::getBroadphaseAabb(btVector3& aabb_min, btVector3& aabb_max) const {
  aabb_min = min_;
  aabb_max = max_;
}

int GridBroadphase::cell_of(const btVector3& centre, int axis, const btVector3& min, double cell,
                            int n) {
  // Clamped before the cast: a body far outside the bounds (or not a number) still gets a cell.
  const double c = std::floor((centre[axis] - min[axis]) / cell);
  if (!(c > 0)) return 0;
  return c >= n - 1 ? n - 1 : static_cast<int>(c);
}

int GridBroadphase::cell_of(const btVector3& centre, int axis) const {
  return cell_of(centre, axis, min_, cell_, axis == 0 ? nx_ : ny_);
}

void GridBroadphase::calculateOverlappingPairs(btDispatcher* dispatcher) {
  StalePairs stale;
  pairs_->processAllOverlappingPairs(&stale, dispatcher);
  const double widest = split_wide();
  sort_into_cells(widest);
  sort_into_search_cells(widest);
  pair_grid_bodies();
  pair_wide_bodies();
  for (const auto& p : proxies_) p->moved = false;
}

// Returns the widest grid body.
double GridBroadphase::split_wide() {
  // A body that may pair with nothing (mask 0) stays out; wide ones are tested against all.
  grid_.clear();
  wide_.clear();
  double widest = 0;
  for (const auto& p : proxies_) {
    if (p->m_collisionFilterMask == 0) continue;
    const double e = extent(p.get());
    if (e > wide_limit_) {
      wide_.push_back(p.get());
    } else {
      grid_.push_back(p.get());
      widest = std::max(widest, e);
    }
  }
  return widest;
}

GridBroadphase::Cells GridBroadphase::cells_for(double widest, std::size_t bodies,
                                                double per_body) const {
  const double w = max_.x() - min_.x(), h = max_.y() - min_.y();
  Cells c;
  c.size = std::max({widest, std::sqrt(w * h / (per_body * (bodies + 1))), 1e-3});
  c.nx = std::max(1, static_cast<int>(std::ceil(w / c.size)));
  c.ny = std::max(1, static_cast<int>(std::ceil(h / c.size)));
  return c;
}

void GridBroadphase::count_into(const std::vector<int>& cell_of_item, std::size_t cells,
                                std::vector<int>& start) {
  start.assign(cells + 1, 0);
  for (const int c : cell_of_item) ++start[c + 1];
  for (std::size_t c = 0; c < cells; ++c) start[c + 1] += start[c];
  cursor_.assign(start.begin(), start.end() - 1);
}

void GridBroadphase::sort_into_cells(double widest) {
  // Cells at least as wide as the widest grid body, so overlapping bodies have their centres in
  // neighbouring cells; and about four per body, so a sparse world does not pay for empty cells.
  const Cells g = cells_for(widest, grid_.size(), 4.0);
  cell_ = g.size, nx_ = g.nx, ny_ = g.ny;

  // Counting sort into cells; the boxes are copied in cell order so the pair tests read memory
  // in sequence, and each body looks at the 3 x 3 cells around its own.
  cell_index_.resize(grid_.size());
  for (std::size_t k = 0; k < grid_.size(); ++k) {
    const btVector3 c = (grid_[k]->m_aabbMin + grid_[k]->m_aabbMax) * 0.5;
    cell_index_[k] = cell_of(c, 0) + nx_ * cell_of(c, 1);
  }
  count_into(cell_index_, static_cast<std::size_t>(nx_) * ny_, cell_start_);
  boxes_.resize(grid_.size());
  for (std::size_t k = 0; k < grid_.size(); ++k) {
    const Proxy* p = grid_[k];
    boxes_[cursor_[cell_index_[k]]++] = {p->m_aabbMin.x(),
                                         p->m_aabbMin.y(),
                                         p->m_aabbMax.x(),
                                         p->m_aabbMax.y(),
                                         static_cast<std::uint32_t>(k),
                                         p->moved};
  }
}

void GridBroadphase::sort_into_search_cells(double widest) {
  // Overlapping bodies have their centres in neighbouring search cells too; 16 cells per body
  // cost less to clear than the candidates that four bodies per cell would give a crowd.
  const Cells g = cells_for(widest, boxes_.size(), 16.0);
  search_cell_ = g.size, snx_ = g.nx, sny_ = g.ny;
  const std::size_t cells = static_cast<std::size_t>(snx_) * sny_;
  search_index_.resize(boxes_.size());
  search_moved_.assign(cells, 0);
  for (std::size_t i = 0; i < boxes_.size(); ++i) {
    const Box& b = boxes_[i];
    const btVector3 c((b.min_x + b.max_x) * 0.5, (b.min_y + b.max_y) * 0.5, 0);
    const int cell =
        cell_of(c, 0, min_, search_cell_, snx_) + snx_ * cell_of(c, 1, min_, search_cell_, sny_);
    search_index_[i] = cell;
    if (b.moved) search_moved_[cell] = 1;
  }
  count_into(search_index_, cells, search_start_);
  search_boxes_.resize(boxes_.size());
  for (std::size_t i = 0; i < boxes_.size(); ++i) {
    Box& b = search_boxes_[cursor_[search_index_[i]]++];
    b = boxes_[i];
    b.at = static_cast<std::uint32_t>(i);
  }
}

void GridBroadphase::pair_grid_bodies() {
  // Two bodies whose boxes did not change overlap as they did, and their pair is in the cache
  // already: only pairs with a moved body are tested. Each body's partners are added in the
  // order of their places in boxes_, as a scan of the coarse cells would add them, so the cache
  // changes exactly as it would (a later contact pass moves few bodies).
  const auto moved_near = [&](int cx, int cy) {
    for (int y = std::max(0, cy - 1); y <= std::min(sny_ - 1, cy + 1); ++y)
      for (int x = std::max(0, cx - 1); x <= std::min(snx_ - 1, cx + 1); ++x)
        if (search_moved_[static_cast<std::size_t>(x) + snx_ * y]) return true;
    return false;
  };
  for (std::size_t i = 0; i < boxes_.size(); ++i) {
    const Box& a = boxes_[i];
    const int cx = search_index_[i] % snx_, cy = search_index_[i] / snx_;
    if (!a.moved && !moved_near(cx, cy)) continue;
    found_.clear();
    for (int y = std::max(0, cy - 1); y <= std::min(sny_ - 1, cy + 1); ++y) {
      // Cells of one row are contiguous in search_boxes_: one range per row.
      const int from = search_start_[std::max(0, cx - 1) + snx_ * y];
      const int to = search_start_[std::min(snx_ - 1, cx + 1) + snx_ * y + 1];
      for (int t = from; t < to; ++t) {
        const Box& b = search_boxes_[t];
        if (b.k <= a.k || !(a.moved || b.moved) || a.max_x < b.min_x || b.max_x < a.min_x ||
            a.max_y < b.min_y || b.max_y < a.min_y)
          continue;
        // x and y overlap (tested above); the planar bodies' z ranges decide the rest.
        const Proxy* pa = grid_[a.k];
        const Proxy* pb = grid_[b.k];
        if (pa->m_aabbMin.z() <= pb->m_aabbMax.z() && pb->m_aabbMin.z() <= pa->m_aabbMax.z())
          found_.push_back(b.at);
      }
    }
    std::sort(found_.begin(), found_.end());
    for (std::uint32_t j : found_) pairs_->addOverlappingPair(grid_[a.k], grid_[boxes_[j].k]);
  }
}

void GridBroadphase::pair_wide_bodies() {
  // A wide body against the grid bodies in the cells its box covers (a grid body that overlaps
  // it has its centre within one cell of the box), added in grid order as a scan of all would.
  for (std::size_t a = 0; a < wide_.size(); ++a) {
    const bool am = wide_[a]->moved;
    const btVector3 margin(cell_, cell_, 0);
    const btVector3 lo = wide_[a]->m_aabbMin - margin, hi = wide_[a]->m_aabbMax + margin;
    hits_.clear();
    for (int y = cell_of(lo, 1); y <= cell_of(hi, 1); ++y) {
      const int from = cell_start_[cell_of(lo, 0) + nx_ * y];
      const int to = cell_start_[cell_of(hi, 0) + nx_ * y + 1];
      for (int j = from; j < to; ++j)
        if ((am || boxes_[j].moved) && overlap(wide_[a], grid_[boxes_[j].k]))
          hits_.push_back(boxes_[j].k);
    }
    std::sort(hits_.begin(), hits_.end());
    for (std::uint32_t k : hits_) pairs_->addOverlappingPair(wide_[a], grid_[k]);
    for (std::size_t b = a + 1; b < wide_.size(); ++b)
      if ((am || wide_[b]->moved) && overlap(wide_[a], wide_[b]))
        pairs_->addOverlappingPair(wide_[a], wide_[b]);
  }
}

}  // namespace swarm::world
