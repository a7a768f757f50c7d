// The statistics and the experiment runner: known values, and a small experiment's files.
#include "orchestrator/stats.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <sstream>

#include "orchestrator/experiment.hpp"

namespace swarm::orchestrator {
namespace {

// The cells `keep` accepts, each stopped after `duration_s`: an experiment small enough to run.
std::vector<Cell> short_cells(const Experiment& e, const std::function<bool(const Cell&)>& keep,
                              double duration_s) {
  std::vector<Cell> out;
  for (Cell c : e.cells)
    if (keep(c)) {
      c.scenario.mutable_stop()->set_duration_s(duration_s);
      out.push_back(c);
    }
  return out;
}

TEST(Stats, QuartilesAndNotchesOfAKnownSample) {
  const BoxStats b = box_stats({7, 1, 3, 5, 9});
  EXPECT_DOUBLE_EQ(b.median, 5);
  EXPECT_DOUBLE_EQ(b.q1, 3);
  EXPECT_DOUBLE_EQ(b.q3, 7);
  EXPECT_NEAR(b.notch_high - b.median, 1.57 * 4 / std::sqrt(5.0), 1e-12);
  EXPECT_DOUBLE_EQ(box_stats({1, 2, 3, 4}).median, 2.5);
}

TEST(Stats, MannWhitneyMatchesTheNormalApproximation) {
  // Fully separated samples of 5: U = 0, z = (12.5 - 0.5) / sqrt(25 x 11 / 12), p = 0.0122.
  const auto r = mann_whitney({1, 2, 3, 4, 5}, {6, 7, 8, 9, 10});
  EXPECT_DOUBLE_EQ(r.u, 0);
  EXPECT_NEAR(r.z, -12.0 / std::sqrt(25.0 * 11 / 12), 1e-12);
  EXPECT_NEAR(r.p, 0.01219, 1e-4);
  // Identical samples: no evidence at all; ties are corrected for.
  EXPECT_NEAR(mann_whitney({3, 3, 4, 4}, {3, 3, 4, 4}).p, 1.0, 1e-12);
  EXPECT_GT(mann_whitney({1, 2, 3}, {1.5, 2.5, 3.5}).p, 0.3);
}

TEST(Stats, LeastSquaresRecoversAPowerLaw) {
  std::vector<double> x, y;
  for (double a : {4.0, 16.0, 64.0, 256.0}) {
    x.push_back(std::log2(a));
    y.push_back(std::log2(3.0 * std::pow(a, 0.86)));
  }
  const Fit f = least_squares(x, y);
  EXPECT_NEAR(f.slope, 0.86, 1e-12);
  EXPECT_NEAR(f.intercept, std::log2(3.0), 1e-12);
  EXPECT_NEAR(f.r2, 1.0, 1e-12);
}

TEST(Experiment, EveryListedExperimentBuildsValidCells) {
  for (const auto& info : experiments()) {
    const Experiment e = make_experiment(info.name, SWARM_SOURCE_DIR "/scenarios");
    EXPECT_FALSE(e.cells.empty()) << info.name;
    EXPECT_FALSE(e.comparisons.empty()) << info.name;
    for (const auto& c : e.cells) EXPECT_TRUE(validate(c.scenario).empty()) << c.label;
  }
  EXPECT_THROW(make_experiment("ch9", SWARM_SOURCE_DIR "/scenarios"), std::invalid_argument);
}

TEST(Experiment, WritesRunsStatisticsTestsAndPlots) {
  Experiment e = make_experiment("ch6-set3", SWARM_SOURCE_DIR "/scenarios");
  // Only the two smallest sizes, for 2 minutes: enough to check every output.
  e.cells = short_cells(
      e, [](const Cell& c) { return c.group == "r4" || c.group == "r16"; }, 120);
  std::vector<Comparison> cmp;
  for (const auto& c : e.comparisons)
    if (c.a.rfind("r4/", 0) == 0 || c.a.rfind("r16/", 0) == 0) cmp.push_back(c);
  e.comparisons = cmp;
  ExperimentOptions o;
  o.replicates = 2;
  o.threads = 2;
  o.progress = false;
  o.out_dir = (std::filesystem::temp_directory_path() / "swarm-experiment-test").string();
  const std::string report = run_experiment(e, o);
  for (const char* f : {"runs.csv", "summary.csv", "tests.csv", "slopes.csv", "boxplot.svg",
                        "loglog.svg", "per_minute.svg", "report.md"})
    EXPECT_TRUE(std::filesystem::file_size(std::filesystem::path(o.out_dir) / f) > 0) << f;
  std::ifstream runs(std::filesystem::path(o.out_dir) / "runs.csv");
  std::size_t lines = 0;
  for (std::string l; std::getline(runs, l);) ++lines;
  EXPECT_EQ(lines, 1 + e.cells.size() * 2);
  EXPECT_NE(report.find("log-log slope"), std::string::npos);
  std::filesystem::remove_all(o.out_dir);
}

// Chapter 3's cells count collection as its code did (every target off the ground): the
// experiment's metric is each run's resources_picked_up, and the report says so. Cells that
// count otherwise cannot make one figure.
TEST(Experiment, TheMetricIsTheScenariosCountOfCollectedAndCellsCountAlike) {
  namespace fs = std::filesystem;
  Experiment e = make_experiment("ch3", SWARM_SOURCE_DIR "/scenarios");
  e.cells = short_cells(
      e, [](const Cell& c) { return c.label == "random/cpfa" || c.label == "random/mpfa_8"; }, 60);
  ASSERT_EQ(e.cells.size(), 2u);
  e.comparisons = {{"random/mpfa_8", "random/cpfa"}};
  ExperimentOptions o;
  o.replicates = 2;
  o.threads = 2;
  o.progress = false;
  o.out_dir = (fs::temp_directory_path() / "swarm-experiment-count-test").string();
  const std::string report = run_experiment(e, o);
  EXPECT_NE(report.find("median collected (picked up)"), std::string::npos) << report;
  const auto fields = [](const std::string& line) {
    std::vector<std::string> f;
    std::istringstream in(line);
    for (std::string v; std::getline(in, v, ',');) f.push_back(v);
    return f;
  };
  std::ifstream runs(fs::path(o.out_dir) / "runs.csv");
  std::string header, row;
  std::getline(runs, header);
  const std::vector<std::string> names = fields(header);
  const auto col = [&](const std::string& n) {
    return std::find(names.begin(), names.end(), n) - names.begin();
  };
  int rows = 0, carried = 0;
  while (std::getline(runs, row)) {
    const std::vector<std::string> f = fields(row);
    ASSERT_GT(f.size(), static_cast<std::size_t>(col("resources_picked_up"))) << row;
    EXPECT_EQ(std::stod(f[col("metric")]), std::stod(f[col("resources_picked_up")])) << row;
    carried += std::stoi(f[col("resources_picked_up")]) > std::stoi(f[col("resources_collected")]);
    ++rows;
  }
  EXPECT_EQ(rows, 4);
  EXPECT_GT(carried, 0);  // some run ends with a target carried: the counts differ there
  fs::remove_all(o.out_dir);

  const fs::path dir = fs::temp_directory_path() / "swarm-experiment-count-scenarios";
  fs::remove_all(dir);
  fs::copy(SWARM_SOURCE_DIR "/scenarios", dir, fs::copy_options::recursive);
  std::ifstream in(dir / "ch3-mpfa-8nests.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const auto at = text.find("collected: picked_up");
  ASSERT_NE(at, std::string::npos);
  std::ofstream(dir / "ch3-mpfa-8nests.yaml") << text.replace(at, 20, "collected: delivered");
  try {
    make_experiment("ch3", dir.string());
    ADD_FAILURE() << "cells counting differently made one experiment";
  } catch (const std::invalid_argument& x) {
    EXPECT_NE(std::string(x.what()).find("metrics.collected"), std::string::npos) << x.what();
  }
  fs::remove_all(dir);
}

TEST(Experiment, OnlySeriesKeepsThoseCellsAndTheirComparisons) {
  const Experiment all = make_experiment("ch6-set2", SWARM_SOURCE_DIR "/scenarios");
  const Experiment ideal = only_series(all, {"MPFA*", "MPFA_T*"});
  ASSERT_EQ(ideal.cells.size(), all.cells.size() / 2);
  for (const auto& c : ideal.cells)
    EXPECT_TRUE(c.series == "MPFA*" || c.series == "MPFA_T*") << c.label;
  ASSERT_FALSE(ideal.comparisons.empty());
  for (const auto& c : ideal.comparisons) EXPECT_NE(c.a.find('*'), std::string::npos) << c.a;
  try {
    only_series(all, {"MPFA**"});
    ADD_FAILURE() << "an unknown series must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("MPFA**"), std::string::npos) << e.what();
  }
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Two 2-minute cells of Set III, for the --resume tests.
Experiment two_small_cells() {
  Experiment e = make_experiment("ch6-set3", SWARM_SOURCE_DIR "/scenarios");
  e.cells = short_cells(
      e,
      [](const Cell& c) {
        return c.group == "r4" && (c.series == "MPFA" || c.series == "MPFA_T*");
      },
      120);
  e.comparisons = {{"r4/MPFA", "r4/MPFA_T*"}};
  return e;
}

// Growing 2 replicates to 3 with --resume runs only the third and gives the statistics, tests and
// plots of 3 replicates run at once.
TEST(Experiment, ResumeRunsOnlyTheMissingReplicates) {
  const Experiment e = two_small_cells();
  const auto tmp = std::filesystem::temp_directory_path();
  ExperimentOptions o;
  o.threads = 2;
  o.progress = false;
  o.replicates = 3;
  o.out_dir = (tmp / "swarm-resume-once").string();
  run_experiment(e, o);
  o.replicates = 2;
  o.out_dir = (tmp / "swarm-resume-grown").string();
  run_experiment(e, o);
  o.replicates = 3;
  o.resume = true;
  const std::string report = run_experiment(e, o);
  EXPECT_NE(report.find("2 runs in"), std::string::npos) << report;
  EXPECT_NE(report.find("4 more read from an earlier runs.csv"), std::string::npos) << report;
  for (const char* f : {"summary.csv", "tests.csv", "slopes.csv", "per_minute.svg", "boxplot.svg"})
    EXPECT_EQ(slurp(tmp / "swarm-resume-once" / f), slurp(tmp / "swarm-resume-grown" / f)) << f;
  std::ifstream runs(tmp / "swarm-resume-grown" / "runs.csv");
  std::size_t lines = 0;
  for (std::string l; std::getline(runs, l);) ++lines;
  EXPECT_EQ(lines, 1u + 2 * 3);
  std::filesystem::remove_all(tmp / "swarm-resume-once");
  std::filesystem::remove_all(tmp / "swarm-resume-grown");
}

// The resumed figures are the file's: a row changed by hand shows in the statistics, and a file of
// other columns is refused, named, and left as it was.
TEST(Experiment, ResumeReadsTheFileAndRefusesAForeignOne) {
  const Experiment e = two_small_cells();
  const auto dir = std::filesystem::temp_directory_path() / "swarm-resume-read";
  ExperimentOptions o;
  o.threads = 2;
  o.progress = false;
  o.replicates = 1;
  o.out_dir = dir.string();
  run_experiment(e, o);
  std::string csv = slurp(dir / "runs.csv");
  const auto row = csv.find("\nch6-set3,r4/MPFA,");
  ASSERT_NE(row, std::string::npos) << csv;
  // Replace the metric (6th column) of the r4/MPFA row with 12345.
  std::size_t at = row + 1;
  for (int k = 0; k < 5; ++k) at = csv.find(',', at) + 1;
  csv.replace(at, csv.find(',', at) - at, "12345");
  std::ofstream(dir / "runs.csv") << csv;
  o.resume = true;
  const std::string report = run_experiment(e, o);
  EXPECT_NE(report.find("0 runs in"), std::string::npos) << report;
  EXPECT_NE(slurp(dir / "summary.csv").find("r4/MPFA,r4,MPFA,100,1,12345,"), std::string::npos)
      << slurp(dir / "summary.csv");

  const std::string foreign = "cell,seed,collected\nr4/MPFA,1,400\n";
  std::ofstream(dir / "runs.csv") << foreign;
  try {
    run_experiment(e, o);
    ADD_FAILURE() << "a runs.csv of other columns must be refused";
  } catch (const std::invalid_argument& err) {
    EXPECT_NE(std::string(err.what()).find((dir / "runs.csv").string()), std::string::npos)
        << err.what();
  }
  EXPECT_EQ(slurp(dir / "runs.csv"), foreign);
  std::filesystem::remove_all(dir);
}

// A run that collects nothing has no logarithm: the slope leaves it out and the report says so.
TEST(Experiment, SlopesSayWhichRunsCollectedNothing) {
  Experiment e = make_experiment("ch6-set3", SWARM_SOURCE_DIR "/scenarios");
  std::vector<Cell> cells;
  for (auto& c : e.cells) {
    if (c.series != "MPFA_T*") continue;
    if (c.group == "r4")
      c.scenario.mutable_stop()->set_duration_s(120);
    else if (c.group == "r16")
      c.scenario.mutable_stop()->set_duration_s(600);  // loads reach the centre
    else if (c.group == "r64")
      c.scenario.mutable_stop()->set_duration_s(1);  // nothing reaches the centre
    else
      continue;
    cells.push_back(c);
  }
  ASSERT_EQ(cells.size(), 3u);
  e.cells = cells;
  e.comparisons.clear();
  ExperimentOptions o;
  o.replicates = 2;
  o.threads = 2;
  o.progress = false;
  o.out_dir = (std::filesystem::temp_directory_path() / "swarm-experiment-zeros").string();
  const std::string report = run_experiment(e, o);
  EXPECT_NE(report.find("| 4 | 2 (2 of r64) |"), std::string::npos) << report;
  std::ifstream slopes(std::filesystem::path(o.out_dir) / "slopes.csv");
  std::string header, row;
  std::getline(slopes, header);
  std::getline(slopes, row);
  EXPECT_EQ(header, "series,slope,intercept,r2,n,left_out");
  EXPECT_EQ(row.substr(row.rfind(',') + 1), "2");
  std::filesystem::remove_all(o.out_dir);
}

}  // namespace
}  // namespace swarm::orchestrator

namespace swarm::orchestrator {
namespace {

// Set III at 4 and 16 regions, MPFA and MPFA_T*, for a minute: a scaling set (slopes) in
// seconds.
Experiment small_scaling_set() {
  Experiment e = make_experiment("ch6-set3", SWARM_SOURCE_DIR "/scenarios");
  e = only_series(e, {"MPFA", "MPFA_T*"});
  e.cells = short_cells(
      e, [](const Cell& c) { return c.group == "r4" || c.group == "r16"; }, 60);
  e.comparisons = {{"r4/MPFA", "r4/MPFA_T*"}, {"r16/MPFA", "r16/MPFA_T*"}};
  return e;
}

struct Shards {
  std::filesystem::path root =
      std::filesystem::temp_directory_path() / ("swarm-shards-" + std::to_string(::getpid()));
  std::vector<std::string> dirs;  // shard 1, 2, 3

  explicit Shards(const Experiment& e) {
    for (std::uint32_t k = 1; k <= 3; ++k) {
      ExperimentOptions o;
      o.replicates = 3;
      o.progress = false;
      o.shard = {k, 3};
      o.out_dir = (root / ("shard-" + std::to_string(k))).string();
      const std::string report = run_experiment(e, o);
      EXPECT_NE(report.find("shard " + std::to_string(k) + " of 3"), std::string::npos);
      EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(o.out_dir) / "summary.csv"));
      dirs.push_back(o.out_dir);
    }
  }
  ~Shards() { std::filesystem::remove_all(root); }
  std::string merge(const Experiment& e, const std::vector<std::string>& which) const {
    ExperimentOptions o;
    o.progress = false;
    o.out_dir = (root / "merged").string();
    return merge_experiment(e, o, which);
  }
};

// Three shards (run one after another) merged give the statistics of one run on two threads,
// byte for byte: the statistics count runs in a fixed order, not in the order they ended.
TEST(ExperimentShards, MergedShardsEqualOneRun) {
  const Experiment e = small_scaling_set();
  const Shards shards(e);
  ExperimentOptions o;
  o.replicates = 3;
  o.threads = 2;
  o.progress = false;
  o.out_dir = (shards.root / "one").string();
  run_experiment(e, o);
  const std::string report = shards.merge(e, {shards.dirs[2], shards.dirs[0], shards.dirs[1]});
  EXPECT_NE(report.find("12 runs merged from 3 shards"), std::string::npos) << report;
  for (const char* f : {"summary.csv", "tests.csv", "slopes.csv"})
    EXPECT_EQ(slurp(shards.root / "one" / f), slurp(shards.root / "merged" / f)) << f;
  std::size_t rows = 0;
  std::ifstream runs(shards.root / "merged" / "runs.csv");
  for (std::string l; std::getline(runs, l);) ++rows;
  EXPECT_EQ(rows, 1u + 12);
}

std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}

// A merge refuses, by name, a shard given twice, a missing shard, a run in two shards, a shard
// of another binary, of other scenarios or of other cells; and --shard must be K/N.
TEST(ExperimentShards, MergeRefusesOverlapsGapsAndForeignShards) {
  const Experiment e = small_scaling_set();
  const Shards s(e);
  const auto& d = s.dirs;
  auto refused = [&](const std::vector<std::string>& which, const Experiment& ex = {}) {
    return refusal([&] { s.merge(ex.cells.empty() ? e : ex, which); });
  };
  EXPECT_NE(refused({d[0], d[1], d[1], d[2]}).find("are both shard 2 of 3"), std::string::npos);
  EXPECT_NE(refused({d[0], d[2]}).find("shard 2 of 3 is missing"), std::string::npos);
  Experiment longer = e;
  longer.cells[0].scenario.mutable_stop()->set_duration_s(61);
  EXPECT_NE(refused(d, longer).find("ran other scenarios"), std::string::npos);
  EXPECT_NE(refused(d, only_series(e, {"MPFA"})).find("other cells"), std::string::npos);
  // A run of shard 1 copied into shard 2.
  std::ifstream first(std::filesystem::path(d[0]) / "runs.csv");
  std::string row;
  std::getline(first, row);  // the header
  std::getline(first, row);
  std::ofstream(std::filesystem::path(d[1]) / "runs.csv", std::ios::app) << row << "\n";
  EXPECT_NE(refused(d).find("is in both " + d[0] + " and " + d[1]), std::string::npos)
      << refused(d);
  std::string manifest = slurp(std::filesystem::path(d[2]) / "shard.json");
  const auto at = manifest.find("\"binary_sha256\": \"") + 18;
  manifest.replace(at, 4, "0000");
  std::ofstream(std::filesystem::path(d[2]) / "shard.json") << manifest;
  EXPECT_NE(refused(d).find(d[2] + " was run by another swarm binary"), std::string::npos)
      << refused(d);
  for (const char* bad : {"0/3", "4/3", "2", "a/b", "1/3x"})
    EXPECT_NE(refusal([&] { parse_shard(bad); }).find("K/N"), std::string::npos) << bad;
  EXPECT_EQ(parse_shard("2/8").index, 2u);
}

}  // namespace
}  // namespace swarm::orchestrator
