// JSON, CSV and SVG views of a run.
#include "orchestrator/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "world/summary.hpp"

namespace swarm::orchestrator {
namespace {

// Field order of the CSV; the JSON carries these and a few lists.
const char* const kScalarFields[] = {"scenario",
                                     "algorithm",
                                     "distribution",
                                     "seed",
                                     "robots",
                                     "depots",
                                     "resources_placed",
                                     "resources_collected",
                                     "resources_picked_up",
                                     "collected",
                                     "sim_seconds",
                                     "ticks",
                                     "time_to_fraction_s",
                                     "fraction",
                                     "collision_s",
                                     "search_s",
                                     "travel_s",
                                     "resources_lost",
                                     "resources_duplicated",
                                     "event_log_sha256",
                                     "wall_s",
                                     "robot_ticks_per_s"};

std::string csv_cell(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_float()) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", v.get<double>());
    return buf;
  }
  return v.dump();
}

}  // namespace

nlohmann::json summary_json(const RunResult& r) {
  nlohmann::json j = world::run_summary(r.scenario, r.layout, r.metrics);
  j["wall_s"] = r.wall_s;
  j["robot_ticks_per_s"] = r.robot_ticks_per_s;
  j["messages"] = {{"pheromone", r.bus.pheromones},
                   {"depot_status", r.bus.depot_status},
                   {"sense", r.bus.senses},
                   {"command", r.bus.commands}};
  if (r.check) add_check(j, *r.check, r.faults);
  return j;
}

std::string csv_header() {
  std::string h;
  for (const char* f : kScalarFields) h += std::string(h.empty() ? "" : ",") + f;
  return h + "\n";
}

std::string csv_row(const RunResult& r) {
  const nlohmann::json j = summary_json(r);
  std::string row;
  bool first = true;
  for (const char* f : kScalarFields) {
    if (!first) row += ',';
    row += csv_cell(j[f]);
    first = false;
  }
  return row + "\n";
}

std::string per_minute_csv(const RunResult& r) {
  std::ostringstream out;
  out << "minute,collected,cumulative\n";
  std::uint64_t total = 0;
  const auto& pm = r.metrics.collected_per_minute;
  const auto minutes = static_cast<std::size_t>(std::ceil(r.metrics.sim_seconds / 60.0));
  for (std::size_t k = 0; k < std::max(minutes, pm.size()); ++k) {
    const std::uint32_t n = k < pm.size() ? pm[k] : 0;
    total += n;
    out << k + 1 << "," << n << "," << total << "\n";
  }
  return out.str();
}

std::string arena_svg(const RunResult& r) {
  const Rect& a = r.layout.arena;
  const double scale = 800.0 / std::max(a.width(), a.height());
  const double W = a.width() * scale, H = a.height() * scale;
  auto X = [&](double x) { return (x - a.min_x) * scale; };
  auto Y = [&](double y) { return (a.max_y - y) * scale; };
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(2);
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H + 40
    << "' viewBox='0 0 " << W << " " << H + 40 << "'>\n";
  o << "<rect x='0' y='0' width='" << W << "' height='" << H
    << "' fill='white' stroke='black' stroke-width='2'/>\n";
  // Pheromone trails: from the depot to the waypoint, green when strong, red when weak.
  for (const auto& d : r.depots) {
    for (const auto& w : d.waypoints) {
      const double s = std::clamp(w.strength, 0.0, 1.0);
      const int red = static_cast<int>(255 * (1 - s)), green = static_cast<int>(200 * s);
      o << "<line x1='" << X(d.position.x()) << "' y1='" << Y(d.position.y()) << "' x2='"
        << X(w.position.x()) << "' y2='" << Y(w.position.y()) << "' stroke='rgb(" << red << ","
        << green << ",0)' stroke-width='1.5' opacity='0.8'/>\n";
    }
  }
  static const char* kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd",
                                   "#8c564b", "#e377c2", "#17becf", "#bcbd22"};
  for (std::size_t i = 0; i < r.robots.size(); ++i) {
    const auto& t = r.robots[i].trail;
    if (t.size() < 2) continue;
    o << "<polyline fill='none' stroke='" << kColours[i % 8]
      << "' stroke-width='0.8' opacity='0.35' points='";
    for (const auto& p : t) o << X(p.x()) << "," << Y(p.y()) << " ";
    o << "'/>\n";
  }
  const double rr = std::max(1.2, 0.05 * scale);
  for (const auto& p : r.resources_on_ground)
    o << "<circle cx='" << X(p.x()) << "' cy='" << Y(p.y()) << "' r='" << rr
      << "' fill='black'/>\n";
  for (const auto& d : r.depots)
    o << "<circle cx='" << X(d.position.x()) << "' cy='" << Y(d.position.y()) << "' r='"
      << d.radius * scale << "' fill='none' stroke='red' stroke-width='2.5'/>\n";
  for (const auto& rb : r.robots) {
    o << "<circle cx='" << X(rb.position.x()) << "' cy='" << Y(rb.position.y()) << "' r='"
      << std::max(2.0, 0.085 * scale) << "' fill='" << (rb.carrying ? "#d62728" : "#1f77b4")
      << "' stroke='black' stroke-width='0.5'/>\n";
  }
  const auto& m = r.metrics;
  o << "<text x='8' y='" << H + 26 << "' font-family='sans-serif' font-size='14'>"
    << r.scenario.name() << " | " << algorithm_name(r.scenario.algorithm()) << " | seed "
    << r.scenario.seed() << " | t = " << m.sim_seconds << " s | collected " << m.resources_collected
    << " / " << m.resources_placed
    << " | red: zones, black: resources left, lines: pheromone waypoints</text>\n";
  o << "</svg>\n";
  return o.str();
}

}  // namespace swarm::orchestrator
