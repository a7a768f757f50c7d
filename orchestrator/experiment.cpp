// The experiment table, the batch over its cells, and the CSV, statistics, plots and report.
#include "orchestrator/experiment.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "orchestrator/batch.hpp"
#include "orchestrator/experiment_shards.hpp"
#include "orchestrator/report.hpp"
#include "orchestrator/runs_csv.hpp"
#include "orchestrator/stats.hpp"

namespace swarm::orchestrator {
namespace fs = std::filesystem;

namespace {

const scenario::Distribution kThree[] = {scenario::RANDOM, scenario::PARTIALLY_CLUSTERED,
                                         scenario::CLUSTERED};
const scenario::Algorithm kCh5[] = {scenario::CPFA, scenario::MPFA_STATIC, scenario::MPFA_DYNAMIC,
                                    scenario::MPFA_GLOBAL_STATIC, scenario::MPFA_GLOBAL_DYNAMIC};

Scenario file(const std::string& dir, const std::string& name) {
  return load_scenario_file((fs::path(dir) / (name + ".yaml")).string());
}

// ch. 5 sets 2-4 take the research code's sets of their own experiments (params/ch5-setN/).
Scenario with_table(Scenario s, const std::string& dir, const std::string& table) {
  load_parameter_table(s, (fs::path(dir) / "params" / table).string());
  return s;
}

Scenario with(Scenario s, scenario::Algorithm a,
              scenario::Distribution d = scenario::DISTRIBUTION_UNSPECIFIED) {
  s.set_algorithm(a);
  if (d != scenario::DISTRIBUTION_UNSPECIFIED) {
    s.mutable_resources()->set_distribution(d);
    s.mutable_resources()->clear_clusters();
  }
  return s;
}

void add(Experiment& e, const std::string& group, const std::string& series, const Scenario& s,
         double x = 0) {
  e.cells.push_back({group + "/" + series, group, series, x, s});
}

// ch. 5 sets: five algorithms per distribution; the MPFA_dynamic is compared with each.
void ch5_cells(Experiment& e, const Scenario& base, const std::string& prefix = "") {
  for (auto d : kThree) {
    const std::string g = prefix + distribution_name(d);
    for (auto a : kCh5) add(e, g, algorithm_name(a), with(base, a, d));
    for (auto a : kCh5)
      if (a != scenario::MPFA_DYNAMIC)
        e.comparisons.push_back({g + "/mpfa_dynamic", g + "/" + algorithm_name(a)});
  }
}

void ch6_cells(Experiment& e, const std::string& dir, int set, const std::vector<int>& regions) {
  e.metric = Metric::kCollected;
  e.x_name = "arena_m2";
  const char* variants[][2] = {{"mpfa_explosion", "MPFA"},
                               {"mpfa_t", "MPFA_T"},
                               {"mpfa_explosion", "MPFA*"},
                               {"mpfa_t", "MPFA_T*"}};
  for (int r : regions) {
    const Scenario s = file(dir, "ch6-set" + std::to_string(set) + "-r" + std::to_string(r));
    const std::string g = "r" + std::to_string(r);
    for (int v = 0; v < 4; ++v) {
      Scenario t = with(s, *parse_algorithm(variants[v][0]));
      t.mutable_transport()->set_ideal(v >= 2);
      add(e, g, variants[v][1], t, s.arena().width_m() * s.arena().height_m());
    }
    e.comparisons.push_back({g + "/MPFA_T", g + "/MPFA"});
    e.comparisons.push_back({g + "/MPFA_T*", g + "/MPFA*"});
  }
}

// Distinct values of a cell field, in the order the cells first use them.
template <class Field>
std::vector<std::string> distinct(const Experiment& e, Field field) {
  std::vector<std::string> out;
  for (const auto& c : e.cells)
    if (std::find(out.begin(), out.end(), c.*field) == out.end()) out.push_back(c.*field);
  return out;
}
}  // namespace

Experiment only_series(Experiment e, const std::vector<std::string>& series) {
  const std::vector<std::string> known = distinct(e, &Cell::series);
  for (const auto& s : series)
    if (std::find(known.begin(), known.end(), s) == known.end()) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw std::invalid_argument("--series: " + e.name + " has no series '" + s + "' (it has " +
                                  list + ")");
    }
  std::vector<Cell> cells;
  for (auto& c : e.cells)
    if (std::find(series.begin(), series.end(), c.series) != series.end())
      cells.push_back(std::move(c));
  e.cells = std::move(cells);
  auto kept = [&](const std::string& label) {
    return std::any_of(e.cells.begin(), e.cells.end(),
                       [&](const Cell& c) { return c.label == label; });
  };
  std::vector<Comparison> cmp;
  for (const auto& c : e.comparisons)
    if (kept(c.a) && kept(c.b)) cmp.push_back(c);
  e.comparisons = std::move(cmp);
  return e;
}

Experiment with_traffic_rules(Experiment e) {
  e.name += "-traffic";
  e.description += "; solid delivery depots under traffic rules";
  for (auto& c : e.cells) {
    const auto alg = c.scenario.algorithm();
    if ((alg == scenario::MPFA_T || alg == scenario::MPFA_EXPLOSION) &&
        !c.scenario.transport().ideal())
      c.scenario.mutable_transport()->set_traffic_rules(true);
  }
  return e;
}

const std::vector<ExperimentInfo>& experiments() {
  static const std::vector<ExperimentInfo> list{
      {"ch3", "Table 3.1: CPFA and MPFA with 2, 4, 8 nests, 3 distributions, resources in 12 min"},
      {"ch4-scalability", "Table 4.1: 4 to 64 robots, 1024 targets, CPFA and MPFA"},
      {"ch4-adaptation", "Table 4.1: 32 robots, 128 to 2048 targets, CPFA and MPFA"},
      {"ch5-set1", "Table 5.2 set 1: 5 algorithms x 3 distributions, time to 88% (Fig. 5.7)"},
      {"ch5-set1-noise", "set 1 with odometry error e = 0.4 (ch. 5.6.1)"},
      {"ch5-set2", "Table 5.2 set 2: arena 10, 12, 14, 16 m, 24 robots, partially clustered"},
      {"ch5-set3", "Table 5.2 set 3: 50 x 50 m, 96 robots, 3 distributions"},
      {"ch5-set4",
       "Table 5.2 set 4 / ch. 5.7.5: MPFA_dynamic with central delivery vs a CPFA of 28"},
      {"ch6-set1", "Table 6.2 Set I: MPFA, MPFA_T and ideal variants, 4 to 64 regions (slopes)"},
      {"ch6-set2", "Table 6.2 Set II: depot speed ~ A^(1/6), 16 and 256 regions (slopes)"},
      {"ch6-set3", "Table 6.2 Set III: scaled capacity, 4 to 256 regions (slopes)"},
      {"ch7", "Table 7.1: DDSA and CPFA, configurations 1 to 4"},
  };
  return list;
}

namespace {

// One function per family of experiments: its metric, its claim, its cells and comparisons.

// ch. 3: the CPFA against the MPFA with 2, 4 and 8 nests, per distribution.
void ch3(Experiment& e, const std::string& dir) {
  e.metric = Metric::kCollected;
  e.claim =
      "8 nests collect 13% / 19% / 27% more than the CPFA (random / partially clustered / "
      "clustered)";
  const std::pair<const char*, const char*> nests[] = {
      {"ch3-mpfa-2nests", "mpfa_2"}, {"ch3-mpfa", "mpfa_4"}, {"ch3-mpfa-8nests", "mpfa_8"}};
  for (auto d : kThree) {
    const std::string g = distribution_name(d);
    add(e, g, "cpfa", with(file(dir, "ch3-mpfa"), scenario::CPFA, d));
    for (const auto& [f, label] : nests) {
      add(e, g, label, with(file(dir, f), scenario::MPFA_STATIC, d));
      e.comparisons.push_back({g + "/" + label, g + "/cpfa"});
    }
  }
}

// ch. 4: the CPFA against the MPFA over swarm sizes (scalability) or target counts (adaptation).
void ch4(Experiment& e, const std::string& dir, bool scal) {
  e.metric = Metric::kCollected;
  e.x_name = scal ? "robots" : "targets";
  e.claim = scal ? "MPFA per-robot efficiency up to 66% above the CPFA at 64 robots"
                 : "the MPFA's advantage grows with the number of targets";
  const std::vector<int> sizes =
      scal ? std::vector<int>{4, 8, 16, 32, 64} : std::vector<int>{128, 256, 512, 1024, 2048};
  for (int n : sizes) {
    const Scenario s =
        file(dir, std::string(scal ? "ch4-scalability-r" : "ch4-adaptation-t") + std::to_string(n));
    const std::string g = (scal ? "r" : "t") + std::to_string(n);
    add(e, g, "cpfa", with(s, scenario::CPFA), n);
    add(e, g, "mpfa_static", with(s, scenario::MPFA_STATIC), n);
    e.comparisons.push_back({g + "/mpfa_static", g + "/cpfa"});
  }
}

void ch5_set1(Experiment& e, const std::string& dir, bool noise) {
  e.metric = Metric::kTimeToFraction;
  e.claim = "MPFA_dynamic 41% faster than the CPFA and 13% faster than MPFA_static on average";
  Scenario s = file(dir, "ch5-set1");
  if (noise) s.mutable_noise()->set_odometry_error(0.4);
  ch5_cells(e, s);
}

void ch5_set2(Experiment& e, const std::string& dir) {
  e.metric = Metric::kTimeToFraction;
  e.x_name = "arena_m2";
  e.claim = "arena size hurts MPFA_dynamic least";
  for (int w : {10, 12, 14, 16}) {
    Scenario s = with_table(file(dir, "ch5-set1"), dir, "ch5-set2");
    s.mutable_arena()->set_width_m(w);
    s.mutable_arena()->set_height_m(w);
    // The CPFA's start square in CPFA/experiments/vary_arena_same_foraging_rate/*.xml.
    s.mutable_robots()->set_central_start_square_m(w == 10 ? 2.0 : 1.2);
    const std::string g = "w" + std::to_string(w);
    for (auto a : kCh5) add(e, g, algorithm_name(a), with(s, a), double(w) * w);
    e.comparisons.push_back({g + "/mpfa_dynamic", g + "/cpfa"});
    e.comparisons.push_back({g + "/mpfa_dynamic", g + "/mpfa_static"});
  }
}

void ch5_set3(Experiment& e, const std::string& dir) {
  e.metric = Metric::kTimeToFraction;
  e.claim = "MPFA_dynamic scales best to a large arena and swarm";
  Scenario s = with_table(file(dir, "ch5-set1"), dir, "ch5-set3");
  s.mutable_arena()->set_width_m(50);
  s.mutable_arena()->set_height_m(50);
  s.mutable_robots()->set_count(96);
  // Start squares of the */experiments/*_r96_50by50.xml files: 3 m per zone, 4 m for the CPFA.
  s.mutable_robots()->set_start_square_m(3.0);
  s.mutable_robots()->set_central_start_square_m(4.0);
  ch5_cells(e, s);
}

void ch5_set4(Experiment& e, const std::string& dir) {
  e.metric = Metric::kTimeToFraction;
  e.claim = "with central delivery MPFA_dynamic is still 30% faster than a CPFA of 28 robots";
  const Scenario s = with_table(file(dir, "ch5-set1"), dir, "ch5-set4");
  Scenario cpfa28 = s;
  cpfa28.mutable_robots()->set_count(28);
  cpfa28.mutable_robots()->set_central_start_square_m(2.0);  // CPFA/experiments/28robots/*.xml
  for (auto d : kThree) {
    const std::string g = distribution_name(d);
    add(e, g, "cpfa_28", with(cpfa28, scenario::CPFA, d));
    add(e, g, "mpfa_central", with(s, scenario::MPFA_CENTRAL, d));
    e.comparisons.push_back({g + "/mpfa_central", g + "/cpfa_28"});
  }
}

void ch7(Experiment& e, const std::string& dir) {
  e.metric = Metric::kCollected;
  e.claim = "in simulation the DDSA collects 18% more than the CPFA without obstacles, 26% with";
  for (int c = 1; c <= 4; ++c) {
    const Scenario s = file(dir, "ch7-config" + std::to_string(c));
    const std::string g = "config" + std::to_string(c);
    add(e, g, "cpfa", with(s, scenario::CPFA));
    add(e, g, "ddsa", with(s, scenario::DDSA));
    e.comparisons.push_back({g + "/ddsa", g + "/cpfa"});
  }
}

}  // namespace

Experiment make_experiment(const std::string& name, const std::string& dir) {
  Experiment e;
  e.name = name;
  for (const auto& i : experiments())
    if (i.name == name) e.description = i.description;
  if (e.description.empty())
    throw std::invalid_argument("unknown experiment '" + name + "' (see --list)");
  if (name == "ch3") {
    ch3(e, dir);
  } else if (name == "ch4-scalability" || name == "ch4-adaptation") {
    ch4(e, dir, name == "ch4-scalability");
  } else if (name == "ch5-set1" || name == "ch5-set1-noise") {
    ch5_set1(e, dir, name == "ch5-set1-noise");
  } else if (name == "ch5-set2") {
    ch5_set2(e, dir);
  } else if (name == "ch5-set3") {
    ch5_set3(e, dir);
  } else if (name == "ch5-set4") {
    ch5_set4(e, dir);
  } else if (name == "ch6-set1") {
    e.claim = "slopes about 0.5; MPFA* and MPFA_T* 0.46 and 0.45";
    ch6_cells(e, dir, 1, {4, 16, 64});
  } else if (name == "ch6-set2") {
    e.claim = "slope 0.64 (prediction 2/3)";
    ch6_cells(e, dir, 2, {16, 256});
  } else if (name == "ch6-set3") {
    e.claim = "MPFA_T 0.86 with collisions, 0.95 without; MPFA 0.56";
    ch6_cells(e, dir, 3, {4, 16, 64, 256});
  } else if (name == "ch7") {
    ch7(e, dir);
  }
  for (const auto& c : e.cells)  // one figure per experiment: every cell counts alike
    if (c.scenario.metrics().collected() != e.cells.front().scenario.metrics().collected())
      throw std::invalid_argument(name + ": cell " + c.label + " counts metrics.collected " +
                                  "otherwise than cell " + e.cells.front().label);
  return e;
}

namespace {

// The metric's name in reports and figures; "collected" says how the cells count it.
std::string metric_name(const Experiment& e) {
  if (e.metric != Metric::kCollected) return "time to collect the fraction (s)";
  const bool picked =
      !e.cells.empty() && e.cells.front().scenario.metrics().collected() == scenario::PICKED_UP;
  return picked ? "collected (picked up)" : "collected (delivered)";
}

double metric_of(Metric m, const RunResult& r) {
  if (m == Metric::kCollected) return r.collected();
  // Not reached: the run's upper bound, so that a failure ranks as the slowest.
  return r.metrics.time_to_fraction_s.value_or(r.metrics.sim_seconds);
}

std::string fmt(double v, int digits = 4) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits + 2, v);
  return b;
}

const char* kPalette[] = {"#c6dbef", "#9ecae1", "#6baed6", "#3182bd",
                          "#08519c", "#fdae6b", "#e6550d"};

// Notched box plots, grouped (Fig. 5.7).
std::string boxplot_svg(const Experiment& e, const std::map<std::string, BoxStats>& box,
                        const std::vector<std::string>& groups,
                        const std::vector<std::string>& series) {
  double lo = 1e300, hi = -1e300;
  for (const auto& [k, b] : box) {
    lo = std::min(lo, b.min);
    hi = std::max(hi, b.max);
  }
  if (!(hi > lo)) hi = lo + 1;
  const double W = 120.0 + groups.size() * (series.size() * 28 + 30), H = 420, top = 40,
               bottom = 360;
  auto Y = [&](double v) { return bottom - (v - lo) / (hi - lo) * (bottom - top); };
  std::ostringstream s;
  s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H
    << "' font-family='sans-serif' font-size='11'>\n<rect width='100%' height='100%' "
       "fill='white'/>\n";
  s << "<text x='10' y='20' font-size='13'>" << e.name << ": " << metric_name(e)
    << " (notches: ~95% interval of the median)</text>\n";
  for (int t = 0; t <= 5; ++t) {
    const double v = lo + (hi - lo) * t / 5;
    s << "<line x1='70' x2='" << W - 10 << "' y1='" << Y(v) << "' y2='" << Y(v)
      << "' stroke='#eee'/>"
      << "<text x='5' y='" << Y(v) + 4 << "'>" << fmt(v, 3) << "</text>\n";
  }
  double x = 80;
  for (const auto& g : groups) {
    const double gx = x;
    for (std::size_t k = 0; k < series.size(); ++k) {
      auto it = box.find(g + "/" + series[k]);
      if (it == box.end()) continue;
      const BoxStats& b = it->second;
      const double cx = x + 12, w = 10;
      const double nl = std::max(b.notch_low, b.q1), nh = std::min(b.notch_high, b.q3);
      s << "<line x1='" << cx << "' x2='" << cx << "' y1='" << Y(b.max) << "' y2='" << Y(b.min)
        << "' stroke='#333'/>\n";
      s << "<polygon fill='" << kPalette[k % 7] << "' stroke='#333' points='" << cx - w << ","
        << Y(b.q3) << " " << cx + w << "," << Y(b.q3) << " " << cx + w << "," << Y(nh) << " "
        << cx + w / 2 << "," << Y(b.median) << " " << cx + w << "," << Y(nl) << " " << cx + w << ","
        << Y(b.q1) << " " << cx - w << "," << Y(b.q1) << " " << cx - w << "," << Y(nl) << " "
        << cx - w / 2 << "," << Y(b.median) << " " << cx - w << "," << Y(nh) << "'/>\n";
      s << "<line x1='" << cx - w / 2 << "' x2='" << cx + w / 2 << "' y1='" << Y(b.median)
        << "' y2='" << Y(b.median) << "' stroke='black' stroke-width='2'/>\n";
      x += 28;
    }
    s << "<text x='" << gx << "' y='" << bottom + 18 << "'>" << g << "</text>\n";
    x += 30;
  }
  for (std::size_t k = 0; k < series.size(); ++k)
    s << "<rect x='" << 80 + k * 110 << "' y='" << H - 30 << "' width='12' height='12' fill='"
      << kPalette[k % 7] << "' stroke='#333'/><text x='" << 96 + k * 110 << "' y='" << H - 20
      << "'>" << series[k] << "</text>\n";
  s << "</svg>\n";
  return s.str();
}

// log2 metric against log2 x per series, with the fitted lines (Fig. 6.3).
std::string loglog_svg(const Experiment& e,
                       const std::map<std::string, std::vector<std::pair<double, double>>>& pts,
                       const std::map<std::string, Fit>& fits) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& [k, v] : pts)
    for (const auto& [x, y] : v) {
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  if (!(x1 > x0)) x1 = x0 + 1;
  if (!(y1 > y0)) y1 = y0 + 1;
  const double W = 640, H = 440, L = 60, R = 620, T = 40, B = 380;
  auto X = [&](double v) { return L + (v - x0) / (x1 - x0) * (R - L); };
  auto Y = [&](double v) { return B - (v - y0) / (y1 - y0) * (B - T); };
  std::ostringstream s;
  s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H
    << "' font-family='sans-serif' font-size='11'>\n<rect width='100%' height='100%' "
       "fill='white'/>\n"
    << "<text x='10' y='20' font-size='13'>" << e.name << ": log2 " << metric_name(e) << " vs log2 "
    << e.x_name << "</text>\n<rect x='" << L << "' y='" << T << "' width='" << R - L << "' height='"
    << B - T << "' fill='none' stroke='#999'/>\n";
  std::size_t k = 0;
  for (const auto& [series, v] : pts) {
    const char* c = kPalette[(k + 2) % 7];
    for (const auto& [x, y] : v)
      s << "<circle cx='" << X(x) << "' cy='" << Y(y) << "' r='2' fill='" << c << "'/>\n";
    const Fit& f = fits.at(series);
    s << "<line x1='" << X(x0) << "' y1='" << Y(f.intercept + f.slope * x0) << "' x2='" << X(x1)
      << "' y2='" << Y(f.intercept + f.slope * x1) << "' stroke='" << c << "' stroke-width='2'/>\n"
      << "<text x='" << L + 10 << "' y='" << T + 16 + 14 * k << "' fill='" << c << "'>" << series
      << ": slope " << fmt(f.slope, 2) << ", r2 " << fmt(f.r2, 2) << "</text>\n";
    ++k;
  }
  s << "<text x='" << L << "' y='" << B + 18 << "'>" << fmt(x0, 3) << "</text><text x='" << R - 20
    << "' y='" << B + 18 << "'>" << fmt(x1, 3) << "</text></svg>\n";
  return s.str();
}

// Mean collected per minute per cell (Fig. 3.4).
std::string per_minute_svg(const Experiment& e,
                           const std::map<std::string, std::vector<double>>& curves) {
  double ymax = 1, n = 1;
  for (const auto& [k, v] : curves) {
    for (double y : v) ymax = std::max(ymax, y);
    n = std::max(n, double(v.size()));
  }
  const double W = 640, H = 440, L = 50, R = 620, T = 40, B = 380;
  std::ostringstream s;
  s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H
    << "' font-family='sans-serif' font-size='11'>\n<rect width='100%' height='100%' "
       "fill='white'/>\n"
    << "<text x='10' y='20' font-size='13'>" << e.name
    << ": mean resources collected per minute</text>\n"
    << "<rect x='" << L << "' y='" << T << "' width='" << R - L << "' height='" << B - T
    << "' fill='none' stroke='#999'/>\n"
    << "<text x='5' y='" << T + 4 << "'>" << fmt(ymax, 3) << "</text><text x='" << R - 40 << "' y='"
    << B + 18 << "'>minute " << n << "</text>\n";
  std::size_t k = 0;
  for (const auto& [label, v] : curves) {
    const char* c = kPalette[(k + 1) % 7];
    s << "<polyline fill='none' stroke='" << c << "' stroke-width='1.5' points='";
    for (std::size_t i = 0; i < v.size(); ++i)
      s << L + (i + 0.5) / n * (R - L) << "," << B - v[i] / ymax * (B - T) << " ";
    s << "'/>\n";
    if (k < 24)
      s << "<text x='" << L + 8 << "' y='" << T + 14 + 12 * k << "' fill='" << c << "'>" << label
        << "</text>\n";
    ++k;
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace

namespace {

// The metric of every run by cell label, and each cell's collection per minute averaged over its
// replicates.
struct Tally {
  std::uint32_t replicates;
  std::map<std::string, std::vector<double>> values, minutes;

  void count(const Cell& c, double v, const std::vector<double>& per) {
    values[c.label].push_back(v);
    auto& m = minutes[c.label];
    if (m.size() < per.size()) m.resize(per.size(), 0);
    for (std::size_t k = 0; k < per.size(); ++k) m[k] += per[k] / replicates;
  }
};

// Every run of the experiment in its fixed order (cells in order, seeds ascending within each):
// the order the statistics count them in, whatever order they ended in, so that a run on any
// number of threads or shards gives the same figures. A slot outside this shard is skipped.
struct Slot {
  const Cell* cell = nullptr;
  std::uint64_t seed = 0;
  bool in_shard = true;
  std::optional<RunsCsv::Run> run;  // from an earlier runs.csv, or once it has run
};

struct Plan {
  std::vector<Slot> slots;
  std::vector<Scenario> runs;        // the runs still to do
  std::vector<std::size_t> slot_of;  // each one's slot
  std::size_t resumed = 0;
};

Plan plan_runs(const Experiment& e, const ExperimentOptions& o, const RunsCsv& earlier) {
  Plan plan;
  for (const auto& c : e.cells) {
    Scenario s = c.scenario;
    s.set_seed(o.seed);
    s.set_replicates(o.replicates);
    check(s);
    for (auto& r : replicate(s)) {
      Slot slot{&c, r.seed(), plan.slots.size() % o.shard.count == o.shard.index - 1, {}};
      const auto found = earlier.runs.find({c.label, r.seed()});
      if (slot.in_shard && found != earlier.runs.end()) {
        slot.run = found->second;
        ++plan.resumed;
      } else if (slot.in_shard) {
        plan.runs.push_back(std::move(r));
        plan.slot_of.push_back(plan.slots.size());
      }
      plan.slots.push_back(std::move(slot));
    }
  }
  return plan;
}

// runs.csv: the header, the earlier lines, then one row per new run as it ends; returns the
// number of threads the batch ran on.
unsigned run_plan(const Experiment& e, const ExperimentOptions& o, Plan& plan,
                  const fs::path& csv_path, const RunsCsv& earlier) {
  std::ofstream csv(csv_path);
  csv << runs_csv_header();
  for (const auto& line : earlier.lines) csv << line << "\n";
  csv << std::flush;
  BatchOptions bo;
  bo.threads = std::max(1u, o.threads);
  bo.progress_bar = o.progress;
  run_batch(plan.runs, bo, [&](std::size_t i, RunResult& r) {
    Slot& slot = plan.slots[plan.slot_of[i]];
    const Cell& c = *slot.cell;
    RunsCsv::Run done{
        metric_of(e.metric, r),
        {r.metrics.collected_per_minute.begin(), r.metrics.collected_per_minute.end()}};
    std::string per_text;
    for (double m : done.per_minute) per_text += (per_text.empty() ? "" : " ") + exact(m);
    csv << e.name << "," << c.label << "," << c.group << "," << c.series << "," << c.x << ","
        << exact(done.value) << "," << per_text << "," << csv_row(r)
        << std::flush;  // a long experiment stopped half-way keeps its runs
    slot.run = std::move(done);
  });
  return bo.threads;
}

// Every run's metric, counted in the plan's fixed order.
Tally tally_of(const Plan& plan, std::uint32_t replicates) {
  Tally tally{replicates, {}, {}};
  for (const Slot& slot : plan.slots)
    if (slot.run) tally.count(*slot.cell, slot.run->value, slot.run->per_minute);
  return tally;
}

// The statistics steps below take the maps by reference, as one function took them before: a
// label without runs reads as an empty list (operator[]).

// summary.csv and the report's heading and table of cells; returns each cell's box.
std::map<std::string, BoxStats> write_summary(const Experiment& e, const ExperimentOptions& o,
                                              const fs::path& dir,
                                              std::map<std::string, std::vector<double>>& values,
                                              std::ostream& report) {
  std::map<std::string, BoxStats> box;
  std::ostringstream summary;
  summary << "cell,group,series,x,n,median,q1,q3,notch_low,notch_high,mean,min,max\n";
  const std::string unit = metric_name(e);
  report << "# " << e.name << ": " << e.description << "\n\n"
         << o.replicates << " replicates per cell, seeds " << o.seed << "..."
         << o.seed + o.replicates - 1 << ". The dissertation: " << e.claim
         << ".\n\n| cell | n | median " << unit
         << " | q1 | q3 | notch |\n|---|---|---|---|---|---|\n";
  for (const auto& c : e.cells) {
    const BoxStats b = box_stats(values[c.label]);
    box[c.label] = b;
    summary << c.label << "," << c.group << "," << c.series << "," << c.x << "," << b.n << ","
            << b.median << "," << b.q1 << "," << b.q3 << "," << b.notch_low << "," << b.notch_high
            << "," << b.mean << "," << b.min << "," << b.max << "\n";
    report << "| " << c.label << " | " << b.n << " | " << fmt(b.median) << " | " << fmt(b.q1)
           << " | " << fmt(b.q3) << " | " << fmt(b.notch_low) << "-" << fmt(b.notch_high) << " |\n";
  }
  std::ofstream(dir / "summary.csv") << summary.str();
  return box;
}

// tests.csv and the report's table: Mann-Whitney U for every comparison.
void write_tests(const Experiment& e, const fs::path& dir,
                 std::map<std::string, std::vector<double>>& values,
                 std::map<std::string, BoxStats>& box, std::ostream& report) {
  std::ostringstream tests;
  tests << "a,b,median_a,median_b,difference_pct,u,z,p\n";
  report << "\n| comparison | medians | difference | Mann-Whitney p |\n|---|---|---|---|\n";
  for (const auto& cmp : e.comparisons) {
    const auto mw = mann_whitney(values[cmp.a], values[cmp.b]);
    const double ma = box[cmp.a].median, mb = box[cmp.b].median;
    const double diff = mb != 0 ? 100 * (ma / mb - 1) : 0;
    tests << cmp.a << "," << cmp.b << "," << ma << "," << mb << "," << diff << "," << mw.u << ","
          << mw.z << "," << mw.p << "\n";
    report << "| " << cmp.a << " vs " << cmp.b << " | " << fmt(ma) << " vs " << fmt(mb) << " | "
           << fmt(diff, 2) << "% | " << fmt(mw.p, 2) << " |\n";
  }
  std::ofstream(dir / "tests.csv") << tests.str();
}

// One series' points for the log-log fit: runs that collected nothing (or at x 0) are left out
// and counted, by cell.
struct SeriesPoints {
  std::vector<double> xs, ys;
  std::size_t left_out = 0;
  std::string left_cells;  // " (K of GROUP, ...)" or ""
};

SeriesPoints series_points(const Experiment& e, const std::string& sname,
                           std::map<std::string, std::vector<double>>& values) {
  SeriesPoints p;
  for (const auto& c : e.cells) {
    if (c.series != sname) continue;
    std::size_t zeros = 0;
    for (double v : values[c.label]) {
      if (v <= 0 || c.x <= 0) {  // log of 0: a run that collected nothing is left out, and said so
        ++zeros;
        continue;
      }
      p.xs.push_back(std::log2(c.x));
      p.ys.push_back(std::log2(v));
    }
    if (zeros)
      p.left_cells +=
          (p.left_cells.empty() ? " (" : ", ") + std::to_string(zeros) + " of " + c.group;
    p.left_out += zeros;
  }
  if (!p.left_cells.empty()) p.left_cells += ")";
  return p;
}

// Scaling sets: slopes.csv, loglog.svg and the report's table of log-log slopes per series.
void write_slopes(const Experiment& e, const fs::path& dir,
                  std::map<std::string, std::vector<double>>& values, std::ostream& report) {
  std::map<std::string, std::vector<std::pair<double, double>>> pts;
  std::map<std::string, Fit> fits;
  std::ostringstream slopes;
  slopes << "series,slope,intercept,r2,n,left_out\n";
  report << "\n| series | log-log slope vs " << e.x_name
         << " | r^2 | runs | left out (collected 0) |\n|---|---|---|---|---|\n";
  for (const auto& sname : distinct(e, &Cell::series)) {
    const SeriesPoints p = series_points(e, sname, values);
    for (std::size_t k = 0; k < p.xs.size(); ++k) pts[sname].push_back({p.xs[k], p.ys[k]});
    const Fit f = least_squares(p.xs, p.ys);
    fits[sname] = f;
    slopes << sname << "," << f.slope << "," << f.intercept << "," << f.r2 << "," << f.n << ","
           << p.left_out << "\n";
    report << "| " << sname << " | " << fmt(f.slope, 3) << " | " << fmt(f.r2, 3) << " | " << f.n
           << " | " << p.left_out << p.left_cells << " |\n";
  }
  std::ofstream(dir / "slopes.csv") << slopes.str();
  std::ofstream(dir / "loglog.svg") << loglog_svg(e, pts, fits);
}

// summary.csv, tests.csv, the SVGs, slopes.csv (scaling sets) and report.md; returns the
// report's text.
std::string write_statistics(const Experiment& e, const ExperimentOptions& o, Tally tally,
                             const std::string& timing) {
  const fs::path dir(o.out_dir);
  std::ostringstream report;
  auto box = write_summary(e, o, dir, tally.values, report);
  write_tests(e, dir, tally.values, box, report);
  std::ofstream(dir / "boxplot.svg")
      << boxplot_svg(e, box, distinct(e, &Cell::group), distinct(e, &Cell::series));
  std::ofstream(dir / "per_minute.svg") << per_minute_svg(e, tally.minutes);
  if (!e.x_name.empty()) write_slopes(e, dir, tally.values, report);
  report << "\n"
         << timing << ". Files: runs.csv, summary.csv, tests.csv"
         << (e.x_name.empty() ? "" : ", slopes.csv, loglog.svg")
         << ", boxplot.svg, per_minute.svg.\n";
  std::ofstream(dir / "report.md") << report.str();
  return report.str();
}

}  // namespace

std::string run_experiment(const Experiment& e, const ExperimentOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  fs::create_directories(o.out_dir);
  const fs::path dir(o.out_dir);
  const fs::path csv_path = dir / "runs.csv";
  const RunsCsv earlier = o.resume ? read_runs_csv(csv_path, e.name) : RunsCsv{};
  Plan plan = plan_runs(e, o, earlier);
  if (o.shard.count > 1) write_shard_manifest(e, o);
  const unsigned threads = run_plan(e, o, plan, csv_path, earlier);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string timing =
      std::to_string(plan.runs.size()) + " runs in " + fmt(wall, 3) + " s wall on " +
      std::to_string(threads) + " threads" +
      (plan.resumed ? ", " + std::to_string(plan.resumed) + " more read from an earlier runs.csv"
                    : std::string());
  if (o.shard.count > 1)
    return "# " + e.name + ", shard " + std::to_string(o.shard.index) + " of " +
           std::to_string(o.shard.count) + "\n\n" + timing +
           ". Files: runs.csv, shard.json. The statistics come from the merge of every shard: "
           "swarm experiment " +
           e.name + " --merge DIR...\n";
  return write_statistics(e, o, tally_of(plan, o.replicates), timing);
}

namespace {

// Every shard's runs, each once; std::invalid_argument naming a run found in two shards.
RunsCsv union_of(const Experiment& e, const std::vector<std::string>& dirs) {
  RunsCsv all;
  std::map<std::pair<std::string, std::uint64_t>, std::string> dir_of;
  for (const auto& d : dirs) {
    const fs::path csv = fs::path(d) / "runs.csv";
    if (!fs::exists(csv)) throw std::invalid_argument("--merge: " + csv.string() + " is missing");
    const RunsCsv part = read_runs_csv(csv, e.name);
    for (const auto& [key, run] : part.runs) {
      const auto [at, fresh] = dir_of.emplace(key, d);
      if (!fresh)
        throw std::invalid_argument("--merge: " + key.first + " seed " +
                                    std::to_string(key.second) + " is in both " + at->second +
                                    " and " + d);
      all.runs.emplace(key, run);
      all.line_of[key] = all.lines.size();
      all.lines.push_back(part.lines[part.line_of.at(key)]);
    }
  }
  return all;
}

}  // namespace

std::string merge_experiment(const Experiment& e, ExperimentOptions o,
                             const std::vector<std::string>& shard_dirs) {
  const ShardManifest m = check_shards(e, shard_dirs);
  o.replicates = m.replicates;
  o.seed = m.seed;
  o.shard = {};
  for (const auto& d : shard_dirs)
    if (fs::exists(o.out_dir) && fs::equivalent(o.out_dir, d))
      throw std::invalid_argument("--merge: --out " + o.out_dir + " is one of the shards");
  const RunsCsv all = union_of(e, shard_dirs);
  const Plan plan = plan_runs(e, o, all);
  if (!plan.runs.empty()) {
    const Slot& first = plan.slots[plan.slot_of.front()];
    throw std::invalid_argument(
        "--merge: " + std::to_string(plan.runs.size()) + " runs are missing, the first " +
        first.cell->label + " seed " + std::to_string(first.seed) + " of shard " +
        std::to_string(plan.slot_of.front() % m.shard.count + 1) + " (--resume that shard)");
  }
  if (plan.resumed != all.runs.size())
    throw std::invalid_argument("--merge: " + std::to_string(all.runs.size() - plan.resumed) +
                                " runs in the shards are not of this experiment's cells and seeds");
  fs::create_directories(o.out_dir);
  std::ofstream csv(fs::path(o.out_dir) / "runs.csv");
  csv << runs_csv_header();
  for (const Slot& slot : plan.slots)  // in the fixed order, whatever order they ran in
    csv << all.lines[all.line_of.at({slot.cell->label, slot.seed})] << "\n";
  csv.close();
  return write_statistics(e, o, tally_of(plan, o.replicates),
                          std::to_string(all.runs.size()) + " runs merged from " +
                              std::to_string(shard_dirs.size()) + " shards");
}

}  // namespace swarm::orchestrator
