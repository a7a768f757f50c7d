// Robot-ticks per second of the in-process engine on one core: ch. 5 set 1 (24 robots) and the
// ch. 6 density (4 robots and 25 resources per 25 m^2 region, replenished) at 1,000 and 5,000.
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/scenario.hpp"
#include "orchestrator/engine.hpp"

using namespace swarm;

namespace {

Scenario ch5_set1() {
  Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/ch5-set1.yaml");
  s.mutable_stop()->set_collected_fraction(0);  // a fixed length, so every iteration is equal
  s.mutable_stop()->set_duration_s(600);
  return s;
}

// ch. 6 Set III density: regions of 5 x 5 m with 4 searching robots and a collection zone each,
// 1 resource per m^2 kept constant by replenishment; the rules the ch. 6 scenarios are pinned to,
// or the ch. 5 code's proximity ring (`proximity`), whose sensing this compares.
Scenario ch6_density(std::uint32_t robots, double seconds, bool proximity = false) {
  Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/ch5-set1.yaml");
  auto* rb = s.mutable_robots();
  rb->set_collision_rule(proximity ? scenario::PROXIMITY : scenario::CONE);
  rb->set_search_steps(proximity ? scenario::TIMED : scenario::ON_ARRIVAL);
  rb->set_informed_trip_patience(proximity ? 3 : 0);
  s.clear_parameter_sets();  // the shipped set, as before the per-cell tables
  s.mutable_depots()->set_marker_radius_m(0);
  s.mutable_depots()->set_clear_radius_m(0);
  const std::uint32_t regions = robots / 4;
  const double side = std::sqrt(25.0 * regions);
  s.set_name("ch6-density-" + std::to_string(robots));
  s.mutable_arena()->set_width_m(side);
  s.mutable_arena()->set_height_m(side);
  s.mutable_robots()->set_count(robots);
  s.mutable_depots()->set_count(regions);
  s.mutable_depots()->set_radius_m(0.25);
  auto* r = s.mutable_resources();
  r->set_distribution(scenario::RANDOM);
  r->clear_clusters();
  r->set_count(static_cast<std::uint32_t>(side * side));
  r->set_replenish(true);
  s.mutable_stop()->set_collected_fraction(0);
  s.mutable_stop()->set_duration_s(seconds);
  return s;
}

void run(benchmark::State& state, const Scenario& s) {
  double robot_ticks = 0, loop_s = 0;
  for (auto _ : state) {
    const auto r = orchestrator::run_in_process(s);
    robot_ticks += double(r.robots.size()) * r.metrics.ticks;
    loop_s += r.loop_wall_s;
    benchmark::DoNotOptimize(r.metrics.resources_collected);
  }
  state.counters["robots"] = s.robots().count();
  state.counters["robot_ticks_per_s"] = robot_ticks / loop_s;
  state.counters["us_per_robot_tick"] = 1e6 * loop_s / robot_ticks;
}

void BM_Ch5Set1_24Robots(benchmark::State& state) {
  run(state, ch5_set1());
}
void BM_Ch6Density(benchmark::State& state) {
  run(state, ch6_density(static_cast<std::uint32_t>(state.range(0)), 20));
}
void BM_Ch6DensityProximity(benchmark::State& state) {
  run(state, ch6_density(static_cast<std::uint32_t>(state.range(0)), 20, true));
}

}  // namespace

BENCHMARK(BM_Ch5Set1_24Robots)->Unit(benchmark::kMillisecond)->MinTime(2.0);
// This VM's neighbours make single runs vary by 30% or more: five of each, and read the medians.
BENCHMARK(BM_Ch6Density)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(5000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_Ch6DensityProximity)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK_MAIN();
