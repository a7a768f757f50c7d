// Uniform grids for range queries: a static one for resources, a rebuilt-each-tick one for robots.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/geometry.hpp"

namespace swarm {

// Cells hold ids; ids move rarely (resources). Query callers do the exact distance test.
class CellGrid {
 public:
  CellGrid(const Rect& bounds, double min_cell, int max_cells_per_side = 512)
      : bounds_(bounds) {
    const double span = std::max(bounds.width(), bounds.height());
    cell_ = std::max(min_cell, span / max_cells_per_side);
    nx_ = std::max(1, static_cast<int>(std::ceil(bounds.width() / cell_)));
    ny_ = std::max(1, static_cast<int>(std::ceil(bounds.height() / cell_)));
    cells_.resize(static_cast<std::size_t>(nx_) * ny_);
  }

  void insert(std::uint32_t id, const Vec2& p) { cells_[index(p)].push_back(id); }
  void remove(std::uint32_t id, const Vec2& p) {
    auto& c = cells_[index(p)];
    auto it = std::find(c.begin(), c.end(), id);
    if (it != c.end()) c.erase(it);  // keeps the cell's order: iteration stays reproducible
  }
  // Calls f(id) for every id in cells overlapping the disc (centre, r).
  template <class F>
  void for_each_near(const Vec2& centre, double r, F&& f) const {
    const int x0 = cx(centre.x() - r), x1 = cx(centre.x() + r);
    const int y0 = cy(centre.y() - r), y1 = cy(centre.y() + r);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        for (std::uint32_t id : cells_[static_cast<std::size_t>(y) * nx_ + x]) f(id);
  }

 private:
  int cx(double x) const { return std::clamp(static_cast<int>((x - bounds_.min_x) / cell_), 0, nx_ - 1); }
  int cy(double y) const { return std::clamp(static_cast<int>((y - bounds_.min_y) / cell_), 0, ny_ - 1); }
  std::size_t index(const Vec2& p) const {
    return static_cast<std::size_t>(cy(p.y())) * nx_ + cx(p.x());
  }

  Rect bounds_;
  double cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<std::uint32_t>> cells_;
};

// Linked-list cells rebuilt from scratch each tick (robots move every tick).
class MovingGrid {
 public:
  MovingGrid(const Rect& bounds, double min_cell, int max_cells_per_side = 128)
      : bounds_(bounds) {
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
  int cx(double x) const { return std::clamp(static_cast<int>((x - bounds_.min_x) / cell_), 0, nx_ - 1); }
  int cy(double y) const { return std::clamp(static_cast<int>((y - bounds_.min_y) / cell_), 0, ny_ - 1); }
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
