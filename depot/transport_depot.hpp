// A delivery depot of ch. 6: it shuttles between its source zone and the zone above it (the
// parent in MPFA_T, the centre in the explosion network), loading up to its capacity.
#pragma once

#include <cstdint>

#include "core/messages.hpp"
#include "depot/pheromone_store.hpp"

namespace swarm::depot {

struct TransportConfig {
  Vec2 source{0, 0}, destination{0, 0};
  double capacity = 4;
  double speed = 0.16;
  double lane_offset = 0.12;  // keep right of the route, so that the two directions pass
  // Depots dock this far from a zone's centre, at its rim on the route's side, so that they
  // do not stand where searching robots drop (zone radius + depot radius + a gap), at each end.
  double dock_source = 0.3, dock_destination = 0.3;
  double arrival_tolerance = 0.03;  // pushed by others, a depot counts as there this close
  // A depot holding resources leaves after waiting this many ticks for a full load.
  std::uint32_t patience_ticks = 0;
  // Traffic rules (transport.traffic_rules): the depot starts on a lane, in the phase of that
  // lane, and on the return lane stops while a body in that lane lies ahead of it within
  // `follow_distance`, except within `free_zone` of the destination's dock (at most half the
  // lane). Stopped for `deadlock_ticks` it drives on for `push_ticks` whatever lies ahead: two
  // depots stopped for each other must not wait for ever.
  bool traffic = false;
  double follow_distance = 0.25;
  double free_zone = 2.0;
  double follow_cone = 0.5;  // rad
  std::uint32_t deadlock_ticks = 320;
  std::uint32_t push_ticks = 16;
};

// Lanes: out along S + off n -> D + off n, back along D - off n -> S - off n (n the outbound
// right normal, S and D the docks at the two zones' rims), crossing over at each dock.
enum class Haul : std::uint8_t {
  kLoading,
  kCrossingOut,
  kDelivering,
  kUnloading,
  kCrossingBack,
  kReturning
};
const char* haul_name(Haul h);

class TransportDepot {
 public:
  TransportDepot(std::uint32_t index, const TransportConfig& config);

  Command step(const Sense& s, const Inbox& in, Outbox& out);

  Haul haul() const { return haul_; }
  // Traffic rules: this tick it waits behind a body ahead.
  bool queued() const { return queued_; }
  // The lane ends: where the depot loads (source side) and unloads (destination side).
  Vec2 load_point() const;
  Vec2 unload_point() const;
  const PheromoneStore& pheromones() const { return none_; }  // it holds no waypoints

 private:
  bool blocked_ahead(const Sense& s) const;
  bool at(const Sense& s, const Vec2& p) const;         // within the arrival tolerance
  bool docked(const Sense& s, const Vec2& dock) const;  // near enough to transfer
  void start(const Sense& s, double lateral);           // the first tick
  bool advance(const Sense& s, double lateral);         // false: the phase goes on
  Command haul_command(const Sense& s) const;           // what this phase drives to
  void keep_traffic(const Sense& s, Command& cmd);      // traffic rules: queue or push on

  TransportConfig config_;
  Haul haul_ = Haul::kLoading;
  std::uint32_t waiting_since_ = 0;
  bool started_ = false;
  bool queued_ = false;
  std::uint32_t blocked_ticks_ = 0, pushing_ticks_ = 0;
  Vec2 normal_{0, 0};
  Vec2 dock_source_{0, 0}, dock_destination_{0, 0};
  PheromoneStore none_{0};
};

}  // namespace swarm::depot
