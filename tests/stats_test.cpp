// The statistics and the experiment runner: known values, and a small experiment's files.
#include "orchestrator/stats.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "orchestrator/experiment.hpp"

namespace swarm::orchestrator {
namespace {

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
  std::vector<Cell> small;
  for (auto& c : e.cells)
    if (c.group == "r4" || c.group == "r16") {
      c.scenario.mutable_stop()->set_duration_s(120);
      small.push_back(c);
    }
  e.cells = small;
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
  std::vector<Cell> cells;
  for (auto& c : e.cells)
    if (c.group == "r4" && (c.series == "MPFA" || c.series == "MPFA_T*")) {
      c.scenario.mutable_stop()->set_duration_s(120);
      cells.push_back(c);
    }
  e.cells = cells;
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
