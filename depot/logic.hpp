// Which depot logic an algorithm runs: a static zone, or a depot that moves.
#pragma once

#include <cstdint>
#include <variant>

#include "core/messages.hpp"
#include "core/scenario.hpp"
#include "depot/dynamic_depot.hpp"
#include "depot/static_depot.hpp"
#include "depot/transport_depot.hpp"

namespace swarm::depot {

// What a depot knows a priori about its place in the layout.
struct DepotSiteInfo {
  double radius = 0.25;
  bool central = false;  // the central depot of mpfa_central: a static zone for full depots
  Vec2 central_position{0, 0};
  double central_radius = 0.25;
  // ch. 6 delivery depots: the route between two zones, capacity and speed.
  bool delivery = false;
  Vec2 source{0, 0}, destination{0, 0};
  double source_radius = 0, destination_radius = 0;  // the two zones' delivery radii
  double capacity = 0, speed = 0;
  std::uint32_t depots = 0;  // how many depots the layout has
};

// From a layout (Layout or anything shaped like it). Before ch. 6 depots [0, zones) are
// zones and any after them the central depot; in ch. 6 delivery depots carry their route.
template <class Layout>
DepotSiteInfo site_info(const Layout& l, std::uint32_t j) {
  DepotSiteInfo info;
  const auto& d = l.depots[j];
  info.radius = d.radius;
  info.depots = static_cast<std::uint32_t>(l.depots.size());
  info.central = !l.transport && j >= l.zones;
  if (!l.transport && l.depots.size() > l.zones) {
    info.central_position = l.depots[l.zones].position;
    info.central_radius = l.depots[l.zones].radius;
  }
  if (d.source >= 0 && d.destination >= 0) {
    info.delivery = true;
    info.source = l.depots[d.source].position;
    info.destination = l.depots[d.destination].position;
    info.source_radius = l.depots[d.source].radius;
    info.destination_radius = l.depots[d.destination].radius;
    info.capacity = d.capacity;
    info.speed = d.speed;
  }
  return info;
}

class DepotLogic {
 public:
  // `realtime`: statuses staggered over the period (DepotConfig::staggered_status).
  DepotLogic(const Scenario& s, std::uint32_t index, const DepotSiteInfo& site,
             bool realtime = false);

  Command step(const Sense& s, const Inbox& in, Outbox& out) {
    return std::visit([&](auto& d) { return d.step(s, in, out); }, logic_);
  }
  const PheromoneStore& pheromones() const {
    return std::visit([](const auto& d) -> const PheromoneStore& { return d.pheromones(); },
                      logic_);
  }
  const MovingDepot* moving() const { return std::get_if<MovingDepot>(&logic_); }

 private:
  std::variant<StaticDepot, MovingDepot, TransportDepot> logic_;
};

}  // namespace swarm::depot
