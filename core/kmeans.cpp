// k-means++ seeding and Lloyd iterations with fixed loop orders, so a seed gives one answer.
#include "core/kmeans.hpp"

#include <algorithm>
#include <limits>

namespace swarm {

std::vector<Vec2> kmeans_pp_seed(const std::vector<Vec2>& points, std::uint32_t k, Rng& rng) {
  std::vector<Vec2> centres;
  if (points.empty() || k == 0) return centres;
  centres.reserve(k);
  const std::size_t n = points.size();
  centres.push_back(points[rng.below(n)]);
  // d2[i]: squared distance from point i to its nearest centre so far, updated incrementally.
  std::vector<double> d2(n);
  for (std::size_t i = 0; i < n; ++i) d2[i] = distance_sq(points[i], centres.back());
  while (centres.size() < k) {
    double total = 0;
    for (double d : d2) total += d;
    std::size_t pick = n;
    if (total > 0) {
      const double u = rng.uniform() * total;
      double cumulative = 0;
      std::size_t last_positive = n;
      for (std::size_t i = 0; i < n; ++i) {
        if (d2[i] <= 0) continue;  // a point already a centre can never be drawn again
        last_positive = i;
        cumulative += d2[i];
        if (u < cumulative) {
          pick = i;
          break;
        }
      }
      // Rounding can leave u just above the final cumulative sum: take the last candidate.
      if (pick == n) pick = last_positive;
    } else {
      // Every point coincides with a centre: only duplicates remain, drawn uniformly.
      pick = rng.below(n);
    }
    centres.push_back(points[pick]);
    for (std::size_t i = 0; i < n; ++i)
      d2[i] = std::min(d2[i], distance_sq(points[i], points[pick]));
  }
  return centres;
}

std::vector<std::uint32_t> assign_to_nearest(const std::vector<Vec2>& points,
                                             const std::vector<Vec2>& centres) {
  std::vector<std::uint32_t> out(points.size(), 0);
  if (centres.empty()) return out;
  for (std::size_t i = 0; i < points.size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t c = 0; c < centres.size(); ++c) {
      const double d = distance_sq(points[i], centres[c]);
      if (d < best) {  // strict: ties keep the lower index
        best = d;
        out[i] = static_cast<std::uint32_t>(c);
      }
    }
  }
  return out;
}

std::vector<Vec2> lloyd(const std::vector<Vec2>& points, std::vector<Vec2> centres,
                        std::uint32_t max_iterations) {
  if (points.empty() || centres.empty()) return centres;
  std::vector<std::uint32_t> previous;
  std::vector<Vec2> sums(centres.size());
  std::vector<std::size_t> counts(centres.size());
  for (std::uint32_t iteration = 0; iteration < max_iterations; ++iteration) {
    std::vector<std::uint32_t> assignment = assign_to_nearest(points, centres);
    if (assignment == previous) break;  // converged: the centres are the means of this assignment
    std::fill(sums.begin(), sums.end(), Vec2(0, 0));
    std::fill(counts.begin(), counts.end(), 0);
    for (std::size_t i = 0; i < points.size(); ++i) {
      sums[assignment[i]] += points[i];
      ++counts[assignment[i]];
    }
    for (std::size_t c = 0; c < centres.size(); ++c)
      if (counts[c] > 0) centres[c] = sums[c] / static_cast<double>(counts[c]);  // empty: keep
    previous = std::move(assignment);
  }
  return centres;
}

std::vector<Vec2> kmeans_pp_lloyd(const std::vector<Vec2>& points, std::uint32_t k, Rng& rng,
                                  std::uint32_t max_iterations) {
  return lloyd(points, kmeans_pp_seed(points, k, rng), max_iterations);
}

}  // namespace swarm
