// The history checker as a replay of the event log, one method per kind of line (checker.hpp).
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

using Tokens = std::vector<std::string>;

// The id in token k ("robot-3", "depot-1", "r17"), if the line has one there.
std::optional<std::uint32_t> id_at(const Tokens& tok, std::size_t k, const std::string& prefix) {
  return k < tok.size() ? id_after(tok[k], prefix) : std::nullopt;
}

// An id as the log spells it: named("robot-", 3) is "robot-3". (Appending, not operator+ on a
// literal: GCC 12 warns falsely, -Wrestrict, on that once inlined.)
std::string named(const char* prefix, std::uint32_t id) {
  std::string s = prefix;
  s += std::to_string(id);
  return s;
}

// One pass over the log. Resources: where each one is (ground, a robot, a depot's load).
// Re-routes: who heads for which depot, who is dead, and which dead depots robots still head for.
class Replay {
 public:
  explicit Replay(double hz) : hz_(hz) {}
  void line(std::size_t n, const std::string& text);
  HistoryCheck finish(std::size_t line_count);

 private:
  struct Pending {
    double since_s;
    std::map<std::uint32_t, double> robots;  // robot -> since when it heads for the dead depot
  };

  void placement(std::size_t n, const Tokens& tok);
  void pickup(std::size_t n, const Tokens& tok);
  void let_go(std::size_t n, const Tokens& tok);
  void transfer(std::size_t n, const Tokens& tok);
  void heading(const Tokens& tok, double t_s);
  void fault(const Tokens& tok, double t_s);
  void death(const Tokens& tok);
  void refusal(const Tokens& tok);
  void rejoin(const Tokens& tok);
  void close_reroutes();
  std::int64_t account();
  void compare_with_end(std::int64_t in_depots, std::size_t line_count);

  void anomaly(std::size_t n, const std::string& what);
  void turned(std::uint32_t robot, double t_s);
  void close_pending(std::uint32_t depot);

  double hz_;
  HistoryCheck c_;
  std::set<std::uint32_t> ground_;
  std::map<std::uint32_t, std::uint32_t> carried_;  // robot -> resource
  std::map<std::uint32_t, std::int64_t> depot_load_;
  std::map<std::uint32_t, std::uint32_t> heading_;  // robot -> depot it heads for
  std::set<std::uint32_t> dead_robots_;
  std::set<std::pair<std::uint32_t, std::uint32_t>> refused_;  // (robot, depot) since it rejoined
  std::map<std::uint32_t, Pending> pending_;  // depot -> robots still heading for it since it died
  std::optional<Tokens> end_;
  double last_s_ = 0;
};

void Replay::line(std::size_t n, const std::string& text) {
  std::istringstream in(text);
  Tokens tok;
  for (std::string t; in >> t;) tok.push_back(t);
  if (tok.size() < 2) return;
  const double t_s = std::strtod(tok[0].c_str(), nullptr) / hz_;
  last_s_ = std::max(last_s_, t_s);
  const std::string& kind = tok[1];
  if (kind == "place" || kind == "spawn") {
    placement(n, tok);
  } else if (kind == "pickup") {
    pickup(n, tok);
  } else if (kind == "drop" || kind == "fault_drop" || kind == "delivery") {
    let_go(n, tok);
  } else if (kind == "central_delivery" || kind == "load" || kind == "unload") {
    transfer(n, tok);
  } else if (kind == "heading") {
    heading(tok, t_s);
  } else if (kind == "fault") {
    fault(tok, t_s);
  } else if (kind == "death") {
    death(tok);
  } else if (kind == "refused") {
    refusal(tok);
  } else if (kind == "rejoin") {
    rejoin(tok);
  } else if (kind == "end") {
    end_ = tok;
  }
}

void Replay::placement(std::size_t n, const Tokens& tok) {
  const auto id = id_at(tok, 2, "r");
  if (!id) return;
  ++c_.placed;
  if (!ground_.insert(*id).second) {
    ++c_.duplicated;
    anomaly(n, named("r", *id) + " placed twice");
  }
}

void Replay::pickup(std::size_t n, const Tokens& tok) {
  const auto r = id_at(tok, 2, "robot-");
  const auto id = id_at(tok, 3, "r");
  if (!r || !id) return;
  ++c_.picked_up;
  if (!ground_.erase(*id)) {
    ++c_.duplicated;
    anomaly(n, named("r", *id) + " picked up but not on the ground");
  }
  if (carried_.count(*r)) anomaly(n, named("robot-", *r) + " picked up while carrying");
  carried_[*r] = *id;
}

// drop and fault_drop put the resource on the ground, delivery into the depot named after it.
void Replay::let_go(std::size_t n, const Tokens& tok) {
  const auto r = id_at(tok, 2, "robot-");
  const auto id = id_at(tok, 3, "r");
  if (!r || !id) return;
  auto it = carried_.find(*r);
  if (it == carried_.end() || it->second != *id) {
    ++c_.duplicated;
    anomaly(n, named("robot-", *r) + " let go of " + named("r", *id) + " it did not carry");
  } else {
    carried_.erase(it);
  }
  if (tok[1] == "delivery") {
    const auto d = id_at(tok, 4, "depot-");
    if (d) ++depot_load_[*d];
    ++c_.delivered;
  } else {
    ground_.insert(*id);
  }
}

// "depot-A -> depot-B n=K" (central_delivery, unload) or "depot-A <- depot-B n=K" (load).
void Replay::transfer(std::size_t n, const Tokens& tok) {
  const auto a = id_at(tok, 2, "depot-"), b = id_at(tok, 4, "depot-");
  const auto k = field(tok, "n");
  if (!a || !b || !k || tok.size() < 4) return;
  const bool out_of_a = tok[3] == "->";
  const std::uint32_t from = out_of_a ? *a : *b, to = out_of_a ? *b : *a;
  depot_load_[from] -= static_cast<std::int64_t>(*k);
  depot_load_[to] += static_cast<std::int64_t>(*k);
  if (depot_load_[from] < 0) {
    ++c_.duplicated;
    anomaly(n, named("depot-", from) + " gave more than it held");
  }
}

void Replay::heading(const Tokens& tok, double t_s) {
  const auto r = id_at(tok, 2, "robot-");
  if (!r) return;
  const auto d = id_at(tok, 3, "depot-");
  turned(*r, t_s);
  if (d)
    heading_[*r] = *d;
  else
    heading_.erase(*r);
  // Heading for a depot already dead also counts: until it turns away, it has not re-routed.
  auto it = d ? pending_.find(*d) : pending_.end();
  if (it != pending_.end() && !dead_robots_.count(*r) &&
      it->second.robots.emplace(*r, t_s).second) {
    ++c_.reroutes;
    ++c_.chose_dead;
  }
}

void Replay::fault(const Tokens& tok, double t_s) {
  ++c_.faults;
  // "fault <action> <target> ...": a depot's kill, stop or restart starts the re-route clock.
  if (tok.size() < 4) return;
  const std::string& action = tok[2];
  const auto d = id_at(tok, 3, "depot-");
  if (d && (action == "kill" || action == "stop" || action == "restart") && !pending_.count(*d)) {
    Pending p{t_s, {}};
    for (const auto& [r, h] : heading_)
      if (h == *d && !dead_robots_.count(r)) p.robots.emplace(r, t_s);
    c_.reroutes += p.robots.size();
    pending_[*d] = std::move(p);
  }
}

void Replay::death(const Tokens& tok) {
  ++c_.deaths;
  if (auto r = id_at(tok, 2, "robot-")) {
    dead_robots_.insert(*r);
    for (auto& [d, p] : pending_) p.robots.erase(*r);  // a dead robot turns nowhere
  }
}

// "refused robot-N rK depot-M": a robot learns from one refusal, so a second one from the same
// dead depot means it did not.
void Replay::refusal(const Tokens& tok) {
  const auto r = id_at(tok, 2, "robot-");
  const auto d = id_at(tok, 4, "depot-");
  if (!r || !d) return;
  ++c_.refusals;
  if (!refused_.insert({*r, *d}).second) ++c_.repeat_refusals;
}

void Replay::rejoin(const Tokens& tok) {
  ++c_.rejoins;
  if (auto r = id_at(tok, 2, "robot-")) dead_robots_.erase(*r);
  if (auto d = id_at(tok, 2, "depot-")) {
    close_pending(*d);
    for (auto it = refused_.begin(); it != refused_.end();)
      it = it->second == *d ? refused_.erase(it) : std::next(it);
  }
}

HistoryCheck Replay::finish(std::size_t line_count) {
  close_reroutes();
  compare_with_end(account(), line_count);
  return c_;
}

// Robots still heading for a dead depot at the end: unfinished, their trips wasted until then.
void Replay::close_reroutes() {
  for (auto& [d, p] : pending_) {
    c_.reroutes_unfinished += p.robots.size();
    for (const auto& [r, since] : p.robots) c_.wasted_trip_s += last_s_ - since;
    if (!p.robots.empty()) c_.max_reroute_s = std::max(c_.max_reroute_s, last_s_ - p.since_s);
  }
}

// Where the resources are at the end against how many were placed; returns the depots' total.
std::int64_t Replay::account() {
  c_.on_ground = ground_.size();
  c_.carried = carried_.size();
  std::int64_t in_depots = 0;
  for (const auto& [d, k] : depot_load_) in_depots += k;
  const std::uint64_t accounted =
      c_.on_ground + c_.carried + static_cast<std::uint64_t>(std::max<std::int64_t>(0, in_depots));
  if (accounted < c_.placed) c_.lost = c_.placed - accounted;
  if (accounted > c_.placed) c_.duplicated += accounted - c_.placed;
  return in_depots;
}

void Replay::compare_with_end(std::int64_t in_depots, std::size_t line_count) {
  c_.ended = end_.has_value();
  if (!end_) {
    anomaly(line_count, "the log has no end line: the run did not finish");
    return;
  }
  c_.collected = field(*end_, "collected").value_or(0);
  c_.held = in_depots > static_cast<std::int64_t>(c_.collected) ? in_depots - c_.collected : 0;
  const auto held = field(*end_, "held");
  c_.agrees_with_world =
      field(*end_, "placed") == c_.placed && field(*end_, "on_ground") == c_.on_ground &&
      field(*end_, "carried") == c_.carried && (!held || *held == c_.held) &&
      c_.collected <= static_cast<std::uint64_t>(std::max<std::int64_t>(0, in_depots));
  if (!c_.agrees_with_world)
    anomaly(line_count - 1, "the world's end counts differ from the replay");
}

void Replay::anomaly(std::size_t n, const std::string& what) {
  if (c_.anomalies.size() < 10)
    c_.anomalies.push_back("line " + std::to_string(n + 1) + ": " + what);
}

// A robot heading somewhere new has turned away from every dead depot it was heading for.
void Replay::turned(std::uint32_t robot, double t_s) {
  for (auto& [depot, p] : pending_) {
    auto it = p.robots.find(robot);
    if (it == p.robots.end()) continue;
    c_.max_reroute_s = std::max(c_.max_reroute_s, t_s - p.since_s);
    c_.wasted_trip_s += t_s - it->second;
    p.robots.erase(it);
  }
}

// A depot back: who still heads for it never needed to turn.
void Replay::close_pending(std::uint32_t depot) {
  auto it = pending_.find(depot);
  if (it == pending_.end()) return;
  c_.reroutes_outlasted += it->second.robots.size();
  pending_.erase(it);
}

}  // namespace

HistoryCheck check_history(const std::vector<std::string>& lines, double hz) {
  Replay replay(hz);
  for (std::size_t n = 0; n < lines.size(); ++n) replay.line(n, lines[n]);
  return replay.finish(lines.size());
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
