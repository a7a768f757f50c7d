// A static collection zone's logic: it keeps its own pheromone waypoints, takes deposits from
// robots at it and answers their requests (the decentralized model: no central store).
#pragma once

#include <cstdint>

#include "core/depot_news.hpp"
#include "core/messages.hpp"
#include "core/scenario.hpp"
#include "depot/pheromone_store.hpp"

namespace swarm::depot {

struct DepotConfig {
  double tick_rate_hz = 32;
  double decay_rate = 0.02451;             // lambda_pd
  std::uint32_t status_period_ticks = 32;  // DepotStatus heartbeat
  double radius = 0.25;
  // Real time: each depot sends its status at its own phase of the period, and on the first tick
  // it acts on at or after it (it may skip ticks). Otherwise every depot at tick % period == 0,
  // which in real time made all depots' statuses and their acknowledgements one burst.
  bool staggered_status = false;
  std::uint32_t depots = 0;  // in the layout
  bool depot_news = true;    // radio.depot_news: pass on what robots tell of dead depots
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
  bool status_due(std::uint32_t tick);
  // What visitors told of dead depots, with this one alive at `tick` (radio.depot_news).
  void tell_news(std::uint32_t tick, std::vector<DepotNews>& out);

  std::uint32_t index_;
  DepotConfig config_;
  PheromoneStore store_;
  std::uint64_t deposits_ = 0, replies_ = 0;
  std::uint32_t next_status_ = 0;  // staggered_status: the first tick due
  DepotNewsBoard news_;            // what visiting robots told of depots that died
  std::vector<Waypoint> scratch_;
};

}  // namespace swarm::depot
