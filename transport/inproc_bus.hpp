// The in-process Bus: every body and the world in one address space, the same protocol as DDS.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/spatial_grid.hpp"
#include "transport/bus.hpp"

namespace swarm::transport {

// Delivery is synchronous: end_tick(t) hands every radio message stamped t to the bodies in
// range of its sender (positions from the Senses of t), so completeness holds by construction.
class InprocBus {
 public:
  // `bodies` in key order; radio messages reach receivers within `radius` of the sender;
  // `area` bounds every position (the arena).
  InprocBus(std::vector<BodyKey> bodies, double communication_radius, const Rect& area);
  ~InprocBus();

  BodyLink& body(BodyKey key);
  ServerLink& world();
  // publish() without the copy: the body reads `sense` in place, so it must outlive the body's
  // send of that tick. The engine senses and steps each body in turn, into one hot buffer.
  void lend(const Sense& sense);
  // Delivers everything stamped `tick`; call after every body has sent at `tick`.
  void end_tick(std::uint32_t tick);

  struct Stats {
    std::uint64_t senses = 0, commands = 0, pheromones = 0, depot_status = 0;
    std::uint64_t radio_deliveries = 0, radio_out_of_range = 0;
  };
  const Stats& stats() const { return stats_; }

 private:
  class Body;
  class World;
  struct Slot;
  Body& at(BodyKey key);
  Slot& slot(BodyKey key);
  void note_sense(Slot& s, const Sense& sense);

  std::vector<Body> bodies_;  // key order; never resized after construction
  std::size_t robots_ = 0;    // keys 0..robots_-1 are robots, dense
  std::unique_ptr<World> world_link_;
  double radius_;
  std::vector<Pheromone> pending_pheromones_;
  std::vector<DepotStatus> pending_status_;
  MovingGrid receivers_;  // robots by radio position, for broadcasts
  std::vector<Vec2> receiver_positions_;
  Stats stats_;
};

}  // namespace swarm::transport
