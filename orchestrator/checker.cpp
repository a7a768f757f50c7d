#include "orchestrator/checker.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <sstream>

namespace swarm::orchestrator {
namespace {

std::optional<std::uint32_t> id_after(const std::string& token, const std::string& prefix) {
  if (token.rfind(prefix, 0) != 0 || token.size() == prefix.size()) return std::nullopt;
  try {
    std::size_t used = 0;
    const unsigned long v = std::stoul(token.substr(prefix.size()), &used);
    if (used + prefix.size() != token.size()) return std::nullopt;
    return static_cast<std::uint32_t>(v);
  } catch (...) {
    return std::nullopt;
  }
}

std::optional<std::uint64_t> field(const std::vector<std::string>& tokens, const std::string& key) {
  for (const auto& t : tokens)
    if (auto v = id_after(t, key + "=")) return *v;
  return std::nullopt;
}

}  // namespace

HistoryCheck check_history(const std::vector<std::string>& lines, double hz) {
  HistoryCheck c;
  std::set<std::uint32_t> ground;
  std::map<std::uint32_t, std::uint32_t> carried;  // robot -> resource
  std::map<std::uint32_t, std::int64_t> depot_load;
  std::map<std::uint32_t, std::uint32_t> heading;  // robot -> depot it heads for
  std::set<std::uint32_t> dead_robots;
  std::set<std::pair<std::uint32_t, std::uint32_t>>
      refused;  // (robot, depot) since it last rejoined
  struct Pending {
    double since_s;
    std::map<std::uint32_t, double> robots;  // robot -> since when it heads for the dead depot
  };
  std::map<std::uint32_t, Pending> pending;  // depot -> robots still heading for it since it died
  auto anomaly = [&](std::size_t n, const std::string& what) {
    if (c.anomalies.size() < 10)
      c.anomalies.push_back("line " + std::to_string(n + 1) + ": " + what);
  };
  auto turned = [&](std::uint32_t robot, double t_s) {
    for (auto& [depot, p] : pending) {
      auto it = p.robots.find(robot);
      if (it == p.robots.end()) continue;
      c.max_reroute_s = std::max(c.max_reroute_s, t_s - p.since_s);
      c.wasted_trip_s += t_s - it->second;
      p.robots.erase(it);
    }
  };
  auto close_pending = [&](std::uint32_t depot) {
    auto it = pending.find(depot);
    if (it == pending.end()) return;
    c.reroutes_outlasted += it->second.robots.size();
    pending.erase(it);
  };
  std::optional<std::vector<std::string>> end;
  double last_s = 0;

  for (std::size_t n = 0; n < lines.size(); ++n) {
    std::istringstream in(lines[n]);
    std::vector<std::string> tok;
    for (std::string t; in >> t;) tok.push_back(t);
    if (tok.size() < 2) continue;
    const double t_s = std::strtod(tok[0].c_str(), nullptr) / hz;
    last_s = std::max(last_s, t_s);
    const std::string& kind = tok[1];
    auto robot = [&](std::size_t k) {
      return k < tok.size() ? id_after(tok[k], "robot-") : std::nullopt;
    };
    auto depot = [&](std::size_t k) {
      return k < tok.size() ? id_after(tok[k], "depot-") : std::nullopt;
    };
    auto res = [&](std::size_t k) { return k < tok.size() ? id_after(tok[k], "r") : std::nullopt; };
    if (kind == "place" || kind == "spawn") {
      if (auto id = res(2)) {
        ++c.placed;
        if (!ground.insert(*id).second) {
          ++c.duplicated;
          anomaly(n, "r" + std::to_string(*id) + " placed twice");
        }
      }
    } else if (kind == "pickup") {
      const auto r = robot(2);
      const auto id = res(3);
      if (!r || !id) continue;
      ++c.picked_up;
      if (!ground.erase(*id)) {
        ++c.duplicated;
        anomaly(n, "r" + std::to_string(*id) + " picked up but not on the ground");
      }
      if (carried.count(*r))
        anomaly(n, "robot-" + std::to_string(*r) + " picked up while carrying");
      carried[*r] = *id;
    } else if (kind == "drop" || kind == "fault_drop" || kind == "delivery") {
      const auto r = robot(2);
      const auto id = res(3);
      if (!r || !id) continue;
      auto it = carried.find(*r);
      if (it == carried.end() || it->second != *id) {
        ++c.duplicated;
        anomaly(n, "robot-" + std::to_string(*r) + " let go of r" + std::to_string(*id) +
                       " it did not carry");
      } else {
        carried.erase(it);
      }
      if (kind == "delivery") {
        const auto d = depot(4);
        if (d) ++depot_load[*d];
        ++c.delivered;
      } else {
        ground.insert(*id);
      }
    } else if (kind == "central_delivery" || kind == "load" || kind == "unload") {
      // "depot-A -> depot-B n=K" (central_delivery, unload) or "depot-A <- depot-B n=K" (load)
      const auto a = depot(2), b = depot(4);
      const auto k = field(tok, "n");
      if (!a || !b || !k || tok.size() < 4) continue;
      const bool out_of_a = tok[3] == "->";
      const std::uint32_t from = out_of_a ? *a : *b, to = out_of_a ? *b : *a;
      depot_load[from] -= static_cast<std::int64_t>(*k);
      depot_load[to] += static_cast<std::int64_t>(*k);
      if (depot_load[from] < 0) {
        ++c.duplicated;
        anomaly(n, "depot-" + std::to_string(from) + " gave more than it held");
      }
    } else if (kind == "heading") {
      const auto r = robot(2);
      if (!r) continue;
      const auto d = depot(3);
      turned(*r, t_s);
      if (d)
        heading[*r] = *d;
      else
        heading.erase(*r);
      // Heading for a depot already dead also counts: until it turns away, it has not re-routed.
      auto it = d ? pending.find(*d) : pending.end();
      if (it != pending.end() && !dead_robots.count(*r) &&
          it->second.robots.emplace(*r, t_s).second) {
        ++c.reroutes;
        ++c.chose_dead;
      }
    } else if (kind == "fault") {
      ++c.faults;
      // "fault <action> <target> ...": a depot's kill, stop or restart starts the re-route clock.
      if (tok.size() < 4) continue;
      const std::string& action = tok[2];
      const auto d = depot(3);
      if (d && (action == "kill" || action == "stop" || action == "restart") &&
          !pending.count(*d)) {
        Pending p{t_s, {}};
        for (const auto& [r, h] : heading)
          if (h == *d && !dead_robots.count(r)) p.robots.emplace(r, t_s);
        c.reroutes += p.robots.size();
        pending[*d] = std::move(p);
      }
    } else if (kind == "death") {
      ++c.deaths;
      if (auto r = robot(2)) {
        dead_robots.insert(*r);
        for (auto& [d, p] : pending) p.robots.erase(*r);  // a dead robot turns nowhere
      }
    } else if (kind == "refused") {
      // "refused robot-N rK depot-M": a robot learns from one refusal, so a second one from the
      // same dead depot means it did not.
      const auto r = robot(2);
      const auto d = depot(4);
      if (!r || !d) continue;
      ++c.refusals;
      if (!refused.insert({*r, *d}).second) ++c.repeat_refusals;
    } else if (kind == "rejoin") {
      ++c.rejoins;
      if (auto r = robot(2)) dead_robots.erase(*r);
      if (auto d = depot(2)) {
        close_pending(*d);
        for (auto it = refused.begin(); it != refused.end();)
          it = it->second == *d ? refused.erase(it) : std::next(it);
      }
    } else if (kind == "end") {
      end = tok;
    }
  }
  for (auto& [d, p] : pending) {
    c.reroutes_unfinished += p.robots.size();
    for (const auto& [r, since] : p.robots) c.wasted_trip_s += last_s - since;
    if (!p.robots.empty()) c.max_reroute_s = std::max(c.max_reroute_s, last_s - p.since_s);
  }

  c.on_ground = ground.size();
  c.carried = carried.size();
  std::int64_t in_depots = 0;
  for (const auto& [d, k] : depot_load) in_depots += k;
  const std::uint64_t accounted =
      c.on_ground + c.carried + static_cast<std::uint64_t>(std::max<std::int64_t>(0, in_depots));
  if (accounted < c.placed) c.lost = c.placed - accounted;
  if (accounted > c.placed) c.duplicated += accounted - c.placed;
  c.ended = end.has_value();
  if (end) {
    c.collected = field(*end, "collected").value_or(0);
    c.held = in_depots > static_cast<std::int64_t>(c.collected) ? in_depots - c.collected : 0;
    const auto held = field(*end, "held");
    c.agrees_with_world =
        field(*end, "placed") == c.placed && field(*end, "on_ground") == c.on_ground &&
        field(*end, "carried") == c.carried && (!held || *held == c.held) &&
        c.collected <= static_cast<std::uint64_t>(std::max<std::int64_t>(0, in_depots));
    if (!c.agrees_with_world)
      anomaly(lines.size() - 1, "the world's end counts differ from the replay");
  } else {
    anomaly(lines.size(), "the log has no end line: the run did not finish");
  }
  return c;
}

nlohmann::json to_json(const HistoryCheck& c) {
  return {{"placed", c.placed},
          {"picked_up", c.picked_up},
          {"delivered", c.delivered},
          {"collected", c.collected},
          {"on_ground", c.on_ground},
          {"carried", c.carried},
          {"held", c.held},
          {"lost", c.lost},
          {"duplicated", c.duplicated},
          {"anomalies", c.anomalies},
          {"ended", c.ended},
          {"agrees_with_world", c.agrees_with_world},
          {"faults", c.faults},
          {"deaths", c.deaths},
          {"rejoins", c.rejoins},
          {"max_reroute_s", c.max_reroute_s},
          {"reroutes", c.reroutes},
          {"reroutes_unfinished", c.reroutes_unfinished},
          {"reroutes_outlasted", c.reroutes_outlasted},
          {"chose_dead", c.chose_dead},
          {"wasted_trip_s", c.wasted_trip_s},
          {"refusals", c.refusals},
          {"repeat_refusals", c.repeat_refusals},
          {"ok", c.ok()}};
}

void add_check(nlohmann::json& j, const HistoryCheck& c, const std::vector<FaultEvent>& faults) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& f : faults) list.push_back(f.describe());
  j["faults"] = list;
  j["checker"] = to_json(c);
  // The world's own audit and the replay of its history must both find nothing missing.
  j["resources_lost"] =
      std::max<std::uint64_t>(j.value("resources_lost", std::uint64_t{0}), c.lost);
  j["resources_duplicated"] =
      std::max<std::uint64_t>(j.value("resources_duplicated", std::uint64_t{0}), c.duplicated);
  j["max_reroute_s"] = c.max_reroute_s;
}

}  // namespace swarm::orchestrator
