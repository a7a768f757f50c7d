// Which depots a robot may deliver to, from what it hears and sees itself. A live depot says so
// every status period (DepotStatus), but only to robots in range: a robot that has stood near a
// depot for two periods without a word, or whose drop it refused, takes it for dead until it
// hears it again. Nothing tells a robot of a death far away: not the world, not DDS liveliness.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "core/messages.hpp"

namespace swarm::agent {

class LiveDepots {
 public:
  LiveDepots() = default;
  // near_m: well inside the communication radius, so that a live depot is surely heard there;
  // silence_ticks: how long it may say nothing to a robot that near.
  LiveDepots(double near_m, std::uint32_t silence_ticks) : near_m_(near_m), silence_ticks_(silence_ticks) {}

  // Once per tick: `me` and the beacons in the robot's own (odometry) frame, `heard` this tick's
  // DepotStatus messages.
  template <class Beacons>
  void update(std::uint32_t tick, const Vec2& me, const Beacons& beacons, const std::vector<DepotStatus>& heard) {
    for (const auto& d : heard) set_down(body_index(d.depot), false);
    std::array<Watch, kMaxNear> near{};
    std::size_t n = 0;
    for (const auto& b : beacons) {
      if (n == kMaxNear) break;
      if (!within_range(me, b.position, near_m_)) continue;  // out of range: silence says nothing
      std::uint32_t since = tick;
      for (std::size_t k = 0; k < near_count_; ++k)
        if (near_[k].depot == b.depot) since = near_[k].since;
      for (const auto& d : heard)
        if (body_index(d.depot) == b.depot) since = tick;
      if (tick - since >= silence_ticks_) set_down(b.depot, true);
      near[n++] = {b.depot, since};
    }
    near_ = near;
    near_count_ = n;
  }
  // It refused a drop into its zone: a live, open depot takes every delivery.
  void refused(std::uint32_t depot) { set_down(depot, true); }

  bool down(std::uint32_t depot) const { return std::binary_search(down_.begin(), down_.end(), depot); }
  // The nearest beacon of a live depot (beacons come nearest first); when every listed depot is
  // down, the nearest: the robot waits there rather than wander with its load.
  template <class Beacons>
  const Beacon* nearest(const Beacons& beacons) const {
    for (const auto& b : beacons)
      if (!down(b.depot)) return &b;
    return beacons.empty() ? nullptr : &beacons[0];
  }

 private:
  struct Watch {
    std::uint32_t depot;
    std::uint32_t since;  // near it, and not heard, since this tick
  };
  void set_down(std::uint32_t depot, bool is_down) {
    auto it = std::lower_bound(down_.begin(), down_.end(), depot);
    const bool listed = it != down_.end() && *it == depot;
    if (is_down && !listed) down_.insert(it, depot);
    if (!is_down && listed) down_.erase(it);
  }

  static constexpr std::size_t kMaxNear = 8;  // more than a Sense lists beacons

  double near_m_ = 1.0;
  std::uint32_t silence_ticks_ = 64;
  std::array<Watch, kMaxNear> near_{};
  std::size_t near_count_ = 0;
  std::vector<std::uint32_t> down_;  // ascending
};

}  // namespace swarm::agent
