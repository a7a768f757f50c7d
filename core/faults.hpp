// Scheduled faults (docs/faults.md): what a `faults:` entry or a `--fault` flag means, checked
// once so that the engine, the launcher and the netns emulation read the same thing.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/messages.hpp"
#include "core/scenario.hpp"

namespace swarm {

enum class FaultAction : std::uint8_t { kKill, kStop, kCont, kRestart, kNetem, kPartition, kHeal };
const char* fault_action_name(FaultAction a);
std::optional<FaultAction> parse_fault_action(const std::string& s);
// Faults on a process (the others act on the network between namespaces).
inline bool is_process_fault(FaultAction a) {
  return a <= FaultAction::kRestart;
}

// tc netem settings on the links between namespaces.
struct Netem {
  double delay_ms = 0, jitter_ms = 0, loss_pct = 0, duplicate_pct = 0;
  bool empty() const {
    return delay_ms == 0 && jitter_ms == 0 && loss_pct == 0 && duplicate_pct == 0;
  }
  std::string tc_args() const;  // "delay 50ms 5ms loss 10% duplicate 1%"
  std::string flag() const;     // "delay=50ms,jitter=5ms,loss=10%,duplicate=1%"
};
// "loss=10%,delay=50ms,jitter=5ms,duplicate=1%"; nullopt and `error` set when malformed.
std::optional<Netem> parse_netem(const std::string& s, std::string& error);

struct FaultTarget {
  enum Kind : std::uint8_t { kRobot, kDepot, kWorld, kAll } kind = kAll;
  // robot-carrying: the lowest-numbered live robot carrying a resource when the fault is due
  // (the fault waits until one does).
  static constexpr std::uint32_t kCarrying = 0xFFFFFFFFu;
  std::uint32_t index = 0;
  std::string name() const;  // robot-3, robot-carrying, depot-1, world, all
};
std::optional<FaultTarget> parse_fault_target(const std::string& s);

// robot-carrying resolved, the one rule both the engine and the launcher apply: of the robots
// that carry a resource now (`carrying`, ascending), the lowest-numbered one `may_fault` accepts
// (the launcher's: its process runs, not already faulted or stopped); nothing when none, and
// the fault waits.
template <class MayFault>
std::optional<std::uint32_t> resolve_carrying(const std::vector<std::uint32_t>& carrying,
                                              MayFault&& may_fault) {
  for (std::uint32_t i : carrying)
    if (may_fault(i)) return i;
  return std::nullopt;
}

struct FaultEvent {
  FaultAction action = FaultAction::kKill;
  FaultTarget target;
  double at_s = 0;
  Netem netem;
  std::string describe() const;  // "kill:depot-1@23"
};

// "ACTION:TARGET@SECONDS" or "netem:PARAMS:TARGET@SECONDS"; throws ScenarioError naming the flag.
scenario::Fault parse_fault_flag(const std::string& flag);

// The scenario's faults, checked against its robots and depots, sorted by time (stable).
// Problems are appended to `problems`, each naming faults[i].field.
std::vector<FaultEvent> fault_schedule(const Scenario& s,
                                       std::vector<std::string>* problems = nullptr);

}  // namespace swarm
