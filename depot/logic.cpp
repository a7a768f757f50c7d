// The algorithm -> depot logic table.
#include "depot/logic.hpp"

namespace swarm::depot {
namespace {

std::variant<StaticDepot, MovingDepot> make(const Scenario& s, std::uint32_t index,
                                            const DepotSiteInfo& site) {
  const DepotConfig zone = depot_config(s, site.radius);
  const auto alg = s.algorithm();
  const bool moves = !site.central && (alg == scenario::MPFA_DYNAMIC ||
                                       alg == scenario::MPFA_GLOBAL_DYNAMIC ||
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

DepotLogic::DepotLogic(const Scenario& s, std::uint32_t index, const DepotSiteInfo& site)
    : logic_(make(s, index, site)) {}

}  // namespace swarm::depot
