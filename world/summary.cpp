// The summary keys documented in README.md (Results).
#include "world/summary.hpp"

namespace swarm::world {

nlohmann::json run_summary(const Scenario& s, const Layout& layout, const WorldMetrics& m) {
  nlohmann::json j;
  j["scenario"] = s.name();
  j["algorithm"] = algorithm_name(s.algorithm());
  j["distribution"] = distribution_name(s.resources().distribution());
  j["seed"] = s.seed();
  j["robots"] = layout.robots.size();
  j["depots"] = layout.depots.size();
  j["arena_m2"] = layout.arena.width() * layout.arena.height();
  j["resources_placed"] = m.resources_placed;
  j["resources_collected"] = m.resources_collected;
  j["resources_picked_up"] = m.resources_picked_up;
  j["collected"] = m.collected(s.metrics().collected());
  j["collected_count"] = s.metrics().collected() == scenario::PICKED_UP ? "picked_up" : "delivered";
  j["sim_seconds"] = m.sim_seconds;
  j["ticks"] = m.ticks;
  j["time_to_fraction_s"] =
      m.time_to_fraction_s ? nlohmann::json(*m.time_to_fraction_s) : nlohmann::json();
  j["fraction"] = s.metrics().fraction();
  j["collision_s"] = m.collision_s();
  j["search_s"] = m.search_s();
  j["travel_s"] = m.travel_s();
  j["resources_lost"] = m.resources_lost;
  j["resources_duplicated"] = m.resources_duplicated;
  j["event_log_sha256"] = m.event_log_sha256;
  j["collected_per_minute"] = m.collected_per_minute;
  j["collected_per_zone"] = m.collected_per_zone;
  nlohmann::json by_activity;
  for (int a = 0; a < kActivityCount; ++a)
    by_activity[activity_name(static_cast<Activity>(a))] = m.seconds_by_activity[a];
  j["seconds_by_activity"] = by_activity;
  j["contacts"] = m.contacts;
  j["commands_rejected"] = m.commands_rejected;
  j["commands_missing"] = m.commands_missing;
  j["pickups_refused"] = m.pickups_refused;
  j["drops_refused"] = m.drops_refused;
  j["deaths"] = m.deaths;
  j["rejoins"] = m.rejoins;
  if (layout.transport) {
    std::uint64_t to_zones = 0;
    for (auto z : m.collected_per_zone) to_zones += z;
    j["delivered_to_zones"] = to_zones;  // by searching robots; collected counts the centre only
    j["delivery_trips"] = m.delivery_trips;
    j["ideal_transport"] = s.transport().ideal();
    j["traffic_rules"] = s.transport().traffic_rules();
  }
  if (s.algorithm() == scenario::MPFA_CENTRAL) {
    j["central_deliveries"] = m.central_deliveries;
    j["central_trips"] = m.central_trips;
  }
  return j;
}

}  // namespace swarm::world
