// The whole engine, for real (Bullet world, controllers, depots, inproc Bus): determinism,
// thread independence, conservation, pheromones stored where the decentralized model says.
#include "orchestrator/engine.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "orchestrator/batch.hpp"
#include "orchestrator/report.hpp"

namespace swarm::orchestrator {
namespace {

Scenario ch5(double seconds) {
  Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/ch5-set1.yaml");
  s.mutable_stop()->set_duration_s(seconds);
  return s;
}

TEST(Engine, SameSeedSameEventLogDifferentSeedDifferentLog) {
  const Scenario s = ch5(120);
  const auto a = run_in_process(s), b = run_in_process(s);
  EXPECT_EQ(a.metrics.event_log_sha256, b.metrics.event_log_sha256);
  EXPECT_EQ(a.metrics.resources_collected, b.metrics.resources_collected);
  EXPECT_GT(a.metrics.resources_collected, 0u);
  Scenario t = s;
  t.set_seed(s.seed() + 1);
  EXPECT_NE(run_in_process(t).metrics.event_log_sha256, a.metrics.event_log_sha256);
}

TEST(Engine, ResultsDoNotDependOnTheThreadCount) {
  Scenario s = ch5(60);
  s.set_replicates(4);
  const auto runs = replicate(s);
  std::vector<std::string> one, two;
  BatchOptions b1;
  b1.threads = 1;
  run_batch(runs, b1, [&](std::size_t i, RunResult& r) {
    EXPECT_EQ(i, one.size());
    one.push_back(r.metrics.event_log_sha256);
  });
  BatchOptions b2;
  b2.threads = 2;
  run_batch(runs, b2,
            [&](std::size_t, RunResult& r) { two.push_back(r.metrics.event_log_sha256); });
  EXPECT_EQ(one, two);
  EXPECT_EQ(std::set<std::string>(one.begin(), one.end()).size(), 4u);  // seeds differ
}

TEST(Engine, EveryDistributionAndAlgorithmConservesResources) {
  for (auto a : {scenario::CPFA, scenario::MPFA_STATIC}) {
    for (auto d : {scenario::RANDOM, scenario::PARTIALLY_CLUSTERED, scenario::CLUSTERED}) {
      Scenario s = ch5(90);
      s.set_algorithm(a);
      s.mutable_resources()->set_distribution(d);
      s.mutable_resources()->clear_clusters();
      const auto r = run_in_process(s);
      EXPECT_EQ(r.metrics.resources_lost, 0u);
      EXPECT_EQ(r.metrics.resources_duplicated, 0u);
      EXPECT_GT(r.metrics.resources_collected, 0u)
          << algorithm_name(a) << " " << distribution_name(d);
      std::uint64_t per_zone = 0;
      for (auto z : r.metrics.collected_per_zone) per_zone += z;
      EXPECT_EQ(per_zone, r.metrics.resources_collected);
    }
  }
  Scenario rep = ch5(60);  // replenishment keeps the count on the ground
  rep.mutable_resources()->set_replenish(true);
  const auto r = run_in_process(rep);
  EXPECT_GT(r.metrics.resources_placed, 384u);  // every pickup placed one new resource
  EXPECT_EQ(r.metrics.resources_lost, 0u);
}

std::vector<std::string> shipped_scenarios() {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(SWARM_SOURCE_DIR "/scenarios"))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

// One test per shipped scenario (each with its own time limit, run in parallel by ctest).
class EveryShippedScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryShippedScenario, RunsAndConservesWithEveryAlgorithm) {
  Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/" + GetParam() + ".yaml");
  s.mutable_stop()->set_duration_s(20);
  // Every algorithm on every shipped scenario (ch. 5 set 1 "works with every algorithm").
  for (int k = 1; k < scenario::Algorithm_descriptor()->value_count(); ++k) {
    const auto a =
        static_cast<scenario::Algorithm>(scenario::Algorithm_descriptor()->value(k)->number());
    s.set_algorithm(a);
    SCOPED_TRACE(GetParam() + " " + algorithm_name(a));
    ASSERT_TRUE(validate(s).empty()) << validate(s)[0];
    const auto r = run_in_process(s);
    EXPECT_EQ(r.metrics.ticks, 640u);
    EXPECT_EQ(r.metrics.resources_lost + r.metrics.resources_duplicated, 0u);
    if (s.resources().replenish()) {  // one new resource per pickup
      EXPECT_GE(r.metrics.resources_placed, s.resources().count());
    } else {
      EXPECT_EQ(r.metrics.resources_placed, s.resources().count());
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Engine, EveryShippedScenario, ::testing::ValuesIn(shipped_scenarios()),
                         [](const auto& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

TEST(Engine, PheromonesLiveAtTheDepotNearestToWhatTheyMark) {
  // Always lay (lambda_lp = 0) and decay slowly: every depot's list is non-trivial. A robot
  // returns to the depot nearest where it found the resource, so each waypoint is stored at
  // the depot nearest to it: information stays local, no central store.
  Scenario s = ch5(300);
  s.mutable_parameters()->set_rate_of_laying_pheromone(0);
  s.mutable_parameters()->set_rate_of_pheromone_decay(0.001);
  const auto r = run_in_process(s);
  std::size_t total = 0;
  for (std::size_t j = 0; j < r.depots.size(); ++j) {
    for (const auto& w : r.depots[j].waypoints) {
      ++total;
      for (std::size_t k = 0; k < r.depots.size(); ++k)
        EXPECT_LE(distance_sq(w.position, r.depots[j].position),
                  distance_sq(w.position, r.depots[k].position) + 1e-9);
    }
  }
  EXPECT_GT(total, 20u);
  EXPECT_GT(r.bus.pheromones, total);
}

TEST(Engine, StopsWhenTheFractionIsCollected) {
  Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/ch5-set1.yaml");
  const auto r = run_in_process(s);
  ASSERT_TRUE(r.metrics.time_to_fraction_s.has_value());
  EXPECT_EQ(r.metrics.resources_collected, 338u);  // ceil(0.88 x 384)
  EXPECT_NEAR(r.metrics.sim_seconds, *r.metrics.time_to_fraction_s, 1.0 / 32 + 1e-9);
}

TEST(Report, JsonCarriesTheDocumentedFields) {
  const auto r = run_in_process(ch5(30));
  const auto j = summary_json(r);
  for (const char* k : {"scenario", "algorithm", "seed", "robots", "depots", "resources_placed",
                        "resources_collected", "sim_seconds", "ticks", "time_to_fraction_s",
                        "collision_s", "search_s", "travel_s", "resources_lost",
                        "resources_duplicated", "event_log_sha256", "wall_s", "robot_ticks_per_s"})
    EXPECT_TRUE(j.contains(k)) << k;
  for (const char* k : {"resources_picked_up", "collected", "collected_count"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["collected_count"], "delivered");  // ch. 5: the code's score rises at a delivery
  EXPECT_EQ(j["collected"], j["resources_collected"]);
  EXPECT_GE(j["resources_picked_up"], j["resources_collected"]);
  EXPECT_TRUE(j["time_to_fraction_s"].is_null());
  EXPECT_EQ(j["ticks"], 960);
  EXPECT_NE(arena_svg(r).find("<svg"), std::string::npos);
  EXPECT_NE(per_minute_csv(r).find("minute,collected,cumulative"), std::string::npos);
}

}  // namespace
}  // namespace swarm::orchestrator
