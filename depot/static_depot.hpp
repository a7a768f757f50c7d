// A static collection zone's logic: it keeps its own pheromone waypoints, takes deposits from
// robots at it and answers their requests (the decentralized model: no central store).
#pragma once

#include <cstdint>

#include "core/messages.hpp"
#include "core/scenario.hpp"
#include "depot/pheromone_store.hpp"

namespace swarm::depot {

struct DepotConfig {
  double tick_rate_hz = 32;
  double decay_rate = 0.02451;              // lambda_pd
  std::uint32_t status_period_ticks = 32;   // DepotStatus heartbeat
  double radius = 0.25;
};
DepotConfig depot_config(const Scenario& s, double radius);

class StaticDepot {
 public:
  StaticDepot(std::uint32_t index, const DepotConfig& config);

  Command step(const Sense& s, const Inbox& in, Outbox& out);

  const PheromoneStore& pheromones() const { return store_; }
  std::uint32_t index() const { return index_; }
  std::uint64_t deposits() const { return deposits_; }
  std::uint64_t replies() const { return replies_; }

 private:
  std::uint32_t index_;
  DepotConfig config_;
  PheromoneStore store_;
  std::uint64_t deposits_ = 0, replies_ = 0;
  std::vector<Waypoint> scratch_;
};

}  // namespace swarm::depot
