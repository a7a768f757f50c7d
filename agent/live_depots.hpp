// Which depots a robot may deliver to, from what it hears and sees itself. A live depot says so
// every status period (DepotStatus), but only to robots in range: a robot that has stood near a
// depot for two periods without a word, or whose drop it refused, takes it for dead until it
// hears it again. Neither the world nor DDS liveliness tells a robot of a death far away; with
// radio.depot_news, depots and robots pass on what they have learned (core/depot_news.hpp), so
// a robot hears of it from the depots it passes and visits.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "core/depot_news.hpp"
#include "core/geometry.hpp"
#include "core/messages.hpp"

namespace swarm::agent {

class LiveDepots {
 public:
  LiveDepots() = default;
  // near_m: well inside the communication radius, so that a live depot is surely heard there;
  // silence_ticks: how long it may say nothing to a robot that near.
  // depots: how many the scenario has; spread: pass news on and take it from others.
  LiveDepots(double near_m, std::uint32_t silence_ticks, std::uint32_t depots, bool spread)
      : near_m_(near_m), silence_ticks_(silence_ticks), spread_(spread), board_(depots) {}

  // Once per tick: `me` and the beacons in the robot's own (odometry) frame, `heard` this tick's
  // DepotStatus messages.
  template <class Beacons>
  void update(std::uint32_t tick, const Vec2& me, const Beacons& beacons,
              const std::vector<DepotStatus>& heard) {
    for (const auto& d : heard) {
      board_.alive(body_index(d.depot), tick);
      learn(d.news);
    }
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
      if (tick - since >= silence_ticks_) board_.dead(b.depot, tick);
      near[n++] = {b.depot, since};
    }
    near_ = near;
    near_count_ = n;
  }
  // It refused a drop into its zone: a live, open depot takes every delivery.
  void refused(std::uint32_t depot, std::uint32_t tick) { board_.dead(depot, tick); }
  // What another body passed on (a depot's status or reply).
  void learn(const std::vector<DepotNews>& news) {
    if (spread_) board_.merge(news);
  }
  // What this robot passes on to the depot it visits.
  void news(std::vector<DepotNews>& out) const {
    if (spread_)
      board_.news(out);
    else
      out.clear();
  }

  bool down(std::uint32_t depot) const { return board_.down(depot); }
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
  static constexpr std::size_t kMaxNear = 8;  // more than a Sense lists beacons

  double near_m_ = 1.0;
  std::uint32_t silence_ticks_ = 64;
  std::array<Watch, kMaxNear> near_{};
  std::size_t near_count_ = 0;
  bool spread_ = false;
  DepotNewsBoard board_;
};

}  // namespace swarm::agent
