#include "core/faults.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace swarm {
namespace {

constexpr const char* kActionNames[] = {"kill",  "stop",      "cont", "restart",
                                        "netem", "partition", "heal"};

std::optional<double> number_with_unit(const std::string& v, const std::string& unit) {
  if (v.size() <= unit.size() || v.compare(v.size() - unit.size(), unit.size(), unit) != 0)
    return std::nullopt;
  const std::string digits = v.substr(0, v.size() - unit.size());
  char* end = nullptr;
  const double x = std::strtod(digits.c_str(), &end);
  if (end == digits.c_str() || *end != '\0' || !std::isfinite(x) || x < 0) return std::nullopt;
  return x;
}

std::optional<std::uint32_t> index_after(const std::string& s, const std::string& prefix) {
  if (s.rfind(prefix, 0) != 0 || s.size() == prefix.size() || s.size() > prefix.size() + 9)
    return std::nullopt;
  std::uint32_t n = 0;
  for (std::size_t i = prefix.size(); i < s.size(); ++i) {
    if (s[i] < '0' || s[i] > '9') return std::nullopt;
    n = n * 10 + static_cast<std::uint32_t>(s[i] - '0');
  }
  return n;
}

}  // namespace

const char* fault_action_name(FaultAction a) {
  return kActionNames[static_cast<int>(a)];
}

std::optional<FaultAction> parse_fault_action(const std::string& s) {
  for (int i = 0; i < 7; ++i)
    if (s == kActionNames[i]) return static_cast<FaultAction>(i);
  return std::nullopt;
}

std::string Netem::tc_args() const {
  std::ostringstream o;
  if (delay_ms > 0 || jitter_ms > 0) {
    o << "delay " << delay_ms << "ms";
    if (jitter_ms > 0) o << " " << jitter_ms << "ms";
  }
  if (loss_pct > 0) o << (o.tellp() > 0 ? " " : "") << "loss " << loss_pct << "%";
  if (duplicate_pct > 0) o << (o.tellp() > 0 ? " " : "") << "duplicate " << duplicate_pct << "%";
  return o.str();
}

std::string Netem::flag() const {
  std::ostringstream o;
  auto item = [&](const char* key, double v, const char* unit) {
    if (v > 0) o << (o.tellp() > 0 ? "," : "") << key << "=" << v << unit;
  };
  item("delay", delay_ms, "ms");
  item("jitter", jitter_ms, "ms");
  item("loss", loss_pct, "%");
  item("duplicate", duplicate_pct, "%");
  return o.str();
}

std::optional<Netem> parse_netem(const std::string& s, std::string& error) {
  Netem n;
  std::stringstream in(s);
  std::string item;
  bool any = false;
  while (std::getline(in, item, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos) {
      error = "'" + item + "' is not key=value (delay=50ms, jitter=5ms, loss=10%, duplicate=1%)";
      return std::nullopt;
    }
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    std::optional<double> x;
    if (key == "delay" || key == "jitter") {
      x = number_with_unit(value, "ms");
      if (x) (key == "delay" ? n.delay_ms : n.jitter_ms) = *x;
    } else if (key == "loss" || key == "duplicate") {
      x = number_with_unit(value, "%");
      if (x && *x > 100) x.reset();
      if (x) (key == "loss" ? n.loss_pct : n.duplicate_pct) = *x;
    } else {
      error = "unknown netem setting '" + key + "' (delay, jitter, loss, duplicate)";
      return std::nullopt;
    }
    if (!x) {
      error = "'" + item + "': " + key +
              (key == "delay" || key == "jitter" ? " takes milliseconds, e.g. 50ms"
                                                 : " takes a percentage in [0, 100], e.g. 10%");
      return std::nullopt;
    }
    any = true;
  }
  if (!any) {
    error = "is empty: give e.g. loss=10%,delay=50ms";
    return std::nullopt;
  }
  if (n.jitter_ms > 0 && n.delay_ms == 0) {
    error = "jitter needs a delay";
    return std::nullopt;
  }
  return n;
}

std::string FaultTarget::name() const {
  switch (kind) {
    case kRobot:
      return index == kCarrying ? "robot-carrying" : body_name(robot_key(index));
    case kDepot:
      return body_name(depot_key(index));
    case kWorld:
      return "world";
    case kAll:
      return "all";
  }
  return "?";
}

std::optional<FaultTarget> parse_fault_target(const std::string& s) {
  if (s == "world") return FaultTarget{FaultTarget::kWorld, 0};
  if (s == "all") return FaultTarget{FaultTarget::kAll, 0};
  if (s == "robot-carrying") return FaultTarget{FaultTarget::kRobot, FaultTarget::kCarrying};
  if (auto i = index_after(s, "robot-")) return FaultTarget{FaultTarget::kRobot, *i};
  if (auto i = index_after(s, "depot-")) return FaultTarget{FaultTarget::kDepot, *i};
  return std::nullopt;
}

std::string FaultEvent::describe() const {
  char at[32];
  std::snprintf(at, sizeof at, "%g", at_s);
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on a chain of operator+ here.
  std::string out = fault_action_name(action);
  if (action == FaultAction::kNetem) out.append(":").append(netem.flag());
  out.append(":").append(target.name()).append("@").append(at);
  return out;
}

scenario::Fault parse_fault_flag(const std::string& flag) {
  auto bad = [&](const std::string& why) {
    return ScenarioError({"--fault '" + flag + "': " + why +
                          " (ACTION:TARGET@SECONDS, e.g. kill:depot-1@23, or "
                          "netem:loss=10%,delay=50ms:all@0)"});
  };
  const auto at = flag.rfind('@');
  if (at == std::string::npos) throw bad("no @SECONDS");
  const std::string head = flag.substr(0, at), when = flag.substr(at + 1);
  char* end = nullptr;
  const double seconds = std::strtod(when.c_str(), &end);
  if (when.empty() || *end != '\0') throw bad("'" + when + "' is not a number of seconds");
  scenario::Fault f;
  const auto first = head.find(':'), last = head.rfind(':');
  if (first == std::string::npos) throw bad("no :TARGET");
  f.set_action(head.substr(0, first));
  f.set_target(head.substr(last + 1));
  if (last != first) f.set_params(head.substr(first + 1, last - first - 1));
  f.set_at_s(seconds);
  return f;
}

std::vector<FaultEvent> fault_schedule(const Scenario& s, std::vector<std::string>* problems) {
  std::vector<FaultEvent> out;
  auto fail = [&](const std::string& field, const std::string& why) {
    if (problems) problems->push_back(field + ": " + why);
  };
  for (int i = 0; i < s.faults_size(); ++i) {
    const auto& f = s.faults(i);
    const std::string at = "faults[" + std::to_string(i) + "]";
    FaultEvent e;
    const auto action = parse_fault_action(f.action());
    if (!action) {
      fail(at + ".action",
           "'" + f.action() + "' is not kill, stop, cont, restart, netem, partition or heal");
      continue;
    }
    e.action = *action;
    const auto target = parse_fault_target(f.target());
    if (!target) {
      fail(at + ".target",
           "'" + f.target() + "' is not robot-N, robot-carrying, depot-N, world or all");
      continue;
    }
    e.target = *target;
    bool ok = true;
    if (target->kind == FaultTarget::kRobot && target->index != FaultTarget::kCarrying &&
        target->index >= s.robots().count()) {
      fail(at + ".target", "'" + f.target() + "' does not exist (" +
                               std::to_string(s.robots().count()) + " robots)");
      ok = false;
    }
    if (target->kind == FaultTarget::kDepot && target->index >= s.depots().count()) {
      fail(at + ".target", "'" + f.target() + "' does not exist (" +
                               std::to_string(s.depots().count()) + " depots)");
      ok = false;
    }
    const bool network_wide = e.action == FaultAction::kNetem || e.action == FaultAction::kHeal;
    if (target->kind == FaultTarget::kAll && !network_wide) {
      fail(at + ".target", "'all' is only for netem and heal");
      ok = false;
    }
    if (target->kind == FaultTarget::kRobot && target->index == FaultTarget::kCarrying &&
        e.action != FaultAction::kKill && e.action != FaultAction::kStop &&
        e.action != FaultAction::kRestart) {
      fail(at + ".target",
           "robot-carrying names whoever carries when the fault is due: only for kill, stop, "
           "restart");
      ok = false;
    }
    if (target->kind == FaultTarget::kWorld && e.action == FaultAction::kRestart) {
      fail(at + ".target", "the world cannot be restarted: it owns the run's truth");
      ok = false;
    }
    if (e.action == FaultAction::kNetem) {
      std::string error;
      const auto n = parse_netem(f.params(), error);
      if (!n) {
        fail(at + ".params", error);
        ok = false;
      } else {
        e.netem = *n;
      }
    } else if (!f.params().empty()) {
      fail(at + ".params", "only netem takes parameters");
      ok = false;
    }
    if (!std::isfinite(f.at_s()) || f.at_s() < 0) {
      fail(at + ".at_s", "must be a time in seconds, at least 0");
      ok = false;
    }
    e.at_s = f.at_s();
    if (ok) out.push_back(e);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const FaultEvent& a, const FaultEvent& b) { return a.at_s < b.at_s; });
  return out;
}

}  // namespace swarm
