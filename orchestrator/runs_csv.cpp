#include "orchestrator/runs_csv.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "orchestrator/report.hpp"

namespace swarm::orchestrator {
namespace fs = std::filesystem;

namespace {

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, sep)) out.push_back(field);
  if (!line.empty() && line.back() == sep) out.emplace_back();
  return out;
}

// The seed field of a row, if it is a number.
std::optional<std::uint64_t> seed_of(const std::vector<std::string>& f, std::ptrdiff_t col) {
  if (col < 0 || static_cast<std::size_t>(col) >= f.size()) return std::nullopt;
  try {
    return std::stoull(f[col]);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// The metric and the per-minute counts of a row; false when they are not numbers.
bool parse_run(const std::vector<std::string>& f, RunsCsv::Run& r) {
  try {
    r.value = std::stod(f[5]);
    for (const auto& m : split(f[6], ' '))
      if (!m.empty()) r.per_minute.push_back(std::stod(m));
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

std::string runs_csv_header() {
  return "experiment,cell,group,series,x,metric,collected_per_minute," + csv_header();
}

RunsCsv read_runs_csv(const fs::path& path, const std::string& experiment) {
  const std::string header = runs_csv_header();
  RunsCsv out;
  std::ifstream in(path);
  if (!in) return out;  // nothing to resume: every run is new
  std::string first;
  std::getline(in, first);
  if (first + "\n" != header)
    throw std::invalid_argument(path.string() +
                                " has other columns than this version writes; move it away, "
                                "or run without --resume");
  const auto names = split(header.substr(0, header.size() - 1), ',');
  const auto seed_col = std::find(names.begin(), names.end(), "seed") - names.begin();
  std::size_t n = 1;
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (line.empty()) continue;
    const auto f = split(line, ',');
    if (!f.empty() && f[0] != experiment)
      throw std::invalid_argument(path.string() + " line " + std::to_string(n) + " is a run of " +
                                  f[0] + ", not of " + experiment +
                                  "; resume into that experiment's own folder");
    const auto seed = seed_of(f, seed_col);
    RunsCsv::Run r;
    if (f.size() != names.size() || !seed || !parse_run(f, r))
      throw std::invalid_argument(path.string() + " line " + std::to_string(n) +
                                  " is not a run row (" + std::to_string(f.size()) + " of " +
                                  std::to_string(names.size()) + " columns)");
    const auto key = std::make_pair(f[1], *seed);
    if (!out.runs.emplace(key, std::move(r)).second)
      throw std::invalid_argument(path.string() + " line " + std::to_string(n) + ": " + f[1] +
                                  " seed " + std::to_string(*seed) + " again");
    out.line_of[key] = out.lines.size();
    out.lines.push_back(line);
  }
  return out;
}

std::string exact(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);  // read back bit for bit by --resume
  return b;
}

}  // namespace swarm::orchestrator
