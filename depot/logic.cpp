// The algorithm -> depot logic table.
#include "depot/logic.hpp"

#include <cmath>

namespace swarm::depot {
namespace {

std::variant<StaticDepot, MovingDepot, TransportDepot> make(const Scenario& s, std::uint32_t index,
                                                            const DepotSiteInfo& site,
                                                            bool realtime) {
  DepotConfig zone = depot_config(s, site.radius);
  zone.staggered_status = realtime;
  zone.depots = site.depots;
  if (site.delivery) {
    TransportConfig t;
    t.source = site.source;
    t.destination = site.destination;
    t.capacity = site.capacity;
    t.speed = site.speed;
    t.lane_offset = s.transport().lane_offset_m();
    t.dock_source = transport_dock_distance(s, site.source_radius);
    t.dock_destination = transport_dock_distance(s, site.destination_radius);
    const double patience_s = s.transport().patience_s() > 0
                                  ? s.transport().patience_s()
                                  : 2 * std::sqrt(distance_sq(t.source, t.destination)) / t.speed;
    t.patience_ticks =
        static_cast<std::uint32_t>(std::lround(patience_s * s.timing().tick_rate_hz()));
    t.traffic = s.transport().traffic_rules();  // never with ideal transport (validate())
    t.follow_distance = s.robots().collision_sensing_radius_m();
    t.deadlock_ticks = static_cast<std::uint32_t>(std::lround(10 * s.timing().tick_rate_hz()));
    t.push_ticks = static_cast<std::uint32_t>(std::lround(0.5 * s.timing().tick_rate_hz()));
    return TransportDepot(index, t);
  }
  const auto alg = s.algorithm();
  const bool moves =
      !site.central && (alg == scenario::MPFA_DYNAMIC || alg == scenario::MPFA_GLOBAL_DYNAMIC ||
                        alg == scenario::MPFA_CENTRAL);
  if (!moves) return StaticDepot(index, zone);
  MovingDepotConfig m;
  m.speed = s.depots().speed_mps();
  m.steering = alg == scenario::MPFA_GLOBAL_DYNAMIC ? Steering::kOracle : Steering::kSightings;
  if (alg == scenario::MPFA_CENTRAL) {
    m.capacity = s.depots().capacity();
    m.central = site.central_position;
    m.central_radius = site.central_radius;
    m.transport_speed = s.depots().transport_speed_mps();
  }
  return MovingDepot(index, zone, m);
}

}  // namespace

DepotLogic::DepotLogic(const Scenario& s, std::uint32_t index, const DepotSiteInfo& site,
                       bool realtime)
    : logic_(make(s, index, site, realtime)) {}

}  // namespace swarm::depot
