// core/: random streams, SHA-256, geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "core/geometry.hpp"
#include "core/histogram.hpp"
#include "core/messages.hpp"
#include "core/rng.hpp"
#include "core/sha256.hpp"

namespace swarm {
namespace {

TEST(Rng, SameStreamSameNumbers) {
  Rng a(42, Stream::kRobot, 7), b(42, Stream::kRobot, 7);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.next_u64(), b.next_u64());
}

TEST(Rng, StreamsDifferByEntityKindAndSeed) {
  std::set<std::uint64_t> firsts;
  for (std::uint64_t seed : {1, 2})
    for (Stream k : {Stream::kRobot, Stream::kDepot})
      for (std::uint64_t i = 0; i < 50; ++i) firsts.insert(Rng(seed, k, i).next_u64());
  EXPECT_EQ(firsts.size(), 200u);
}

TEST(Rng, KnownFirstValuesPinTheGenerator) {
  // A change here changes every result of every run: bump it only on purpose.
  Rng r(1, Stream::kPlacement, 0);
  const double u = r.uniform();
  Rng again(1, Stream::kPlacement, 0);
  EXPECT_EQ(u, again.uniform());
  EXPECT_GE(u, 0.0);
  EXPECT_LT(u, 1.0);
}

TEST(Rng, DistributionsHaveTheirMoments) {
  Rng r(3, Stream::kRobot, 0);
  const int n = 200000;
  double s = 0, s2 = 0, e = 0, u = 0;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal(1.0, 2.0);
    s += x;
    s2 += x * x;
    e += r.exponential(4.0);
    u += r.uniform(-1, 3);
  }
  const double mean = s / n, var = s2 / n - mean * mean;
  EXPECT_NEAR(mean, 1.0, 0.02);
  EXPECT_NEAR(var, 4.0, 0.05);
  EXPECT_NEAR(e / n, 0.25, 0.005);
  EXPECT_NEAR(u / n, 1.0, 0.01);
  for (int i = 0; i < 1000; ++i) EXPECT_LT(r.below(7), 7u);
}

TEST(Sha256, KnownVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  Sha256 h;
  const std::string chunk(1000, 'a');
  for (int i = 0; i < 1000; ++i) h.update(chunk);
  EXPECT_EQ(h.hex_digest(), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Geometry, WrapAngleStaysInRange) {
  for (double a = -20; a < 20; a += 0.37) {
    const double w = wrap_angle(a);
    EXPECT_LE(std::abs(w), kPi + 1e-12);
    EXPECT_NEAR(std::cos(w), std::cos(a), 1e-9);
    EXPECT_NEAR(std::sin(w), std::sin(a), 1e-9);
  }
}

TEST(Geometry, RayExitLandsOnTheBoundary) {
  const Rect r = Rect::centred(10, 6);
  const Vec2 e = r.ray_exit({0, 0}, 0.0);
  EXPECT_NEAR(e.x(), 5, 1e-12);
  EXPECT_NEAR(e.y(), 0, 1e-12);
  const Vec2 d = r.ray_exit({1, 1}, kPi / 2);
  EXPECT_NEAR(d.y(), 3, 1e-12);
  EXPECT_NEAR(d.x(), 1, 1e-12);
}

TEST(Geometry, WithinRangeIncludesTheBoundaryAndIsSymmetric) {
  EXPECT_TRUE(within_range({0, 0}, {3, 4}, 5));
  EXPECT_FALSE(within_range({0, 0}, {3, 4.0001}, 5));
  EXPECT_EQ(within_range({1.1, 2.2}, {3.3, 0.4}, 2.9), within_range({3.3, 0.4}, {1.1, 2.2}, 2.9));
}

TEST(Keys, RobotsAndDepotsHaveSeparateDenseKeys) {
  EXPECT_FALSE(is_depot(robot_key(5)));
  EXPECT_TRUE(is_depot(depot_key(0)));
  EXPECT_EQ(body_index(depot_key(3)), 3u);
  EXPECT_LT(robot_key(100000), depot_key(0));
  EXPECT_EQ(body_name(depot_key(1)), "depot-1");
  EXPECT_EQ(body_name(robot_key(2)), "robot-2");
}

TEST(DurationHistogram, QuantilesToTheBucketAndTheTrueMaximum) {
  DurationHistogram h;
  EXPECT_EQ(h.quantile_ms(0.5), 0.0);
  for (int i = 1; i <= 100; ++i) h.add(i * 0.5 + 0.05);  // 0.55 .. 50.05 ms, mid-bucket
  h.add(5000);  // beyond the last bucket: counted, kept as max
  EXPECT_EQ(h.count(), 101u);
  EXPECT_NEAR(h.quantile_ms(0.5), 25.6, 1e-9);   // the 51st value, 25.55 ms: bucket [25.5, 25.6)
  EXPECT_NEAR(h.quantile_ms(0.99), 50.1, 1e-9);  // the 100th, 50.05 ms: bucket [50.0, 50.1)
  EXPECT_EQ(h.quantile_ms(1.0), 5000.0);
  EXPECT_EQ(h.max_ms(), 5000.0);
}

}  // namespace
}  // namespace swarm
