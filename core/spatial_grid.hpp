// Uniform grids for range queries: a static one for resources, a rebuilt-each-tick one for robots.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/geometry.hpp"

namespace swarm {

// Cells hold ids; ids move rarely (resources). Query callers do the exact distance test. Each
// cell is one int (the head of a list threaded through the ids): with thousands of robots the
// grid outgrows the caches, and 4 bytes a cell rather than a vector's 24 plus its own heap block
// halves the misses of every range query; a bit a cell says which are empty (most are), so a
// query touches the cells' memory only where there is something. Ids are small and dense
// (indices), one cell each.
class CellGrid {
 public:
  CellGrid(const Rect& bounds, double min_cell, int max_cells_per_side = 512) : bounds_(bounds) {
    const double span = std::max(bounds.width(), bounds.height());
    cell_ = std::max(min_cell, span / max_cells_per_side);
    nx_ = std::max(1, static_cast<int>(std::ceil(bounds.width() / cell_)));
    ny_ = std::max(1, static_cast<int>(std::ceil(bounds.height() / cell_)));
    head_.assign(static_cast<std::size_t>(nx_) * ny_, -1);
    occupied_.assign((head_.size() + 63) / 64, 0);
  }

  void insert(std::uint32_t id, const Vec2& p) {
    if (id >= next_.size()) next_.resize(static_cast<std::size_t>(id) + 1, -1);
    const std::size_t c = index(p);
    next_[id] = head_[c];
    head_[c] = static_cast<std::int32_t>(id);
    occupied_[c / 64] |= std::uint64_t{1} << (c % 64);
  }
  void remove(std::uint32_t id, const Vec2& p) {
    const std::size_t c = index(p);
    for (std::int32_t* link = &head_[c]; *link >= 0;
         link = &next_[static_cast<std::size_t>(*link)]) {
      if (*link == static_cast<std::int32_t>(id)) {
        *link = next_[id];
        next_[id] = -1;
        if (head_[c] < 0) occupied_[c / 64] &= ~(std::uint64_t{1} << (c % 64));
        return;
      }
    }
  }
  // Calls f(id) for every id in cells overlapping the disc (centre, r), most recently inserted
  // first within a cell (a fixed order: the same operations give the same iteration).
  template <class F>
  void for_each_near(const Vec2& centre, double r, F&& f) const {
    const int x0 = cx(centre.x() - r), x1 = cx(centre.x() + r);
    const int y0 = cy(centre.y() - r), y1 = cy(centre.y() + r);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const std::size_t c = static_cast<std::size_t>(y) * nx_ + x;
        if (!(occupied_[c / 64] >> (c % 64) & 1)) continue;
        for (std::int32_t i = head_[c]; i >= 0; i = next_[static_cast<std::size_t>(i)])
          f(static_cast<std::uint32_t>(i));
      }
  }

 private:
  int cx(double x) const {
    return std::clamp(static_cast<int>((x - bounds_.min_x) / cell_), 0, nx_ - 1);
  }
  int cy(double y) const {
    return std::clamp(static_cast<int>((y - bounds_.min_y) / cell_), 0, ny_ - 1);
  }
  std::size_t index(const Vec2& p) const {
    return static_cast<std::size_t>(cy(p.y())) * nx_ + cx(p.x());
  }

  Rect bounds_;
  double cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::int32_t> head_;
  std::vector<std::int32_t> next_;       // by id
  std::vector<std::uint64_t> occupied_;  // a bit per cell: it has ids
};

// Linked-list cells rebuilt from scratch each tick (robots move every tick).
class MovingGrid {
 public:
  MovingGrid(const Rect& bounds, double min_cell, int max_cells_per_side = 128) : bounds_(bounds) {
    const double span = std::max(bounds.width(), bounds.height());
    cell_ = std::max(min_cell, span / max_cells_per_side);
    nx_ = std::max(1, static_cast<int>(std::ceil(bounds.width() / cell_)));
    ny_ = std::max(1, static_cast<int>(std::ceil(bounds.height() / cell_)));
    head_.assign(static_cast<std::size_t>(nx_) * ny_, -1);
  }

  void rebuild(const std::vector<Vec2>& points) {
    std::fill(head_.begin(), head_.end(), -1);
    next_.assign(points.size(), -1);
    // Insert in reverse so that each cell lists ids in increasing order.
    for (std::size_t i = points.size(); i-- > 0;) {
      const std::size_t c = index(points[i]);
      next_[i] = head_[c];
      head_[c] = static_cast<std::int32_t>(i);
    }
  }
  template <class F>
  void for_each_near(const Vec2& centre, double r, F&& f) const {
    const int x0 = cx(centre.x() - r), x1 = cx(centre.x() + r);
    const int y0 = cy(centre.y() - r), y1 = cy(centre.y() + r);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        for (std::int32_t i = head_[static_cast<std::size_t>(y) * nx_ + x]; i >= 0; i = next_[i])
          f(static_cast<std::uint32_t>(i));
  }

 private:
  int cx(double x) const {
    return std::clamp(static_cast<int>((x - bounds_.min_x) / cell_), 0, nx_ - 1);
  }
  int cy(double y) const {
    return std::clamp(static_cast<int>((y - bounds_.min_y) / cell_), 0, ny_ - 1);
  }
  std::size_t index(const Vec2& p) const {
    return static_cast<std::size_t>(cy(p.y())) * nx_ + cx(p.x());
  }

  Rect bounds_;
  double cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::int32_t> head_;
  std::vector<std::int32_t> next_;
};

}  // namespace swarm
