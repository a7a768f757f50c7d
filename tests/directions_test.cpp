// The dissertation's directions over 30 replicates (prints the medians beside the text's):
// ch. 3, 4 nests collect more than the CPFA in all three distributions in 12 minutes;
// ch. 5 set 1, the static MPFA's median time to 88% is below the CPFA's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <thread>

#include "orchestrator/batch.hpp"

namespace swarm::orchestrator {
namespace {

constexpr std::uint32_t kReplicates = 30;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t k = v.size() / 2;
  return v.size() % 2 ? v[k] : (v[k - 1] + v[k]) / 2;
}

// Median of `metric` over the replicates of `s` run as `algorithm` on `distribution`.
template <class F>
double median_of(Scenario s, scenario::Algorithm a, scenario::Distribution d, F metric) {
  s.set_algorithm(a);
  s.mutable_resources()->set_distribution(d);
  s.mutable_resources()->clear_clusters();
  s.set_replicates(kReplicates);
  std::vector<double> values;
  BatchOptions b;
  b.threads = std::max(2u, std::thread::hardware_concurrency());
  run_batch(replicate(s), b, [&](std::size_t, RunResult& r) {
    EXPECT_EQ(r.metrics.resources_lost, 0u);
    EXPECT_EQ(r.metrics.resources_duplicated, 0u);
    values.push_back(metric(r));
  });
  return median(values);
}

const scenario::Distribution kDistributions[] = {scenario::RANDOM, scenario::PARTIALLY_CLUSTERED,
                                                 scenario::CLUSTERED};

TEST(Directions, Chapter3FourNestsCollectMoreThanTheCpfa) {
  const Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/ch3-mpfa.yaml");
  auto collected = [](const RunResult& r) { return double(r.metrics.resources_collected); };
  std::printf("ch. 3 (12 min, 24 robots, 256 resources), median collected over %u runs:\n",
              kReplicates);
  for (auto d : kDistributions) {
    const double cpfa = median_of(s, scenario::CPFA, d, collected);
    const double mpfa = median_of(s, scenario::MPFA_STATIC, d, collected);
    std::printf("  %-20s CPFA %6.1f  MPFA 4 nests %6.1f  (%+.0f%%)\n", distribution_name(d).c_str(),
                cpfa, mpfa, 100 * (mpfa / cpfa - 1));
    EXPECT_GT(mpfa, cpfa) << distribution_name(d);
  }
}

TEST(Directions, Chapter5StaticMpfaIsFasterThanTheCpfa) {
  const Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/ch5-set1.yaml");
  auto time88 = [](const RunResult& r) {
    return r.metrics.time_to_fraction_s.value_or(r.metrics.sim_seconds * 10);
  };
  std::printf("ch. 5 set 1 (24 robots, 384 resources), median time to 88%% over %u runs:\n",
              kReplicates);
  for (auto d : kDistributions) {
    const double cpfa = median_of(s, scenario::CPFA, d, time88);
    const double mpfa = median_of(s, scenario::MPFA_STATIC, d, time88);
    std::printf("  %-20s CPFA %7.1f s  MPFA static %7.1f s  (%.0f%% faster)\n",
                distribution_name(d).c_str(), cpfa, mpfa, 100 * (1 - mpfa / cpfa));
    EXPECT_LT(mpfa, cpfa) << distribution_name(d);
  }
}

}  // namespace
}  // namespace swarm::orchestrator
