// k-means++ seeding and Lloyd iterations: where the global MPFA variants put their depots
// (ch. 5: global_static on the initial resources, global_dynamic on the remaining ones).
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "core/rng.hpp"

namespace swarm {

// k-means++ seeding (Arthur & Vassilvitskii 2007): the first centre is a point drawn uniformly,
// each further centre a point drawn with probability proportional to D(x)^2, its squared
// distance to the nearest centre chosen so far. One draw (below or uniform) per centre.
// Returns k centres, each a copy of an input point. When fewer than k distinct points exist
// (points.size() < k, or duplicates) every remaining D^2 is 0 and the rest are drawn uniformly,
// so the result repeats points. Empty points or k == 0 gives an empty vector (no draws).
std::vector<Vec2> kmeans_pp_seed(const std::vector<Vec2>& points, std::uint32_t k, Rng& rng);

// Index of the nearest centre for every point; ties go to the lower centre index.
std::vector<std::uint32_t> assign_to_nearest(const std::vector<Vec2>& points,
                                             const std::vector<Vec2>& centres);

// Lloyd's algorithm from the given centres: assign, move each centre to the mean of its points
// (summed in point order), until the assignment stops changing or max_iterations updates ran.
// A centre with no points keeps its previous position. Uses no randomness.
std::vector<Vec2> lloyd(const std::vector<Vec2>& points, std::vector<Vec2> centres,
                        std::uint32_t max_iterations = 100);

// kmeans_pp_seed then lloyd: the same rng state gives the same centres. Returns k centres
// (see kmeans_pp_seed for duplicates), empty for empty points or k == 0.
std::vector<Vec2> kmeans_pp_lloyd(const std::vector<Vec2>& points, std::uint32_t k, Rng& rng,
                                  std::uint32_t max_iterations = 100);

}  // namespace swarm
