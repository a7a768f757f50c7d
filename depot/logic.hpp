// Which depot logic an algorithm runs: a static zone, or a depot that moves.
#pragma once

#include <cstdint>
#include <variant>

#include "core/messages.hpp"
#include "core/scenario.hpp"
#include "depot/dynamic_depot.hpp"
#include "depot/static_depot.hpp"

namespace swarm::depot {

// What a depot knows a priori about its place in the layout.
struct DepotSiteInfo {
  double radius = 0.25;
  bool central = false;  // the central depot of mpfa_central: a static zone for full depots
  Vec2 central_position{0, 0};
  double central_radius = 0.25;
};

// From a layout (world::Layout or anything shaped like it): depots [0, zones) are zones, any
// after them central depots.
template <class Layout>
DepotSiteInfo site_info(const Layout& l, std::uint32_t j) {
  DepotSiteInfo info;
  info.radius = l.depots[j].radius;
  info.central = j >= l.zones;
  if (l.depots.size() > l.zones) {
    info.central_position = l.depots[l.zones].position;
    info.central_radius = l.depots[l.zones].radius;
  }
  return info;
}

class DepotLogic {
 public:
  DepotLogic(const Scenario& s, std::uint32_t index, const DepotSiteInfo& site);

  Command step(const Sense& s, const Inbox& in, Outbox& out) {
    return std::visit([&](auto& d) { return d.step(s, in, out); }, logic_);
  }
  const PheromoneStore& pheromones() const {
    return std::visit([](const auto& d) -> const PheromoneStore& { return d.pheromones(); }, logic_);
  }
  const MovingDepot* moving() const { return std::get_if<MovingDepot>(&logic_); }

 private:
  std::variant<StaticDepot, MovingDepot> logic_;
};

}  // namespace swarm::depot
