// Which depots a robot may deliver to: the ones its transport has not reported dead (DDS
// liveliness lost). A robot never learns of a death from the world's ground truth.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/messages.hpp"

namespace swarm::agent {

class LiveDepots {
 public:
  void update(const Inbox& in) { down_ = in.depots_down; }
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
  std::vector<std::uint32_t> down_;
};

}  // namespace swarm::agent
