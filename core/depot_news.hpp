// What one body knows of each depot's life, as the newest evidence seen or heard: a depot heard
// at tick t was alive at t, one found silent or refusing at t was dead at t (of the two at one
// tick, dead: a refusal comes after that tick's status). Robots and depots
// pass on their evidence of depots that have died (radio.depot_news) and keep the newer of
// theirs and what they hear, so the news of a death and of a return spreads with the traffic
// and every body that hears both ends with the same view.
#pragma once

#include <cstdint>
#include <vector>

#include "core/messages.hpp"

namespace swarm {

class DepotNewsBoard {
 public:
  DepotNewsBoard() = default;
  explicit DepotNewsBoard(std::uint32_t depots) : seen_(depots) {}

  // What this body saw itself (a depot it heard or found dead: one the world or a link vouches
  // for).
  void alive(std::uint32_t depot, std::uint32_t tick) { note({depot, tick, true}, true); }
  void dead(std::uint32_t depot, std::uint32_t tick) { note({depot, tick, false}, true); }
  // Evidence from another body; items naming no depot of the scenario are ignored.
  void merge(const std::vector<DepotNews>& news) {
    for (const auto& n : news) note(n, false);
  }

  bool down(std::uint32_t depot) const {
    return depot < seen_.size() && seen_[depot].dead && seen_[depot].dead >= seen_[depot].alive;
  }
  // What to pass on: the newest evidence of each depot that anyone has found dead (the others'
  // life is news to nobody), in depot order.
  void news(std::vector<DepotNews>& out) const {
    out.clear();
    for (std::uint32_t d = 0; d < seen_.size(); ++d) {
      const Seen& s = seen_[d];
      if (!s.dead) continue;
      const bool dead = s.dead >= s.alive;
      out.push_back({d, (dead ? s.dead : s.alive) - 1, !dead});
    }
  }

 private:
  struct Seen {
    std::uint32_t alive = 0, dead = 0;  // tick + 1 of the newest evidence; 0: none
  };
  void note(const DepotNews& n, bool own) {
    if (n.tick == kHelloTick) return;  // kHelloTick + 1 would wrap
    if (n.depot >= seen_.size()) {
      if (!own) return;
      seen_.resize(n.depot + 1);
    }
    std::uint32_t& t = n.alive ? seen_[n.depot].alive : seen_[n.depot].dead;
    if (n.tick + 1 > t) t = n.tick + 1;
  }
  std::vector<Seen> seen_;
};

}  // namespace swarm
