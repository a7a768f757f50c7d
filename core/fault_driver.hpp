// The fault schedule played in simulated time, one driver for the in-process engine and for the
// launcher's processes: what is due, in what order, and who robot-carrying is.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/faults.hpp"

namespace swarm {

// What a FaultDriver acts on: the engine's bodies or the launcher's processes.
class FaultSubject {
 public:
  virtual ~FaultSubject() = default;
  // The robots carrying a resource now, ascending.
  virtual std::vector<std::uint32_t> carrying() const = 0;
  // Whether robot `i` may take a robot-carrying fault now (the launcher's: its process runs,
  // neither faulted nor stopped).
  virtual bool may_fault(std::uint32_t i) const = 0;
  // Applies `fault`, its target resolved (never robot-carrying), at simulated `tick`.
  virtual void apply(const FaultEvent& fault, double tick) = 0;
};

class FaultDriver {
 public:
  // `schedule` as fault_schedule() returns it: sorted by time.
  FaultDriver(std::vector<FaultEvent> schedule, double tick_rate_hz);

  // Applies, in schedule order, every fault due at or before `tick` (fractional while the
  // world's clock is frozen). A robot-carrying fault with no carrier waits for a later call
  // without holding up the faults after it. Returns how many were applied.
  std::size_t apply_due(double tick, FaultSubject& subject);

  // Faults not applied yet (due after the run ended, or still waiting for a carrier).
  std::size_t pending() const { return waiting_.size(); }

 private:
  bool due(const FaultEvent& f, double tick) const;

  std::vector<FaultEvent> schedule_;
  std::vector<std::size_t> waiting_;  // indices into schedule_, in schedule order
  double hz_;
};

}  // namespace swarm
