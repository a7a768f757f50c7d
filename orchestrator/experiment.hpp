// `swarm experiment NAME`: an experiment set of the dissertation as cells (algorithm x
// distribution x size), all replicates run in parallel, then statistics and plots.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/scenario.hpp"

namespace swarm::orchestrator {

enum class Metric { kTimeToFraction, kCollected };

struct Cell {
  std::string label;   // unique, e.g. "partially_clustered/mpfa_dynamic"
  std::string group;   // cells compared side by side (a distribution, a size, ...)
  std::string series;  // the algorithm (variant), the line of a scaling plot
  double x = 0;        // scaling sets: arena area or swarm size
  Scenario scenario;
};

struct Comparison {
  std::string a, b;  // cell labels; Mann-Whitney U between them
};

struct Experiment {
  std::string name, description, claim;  // claim: the dissertation's figure to hold it against
  Metric metric = Metric::kCollected;
  std::string x_name;  // non-empty: a scaling set (log-log slope of metric vs x per series)
  std::vector<Cell> cells;
  std::vector<Comparison> comparisons;
};

struct ExperimentInfo {
  std::string name, description;
};
const std::vector<ExperimentInfo>& experiments();
// Throws std::invalid_argument for an unknown name; scenarios are read from `scenarios_dir`.
Experiment make_experiment(const std::string& name, const std::string& scenarios_dir);
// Keeps only the cells of the named series (and the comparisons between kept cells); an unknown
// series is std::invalid_argument naming the ones there are.
Experiment only_series(Experiment e, const std::vector<std::string>& series);
// The same experiment with transport.traffic_rules on every solid delivery depot (ch. 6), named
// NAME-traffic so that --resume never mixes its runs with the plain ones.
Experiment with_traffic_rules(Experiment e);

// One of N deterministic shares of an experiment's runs: run i, counting cells in order and
// seeds ascending within each, belongs to shard (i mod N) + 1, so that every shard gets some
// of each cell's (long and short) runs.
struct Shard {
  std::uint32_t index = 1, count = 1;  // K of N, from 1
};
// "K/N" with 1 <= K <= N; std::invalid_argument naming what is wrong.
Shard parse_shard(const std::string& text);

struct ExperimentOptions {
  std::uint32_t replicates = 30;
  std::uint64_t seed = 1;
  unsigned threads = 1;
  bool progress = true;
  std::string out_dir;
  // Runs already in out_dir/runs.csv (same cell and seed) are read, not run again: an
  // interrupted experiment continues, and one of 10 replicates grows to 30 by 20 new runs.
  bool resume = false;
  Shard shard;  // not 1/1: only this shard's runs, into runs.csv and shard.json, no statistics
};

// Runs every cell's replicates and writes into out_dir: runs.csv, summary.csv, tests.csv,
// slopes.csv (scaling sets), boxplot.svg, loglog.svg (scaling sets), per_minute.svg, and
// report.md; returns the report's text. With `resume`, a runs.csv of other columns or of
// another experiment is std::invalid_argument naming the file, and is left as it was.
std::string run_experiment(const Experiment& e, const ExperimentOptions& o);

// The folders of every shard of one sharded experiment into out_dir, with the statistics and
// figures a single run of all its runs writes (summary.csv, tests.csv and slopes.csv byte for
// byte). Replicates and seed come from the shards. std::invalid_argument naming the folder and
// what is wrong: not a shard, another experiment, other cells or scenarios, another binary,
// another number of shards, a shard twice, a run in two shards, a run missing.
std::string merge_experiment(const Experiment& e, ExperimentOptions o,
                             const std::vector<std::string>& shard_dirs);

}  // namespace swarm::orchestrator
