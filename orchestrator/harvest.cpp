#include "orchestrator/harvest.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "orchestrator/checker.hpp"
#include "transport/dds/process_records.hpp"

namespace swarm::orchestrator {
namespace fs = std::filesystem;
namespace {

// What is known of a run whose world was killed before it wrote its result: the scenario, the
// last simulated second it reported; the history and its check are added as for a whole run.
nlohmann::json partial_result(const Scenario& s, std::uint32_t ticks, double hz) {
  return {{"scenario", s.name()},
          {"algorithm", algorithm_name(s.algorithm())},
          {"distribution", distribution_name(s.resources().distribution())},
          {"seed", s.seed()},
          {"ticks", ticks},
          {"sim_seconds", ticks / hz},
          {"stopped", true}};
}

nlohmann::json world_result(const Harvest& h, double hz) {
  std::ifstream in(h.run_dir + "/result.json");
  if (!in && !h.world_death.empty()) return partial_result(h.scenario, h.last_tick, hz);
  if (!in) throw std::runtime_error("the world wrote no result");
  try {
    nlohmann::json j;
    in >> j;
    return j;
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("the world's result is not JSON: ") + e.what());
  }
}

std::vector<std::string> read_lines(const std::string& path) {
  std::vector<std::string> lines;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// What the bodies refused, handled and sent, and what the rogue sent: the counters each wrote as
// it left (a process killed outright writes none).
void add_body_counters(nlohmann::json& result, const Harvest& h) {
  namespace dds = transport::dds;
  dds::Rejections rejected;
  dds::TopicCounts received, published;
  std::uint64_t acted = 0, skipped = 0, most = 0, reported = 0;
  std::string most_skipped;
  for (const auto& name : h.bodies) {
    std::ifstream in(h.run_dir + "/" + name + ".counters.json");
    if (!in) continue;
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    const auto c = dds::body_counters(text);
    rejected += c.rejected;
    if (name == "rogue") {
      result["rogue"] = {{"sent", c.sent},
                         {"rounds", c.rounds},
                         {"matched_readers", c.matched_readers},
                         {"samples_read", c.samples_read},
                         {"denied_endpoints", c.denied_endpoints}};
      continue;
    }
    ++reported;
    received += c.received;
    published += c.published;
    acted += c.ticks_acted;
    skipped += c.ticks_skipped;
    if (c.ticks_skipped > most) most = c.ticks_skipped, most_skipped = name;
  }
  result["rejected_by_bodies"] = dds::rejections_json(rejected);
  result["bodies"] = {{"reported", reported},
                      {"received", dds::to_json(received)},
                      {"published", dds::to_json(published)},
                      {"ticks_acted", acted},
                      {"ticks_skipped", skipped},
                      {"most_skipped", most_skipped}};
}

}  // namespace

std::string fault_line(const FaultRecord& a, double hz) {
  return fmt::format("{} fault {} {} scheduled_s={:g} sim_s={:.3f} wall_s={:.3f} pid={}", a.tick,
                     fault_action_name(a.fault.action), a.target, a.fault.at_s, a.tick / hz,
                     a.wall_s, static_cast<int>(a.pid));
}

std::vector<std::string> merge_history(const std::vector<std::string>& events,
                                       const std::vector<FaultRecord>& faults, double hz) {
  std::vector<std::string> history;
  std::size_t k = 0;
  auto line_of = [hz](const FaultRecord& a) { return fault_line(a, hz); };
  for (const auto& line : events) {
    const auto tick = static_cast<std::uint32_t>(std::strtoul(line.c_str(), nullptr, 10));
    while (k < faults.size() && faults[k].tick <= tick) history.push_back(line_of(faults[k++]));
    history.push_back(line);
  }
  while (k < faults.size()) history.push_back(line_of(faults[k++]));
  return history;
}

nlohmann::json fault_history_json(const std::vector<FaultRecord>& faults, double hz) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& a : faults)
    out.push_back({{"action", fault_action_name(a.fault.action)},
                   {"target", a.target},
                   {"scheduled_s", a.fault.at_s},
                   {"sim_s", a.tick / hz},
                   {"wall_s", a.wall_s},
                   {"pid", a.pid},
                   {"note", a.note}});
  return out;
}

std::string fault_note(const FaultRecord& a, double hz) {
  return nlohmann::json{{"note", fault_line(a, hz)}, {"t", a.tick}, {"s", a.tick / hz}}.dump();
}

void add_view_notes(const std::string& frames_path, std::vector<ViewNote> notes) {
  if (notes.empty() || !fs::exists(frames_path)) return;
  std::stable_sort(notes.begin(), notes.end(),
                   [](const ViewNote& a, const ViewNote& b) { return a.tick < b.tick; });
  const auto lines = read_lines(frames_path);
  std::ofstream out(frames_path, std::ios::trunc);
  std::size_t k = 0;
  for (const auto& line : lines) {
    const auto j = nlohmann::json::parse(line, nullptr, false);
    const bool frame = j.is_object() && j.contains("t");  // the scene has no tick
    const std::uint32_t tick = frame ? j["t"].get<std::uint32_t>() : 0;
    while (frame && k < notes.size() && notes[k].tick <= tick) out << notes[k++].line << "\n";
    out << line << "\n";
  }
  while (k < notes.size()) out << notes[k++].line << "\n";
}

nlohmann::json harvest(const Harvest& h) {
  const double hz = h.scenario.timing().tick_rate_hz();
  nlohmann::json result = world_result(h, hz);
  std::vector<ViewNote> notes;
  for (const auto& f : h.faults) notes.push_back({f.tick, fault_note(f, hz)});
  notes.insert(notes.end(), h.view_notes.begin(), h.view_notes.end());
  add_view_notes(h.run_dir + "/frames.jsonl", std::move(notes));
  const auto history = merge_history(read_lines(h.run_dir + "/events.log"), h.faults, hz);
  {
    std::ofstream out(h.run_dir + "/history.log");
    for (const auto& line : history) out << line << "\n";
  }
  if (!h.history_path.empty())
    fs::copy_file(h.run_dir + "/history.log", h.history_path, fs::copy_options::overwrite_existing);
  add_check(result, check_history(history, hz), fault_schedule(h.scenario));
  add_body_counters(result, h);
  result["fault_history"] = fault_history_json(h.faults, hz);
  result["faults_pending"] = h.faults_pending;  // scheduled after the run ended
  if (!h.world_death.empty()) result["world_died"] = h.world_death;
  return result;
}

}  // namespace swarm::orchestrator
