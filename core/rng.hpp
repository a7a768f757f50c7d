// Seeded random streams: every entity draws from its own stream derived from (seed, kind, index).
#pragma once

#include <cstdint>

namespace swarm {

// Which part of a run a stream belongs to; part of the stream's identity, never reordered.
enum class Stream : std::uint64_t {
  kPlacement = 1,   // resource placement, once per run
  kRobot = 2,       // one per robot controller
  kDepot = 3,       // one per depot
  kWorldNoise = 4,  // one per robot: the world's odometry error (ch. 5.6.1)
  kReplenish = 5,   // new resources placed after pickups
  kEvolution = 6,   // the genetic algorithm
  kOracle = 7,      // global k-means seeding (mpfa_global_* only)
  kStart = 8,       // robot start places in squares (robots.start_square_m), once per run
};

// xoshiro256** seeded through splitmix64; distributions are written here, not taken from
// <random>, so that a seed gives the same numbers with any standard library.
class Rng {
 public:
  Rng(std::uint64_t seed, Stream kind, std::uint64_t index);
  explicit Rng(std::uint64_t raw_seed);

  std::uint64_t next_u64();
  double uniform();                      // [0, 1)
  double uniform(double lo, double hi);  // [lo, hi)
  std::uint64_t below(std::uint64_t n);  // [0, n), unbiased
  double normal(double mean, double sd);
  double exponential(double rate);

 private:
  std::uint64_t s_[4];
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace swarm
