// The dissertation's directions over 30 replicates (prints the medians beside the text's):
// ch. 3, 4 nests collect more than the CPFA in all three distributions in 12 minutes;
// ch. 5 set 1, each cell with the research code's set for it, the static and dynamic MPFAs'
// median times to 88% are below the CPFA's and the dynamic one's below the static one's in all
// three distributions (and on uniform ones also with this project's evolved sets), central
// delivery beats a CPFA of 28 robots; ch. 7 configuration 1, the DDSA collects more than the
// CPFA.
// ch. 6's scaling slopes take most of an hour: bench/ch6_scaling.sh (docs/RESULTS.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <thread>

#include "orchestrator/batch.hpp"
#include "orchestrator/experiment.hpp"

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
  if (d != scenario::DISTRIBUTION_UNSPECIFIED) {
    s.mutable_resources()->set_distribution(d);
    s.mutable_resources()->clear_clusters();
  }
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

double time88(const RunResult& r) {
  return r.metrics.time_to_fraction_s.value_or(r.metrics.sim_seconds * 10);
}

TEST(Directions, Chapter5StaticAndDynamicDepotsAreFasterThanTheCpfaAndDynamicThanStatic) {
  const Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/ch5-set1.yaml");
  std::printf(
      "ch. 5 set 1, median time to 88%% over %u runs (each cell with the research code's set):\n",
      kReplicates);
  for (auto d : kDistributions) {
    const double cpfa = median_of(s, scenario::CPFA, d, time88);
    const double st = median_of(s, scenario::MPFA_STATIC, d, time88);
    const double dyn = median_of(s, scenario::MPFA_DYNAMIC, d, time88);
    const double gs = median_of(s, scenario::MPFA_GLOBAL_STATIC, d, time88);
    const double gd = median_of(s, scenario::MPFA_GLOBAL_DYNAMIC, d, time88);
    std::printf(
        "  %-20s CPFA %7.1f  static %7.1f  dynamic %7.1f (%.0f%% faster than the CPFA, %+.0f%% vs "
        "static)  global static %7.1f  global dynamic %7.1f\n",
        distribution_name(d).c_str(), cpfa, st, dyn, 100 * (1 - dyn / cpfa), 100 * (1 - dyn / st),
        gs, gd);
    EXPECT_LT(st, cpfa) << distribution_name(d);
    EXPECT_LT(dyn, cpfa) << distribution_name(d);
    EXPECT_LT(dyn, st) << distribution_name(d);
    EXPECT_LT(gd, cpfa) << distribution_name(d);
  }
}

// The dissertation compares each algorithm with its own evolved set (ch. 5.5.2). On uniform
// resources the shipped sets decide the order, so this compares the sets `swarm evolve` found
// for each (scenarios/params/), on placements the GA never saw.
TEST(Directions, Chapter5OnUniformResourcesDynamicDepotsWithTheirEvolvedSetBeatStaticOnes) {
  Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/ch5-set1.yaml");
  s.set_seed(1001);
  auto evolved = [&](const char* algorithm) {
    Scenario e = s;
    *e.mutable_parameters() =
        load_scenario_file(std::string(SWARM_SOURCE_DIR "/scenarios/params/ch5-set1-random-") +
                           algorithm + ".yaml")
            .parameters();
    return e;
  };
  const double st =
      median_of(evolved("mpfa_static"), scenario::MPFA_STATIC, scenario::RANDOM, time88);
  const double dyn =
      median_of(evolved("mpfa_dynamic"), scenario::MPFA_DYNAMIC, scenario::RANDOM, time88);
  std::printf(
      "ch. 5 set 1, random, evolved sets, seeds 1001-%u: static %7.1f  dynamic %7.1f (%+.1f%%)\n",
      1000 + kReplicates, st, dyn, 100 * (dyn / st - 1));
  EXPECT_LT(dyn, st);
}

TEST(Directions, Chapter5CentralDeliveryIsFasterThanACpfaOf28Robots) {
  // The cells of `swarm experiment ch5-set4`: its sets, and the 28 robots' start square.
  const Experiment e = make_experiment("ch5-set4", SWARM_SOURCE_DIR "/scenarios");
  auto cell = [&](scenario::Distribution d, const std::string& series) {
    for (const auto& c : e.cells)
      if (c.series == series && c.scenario.resources().distribution() == d) return c.scenario;
    ADD_FAILURE() << "ch5-set4 has no cell " << series << " on " << distribution_name(d);
    return Scenario{};
  };
  std::printf("ch. 5.7.5, median time to 88%% over %u runs:\n", kReplicates);
  for (auto d : kDistributions) {
    const double cpfa = median_of(cell(d, "cpfa_28"), scenario::CPFA, d, time88);
    const double central = median_of(cell(d, "mpfa_central"), scenario::MPFA_CENTRAL, d, time88);
    std::printf(
        "  %-20s CPFA (28 robots) %7.1f s  MPFA dynamic + central delivery %7.1f s (%.0f%% "
        "faster)\n",
        distribution_name(d).c_str(), cpfa, central, 100 * (1 - central / cpfa));
    EXPECT_LT(central, cpfa) << distribution_name(d);
  }
}

TEST(Directions, Chapter7DdsaCollectsMoreThanTheCpfaWithoutNoise) {
  const Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/ch7-config1.yaml");
  auto collected = [](const RunResult& r) { return double(r.metrics.resources_collected); };
  const double cpfa = median_of(s, scenario::CPFA, scenario::DISTRIBUTION_UNSPECIFIED, collected);
  const double ddsa = median_of(s, scenario::DDSA, scenario::DISTRIBUTION_UNSPECIFIED, collected);
  std::printf(
      "ch. 7 configuration 1 (4 robots, 128 cubes, 20 min), median collected over %u runs: "
      "CPFA %.1f  DDSA %.1f (%+.0f%%; the text's Gazebo runs: +18%%)\n",
      kReplicates, cpfa, ddsa, 100 * (ddsa / cpfa - 1));
  EXPECT_GT(ddsa, cpfa);
}

}  // namespace
}  // namespace swarm::orchestrator
