#include "core/fault_driver.hpp"

#include <utility>

namespace swarm {

FaultDriver::FaultDriver(std::vector<FaultEvent> schedule, double tick_rate_hz)
    : schedule_(std::move(schedule)), hz_(tick_rate_hz) {
  for (std::size_t i = 0; i < schedule_.size(); ++i) waiting_.push_back(i);
}

// Due at the first tick not before its time: at_s * hz, rounded up, within rounding error.
bool FaultDriver::due(const FaultEvent& f, double tick) const {
  return f.at_s * hz_ <= tick + 1e-9;
}

// Compacts waiting_ in place: what stays (not due, or no carrier yet) keeps its order.
std::size_t FaultDriver::apply_due(double tick, FaultSubject& subject) {
  std::size_t kept = 0, k = 0;
  for (; k < waiting_.size() && due(schedule_[waiting_[k]], tick); ++k) {
    FaultEvent f = schedule_[waiting_[k]];
    if (f.target.kind == FaultTarget::kRobot && f.target.index == FaultTarget::kCarrying) {
      const auto carrier = resolve_carrying(subject.carrying(),
                                            [&](std::uint32_t i) { return subject.may_fault(i); });
      if (!carrier) {
        waiting_[kept++] = waiting_[k];
        continue;
      }
      f.target.index = *carrier;
    }
    subject.apply(f, tick);
  }
  const std::size_t applied = k - kept;
  // Sorted by time: nothing after the first fault not due is due either.
  waiting_.erase(waiting_.begin() + static_cast<std::ptrdiff_t>(kept),
                 waiting_.begin() + static_cast<std::ptrdiff_t>(k));
  return applied;
}

}  // namespace swarm
