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

std::size_t FaultDriver::apply_due(double tick, FaultSubject& subject) {
  std::size_t applied = 0;
  std::vector<std::size_t> still;
  for (std::size_t k = 0; k < waiting_.size(); ++k) {
    FaultEvent f = schedule_[waiting_[k]];
    if (!due(f, tick)) {  // sorted by time: nothing after it is due either
      still.insert(still.end(), waiting_.begin() + static_cast<std::ptrdiff_t>(k), waiting_.end());
      break;
    }
    if (f.target.kind == FaultTarget::kRobot && f.target.index == FaultTarget::kCarrying) {
      const auto carrier = resolve_carrying(subject.carrying(),
                                            [&](std::uint32_t i) { return subject.may_fault(i); });
      if (!carrier) {
        still.push_back(waiting_[k]);
        continue;
      }
      f.target.index = *carrier;
    }
    subject.apply(f, tick);
    ++applied;
  }
  waiting_ = std::move(still);
  return applied;
}

}  // namespace swarm
