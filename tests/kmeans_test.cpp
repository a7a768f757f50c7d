// core/kmeans: k-means++ seeding and Lloyd iterations.
#include "core/kmeans.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <utility>
#include <vector>

namespace swarm {
namespace {

std::vector<Vec2> uniform_points(std::uint64_t seed, int n) {
  Rng r(seed);
  std::vector<Vec2> p;
  for (int i = 0; i < n; ++i) p.emplace_back(r.uniform(-10, 10), r.uniform(-10, 10));
  return p;
}

const std::vector<Vec2> kBlobCentres = {{-10, -10}, {10, -10}, {-10, 10}, {10, 10}};

// 50 points around each blob centre, interleaved so no blob owns a contiguous index range.
std::vector<Vec2> four_blobs(std::uint64_t seed) {
  Rng r(seed);
  std::vector<Vec2> p;
  for (int i = 0; i < 50; ++i)
    for (const Vec2& c : kBlobCentres)
      p.emplace_back(c.x() + r.normal(0, 0.5), c.y() + r.normal(0, 0.5));
  return p;
}

bool contains(const std::vector<Vec2>& v, const Vec2& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

TEST(KmeansSeed, SameSeedSameCentres) {
  const auto pts = uniform_points(1, 300);
  Rng a(42), b(42);
  const auto ca = kmeans_pp_seed(pts, 8, a);
  const auto cb = kmeans_pp_seed(pts, 8, b);
  ASSERT_EQ(ca.size(), 8u);
  EXPECT_EQ(ca, cb);
  // The generators were advanced identically too.
  EXPECT_EQ(a.next_u64(), b.next_u64());
}

TEST(KmeansSeed, DifferentSeedsGiveDifferentCentres) {
  const auto pts = uniform_points(1, 300);
  Rng base(1);
  const auto first = kmeans_pp_seed(pts, 8, base);
  bool any_differs = false;
  for (std::uint64_t s = 2; s < 12; ++s) {
    Rng r(s);
    any_differs = any_differs || kmeans_pp_seed(pts, 8, r) != first;
  }
  EXPECT_TRUE(any_differs);
}

TEST(KmeansSeed, CentresAreDistinctInputPoints) {
  const auto pts = uniform_points(3, 100);
  Rng r(7);
  const auto c = kmeans_pp_seed(pts, 20, r);
  ASSERT_EQ(c.size(), 20u);
  std::set<std::pair<double, double>> distinct;
  for (const Vec2& x : c) {
    EXPECT_TRUE(contains(pts, x));
    distinct.insert({x.x(), x.y()});
  }
  EXPECT_EQ(distinct.size(), 20u);  // D^2 weighting never redraws a chosen point
}

TEST(KmeansSeed, OneSeedPerBlobOnSeparatedBlobs) {
  // D^2 makes a second pick inside an already seeded blob very unlikely at this separation.
  const auto pts = four_blobs(5);
  for (std::uint64_t s = 0; s < 20; ++s) {
    Rng r(s);
    const auto c = kmeans_pp_seed(pts, 4, r);
    std::set<int> blobs;
    for (const Vec2& x : c) blobs.insert((x.x() > 0 ? 1 : 0) + (x.y() > 0 ? 2 : 0));
    EXPECT_EQ(blobs.size(), 4u) << "seed " << s;
  }
}

TEST(Kmeans, FindsFourSeparatedBlobs) {
  const auto pts = four_blobs(11);
  for (std::uint64_t s = 0; s < 10; ++s) {
    Rng r(s);
    const auto c = kmeans_pp_lloyd(pts, 4, r);
    ASSERT_EQ(c.size(), 4u);
    for (const Vec2& blob : kBlobCentres) {
      double best = 1e300;
      for (const Vec2& x : c) best = std::min(best, (x - blob).norm());
      EXPECT_LT(best, 0.3) << "seed " << s << " blob " << blob.transpose();
    }
  }
}

TEST(Kmeans, ResultIsAFixedPointOfLloyd) {
  const auto pts = uniform_points(9, 500);
  Rng r(3);
  const auto c = kmeans_pp_lloyd(pts, 6, r);
  const auto assignment = assign_to_nearest(pts, c);
  for (std::size_t k = 0; k < c.size(); ++k) {
    Vec2 sum(0, 0);
    int n = 0;
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (assignment[i] == k) sum += pts[i], ++n;
    ASSERT_GT(n, 0);
    EXPECT_NEAR((sum / n - c[k]).norm(), 0.0, 1e-12);
  }
}

TEST(Kmeans, SameSeedSameResult) {
  const auto pts = uniform_points(4, 400);
  Rng a(99), b(99);
  EXPECT_EQ(kmeans_pp_lloyd(pts, 5, a), kmeans_pp_lloyd(pts, 5, b));
}

TEST(Kmeans, EmptyInputOrZeroKGivesNoCentres) {
  Rng r(1);
  EXPECT_TRUE(kmeans_pp_seed({}, 4, r).empty());
  EXPECT_TRUE(kmeans_pp_lloyd({}, 4, r).empty());
  EXPECT_TRUE(kmeans_pp_seed(uniform_points(1, 10), 0, r).empty());
  EXPECT_TRUE(kmeans_pp_lloyd(uniform_points(1, 10), 0, r).empty());
}

TEST(Kmeans, FewerPointsThanCentresRepeatsPoints) {
  const std::vector<Vec2> pts = {{0, 0}, {5, 0}, {0, 5}};
  Rng r(2);
  const auto seeds = kmeans_pp_seed(pts, 5, r);
  ASSERT_EQ(seeds.size(), 5u);
  for (const Vec2& p : pts) EXPECT_TRUE(contains(seeds, p));  // every point before a duplicate
  for (const Vec2& s : seeds) EXPECT_TRUE(contains(pts, s));
  Rng again(2);
  const auto c = kmeans_pp_lloyd(pts, 5, again);
  ASSERT_EQ(c.size(), 5u);
  // Duplicated centres lose every tie, their clusters stay empty and they keep their place.
  for (const Vec2& x : c) EXPECT_TRUE(contains(pts, x));
}

TEST(Lloyd, EmptyClusterKeepsItsCentre) {
  const std::vector<Vec2> pts = {{0, 0}, {1, 0}, {10, 0}, {11, 0}};
  const std::vector<Vec2> start = {{0.5, 0}, {10.5, 0}, {100, 100}};
  const auto c = lloyd(pts, start);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0], Vec2(0.5, 0));
  EXPECT_EQ(c[1], Vec2(10.5, 0));
  EXPECT_EQ(c[2], Vec2(100, 100));
}

TEST(Lloyd, MovesCentresToClusterMeans) {
  const std::vector<Vec2> pts = {{0, 0}, {2, 0}, {10, 0}, {12, 2}};
  const auto c = lloyd(pts, {{1, 5}, {9, 0}});
  EXPECT_EQ(c[0], Vec2(1, 0));
  EXPECT_EQ(c[1], Vec2(11, 1));
  EXPECT_EQ(lloyd(pts, {{1, 5}, {9, 0}}, 0), (std::vector<Vec2>{{1, 5}, {9, 0}}));
}

TEST(AssignToNearest, TiesGoToTheLowerIndex) {
  const auto a = assign_to_nearest({{0, 0}, {3, 0}}, {{-1, 0}, {1, 0}, {3, 0}});
  EXPECT_EQ(a, (std::vector<std::uint32_t>{0, 2}));
}

}  // namespace
}  // namespace swarm
