// An experiment's runs.csv: one row per run (experiment, cell, group, series, x, metric, the
// collection per minute, then the run's summary fields), read back by --resume and --merge.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace swarm::orchestrator {

// The header line, ending in a newline.
std::string runs_csv_header();

// What a runs.csv holds: its lines, and for each (cell, seed) the metric and per-minute counts.
struct RunsCsv {
  std::vector<std::string> lines;  // every data line, verbatim: resuming loses nothing
  struct Run {
    double value = 0;
    std::vector<double> per_minute;
  };
  std::map<std::pair<std::string, std::uint64_t>, Run> runs;
  std::map<std::pair<std::string, std::uint64_t>, std::size_t> line_of;  // index into lines
};

// Reads `path` (nothing there: empty). Throws std::invalid_argument naming the file and line
// when its columns are not this version's, or a row is of another experiment or no run row.
RunsCsv read_runs_csv(const std::filesystem::path& path, const std::string& experiment);

// The decimal form of `v` that reads back bit for bit.
std::string exact(double v);

}  // namespace swarm::orchestrator
