// Plain structs of the tick protocol; they mirror idl/swarm.idl field for field, so that logic
// never sees a vendor type.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "core/small_vec.hpp"

namespace swarm {

// Small integer keys: robots 0..R-1, depots from kDepotKeyBase; "id order" is key order.
using BodyKey = std::uint32_t;
inline constexpr BodyKey kDepotKeyBase = 1u << 20;
inline constexpr BodyKey kBroadcast = 0xFFFFFFFFu;
inline constexpr BodyKey robot_key(std::uint32_t index) {
  return index;
}
inline constexpr BodyKey depot_key(std::uint32_t index) {
  return kDepotKeyBase + index;
}
inline constexpr bool is_depot(BodyKey k) {
  return k >= kDepotKeyBase && k < 0xFFFF0000u;
}
inline constexpr std::uint32_t body_index(BodyKey k) {
  return is_depot(k) ? k - kDepotKeyBase : k;
}
std::string body_name(BodyKey k);  // "robot-3", "depot-1"

// Radio topics whose delivery is complete by construction (the world's manifests count them).
// Pose is telemetry: no logic reads it, so it is outside the completeness rule.
enum class Topic : std::uint8_t { kPheromone = 0, kDepotStatus = 1 };
inline constexpr int kCountedTopics = 2;
// Who listens to what: robots hear depots' Pheromone replies and DepotStatus; depots hear
// robots' Pheromone visits. The Bus and the world's manifests both follow this rule.
inline constexpr bool receives(BodyKey receiver, Topic t) {
  return is_depot(receiver) ? t == Topic::kPheromone : true;
}
// The tick stamped on discovery probes, which carry no protocol content, and the group
// addresses probes use.
inline constexpr std::uint32_t kHelloTick = 0xFFFFFFFFu;
inline constexpr BodyKey kAllRobots = 0xFFFFFFFEu;
inline constexpr BodyKey kAllDepots = 0xFFFFFFFDu;
inline constexpr std::uint32_t kNoDepot = 0xFFFFFFFFu;

// What a robot is doing this tick: the world sums these into search, travel and collision time.
enum class Activity : std::uint8_t {
  kIdle = 0,
  kDeparting = 1,
  kSearching = 2,
  kSurveying = 3,
  kReturning = 4,
  kAtDepot = 5,
  kAvoiding = 6,
};
inline constexpr int kActivityCount = 7;
const char* activity_name(Activity a);

struct SensedResource {
  std::uint32_t id = 0;
  Vec2 position{0, 0};  // in the robot's believed frame
};

struct Neighbor {
  Vec2 offset{0, 0};  // the other robot's position minus mine
};

// A collection zone's beacon, as the robot perceives it (believed frame).
struct Beacon {
  std::uint32_t depot = 0;  // depot index
  Vec2 position{0, 0};
  double radius = 0;
  bool open = true;  // takes deliveries now (false while the depot travels to the central depot)
};

// Distributed mode: how many counted messages a sender within range published at tick-1 for
// this receiver (addressed to it, or to all).
struct RadioCount {
  BodyKey sender = 0;
  std::uint16_t counts[kCountedTopics] = {0, 0};
};

// How many counted messages a body published this tick for one recipient (kBroadcast: all).
struct RadioSend {
  BodyKey to = kBroadcast;
  std::uint16_t counts[kCountedTopics] = {0, 0};
};

// World -> one body, at the start of a tick.
struct Sense {
  std::uint32_t tick = 0;
  BodyKey body = 0;
  Vec2 position{0, 0};  // believed (odometry) position
  double heading = 0;
  Vec2 radio_position{0, 0};  // true position: stamped on radio messages by the node, not logic
  bool carrying = false;
  std::uint32_t carried_density = 0;  // resources near the carried one when it was picked up (c)
  std::uint32_t load = 0;             // depots: resources held here
  // Global information, only for mpfa_global_*: the centroid the world's k-means gives this
  // depot. No other algorithm may read it.
  bool has_oracle_goal = false;
  Vec2 oracle_goal{0, 0};
  SmallVec<SensedResource, 8> resources;
  SmallVec<Neighbor, 8> neighbors;
  SmallVec<Beacon, 4> beacons;  // the nearest zones, nearest first
  // The foot-bot's 24 proximity readings (core/proximity.hpp), ray i at 7.5 + 15 i degrees
  // from the heading; filled only for robots whose collision rule reads them.
  SmallVec<double, 24> proximity;
  std::vector<RadioCount> manifest;
};

// Body -> world: what it does during this tick.
struct Command {
  std::uint32_t tick = 0;
  BodyKey body = 0;
  double linear_speed = 0;   // m/s along the heading
  double angular_speed = 0;  // rad/s
  bool pickup = false;
  std::uint32_t resource = 0;
  bool drop = false;
  Activity activity = Activity::kIdle;
  // A new goal_seq with goal_remembered starts a return to a remembered place: the world draws
  // the odometry error of ch. 5.6.1 once for it.
  std::uint32_t goal_seq = 0;
  bool goal_remembered = false;
  Vec2 goal{0, 0};
  std::uint32_t depot = kNoDepot;  // the depot a returning robot heads for (the world logs changes)
  std::vector<RadioSend> sends;    // filled by the Bus from the tick's radio messages
};

struct Waypoint {
  Vec2 position{0, 0};
  double strength = 0;
  std::uint32_t density = 0;  // c at the place it marks
  bool operator==(const Waypoint&) const = default;
};

enum class PheromoneKind : std::uint8_t { kVisit = 0, kReply = 1 };

// What a body has learned of one depot's life, and at which tick (radio.depot_news): passed
// on by depots and robots so that the news of a death spreads with the swarm's own traffic.
struct DepotNews {
  std::uint32_t depot = 0;  // depot index
  std::uint32_t tick = 0;   // when the evidence was seen
  bool alive = false;       // heard it (alive) or found it silent or refusing (dead)
};

// Robot <-> depot exchange, only while the robot is at that depot.
struct Pheromone {
  std::uint32_t tick = 0;
  BodyKey sender = 0;
  BodyKey to = kBroadcast;
  std::uint32_t seq = 0;
  Vec2 sender_position{0, 0};  // true position at `tick`: what range filters test
  PheromoneKind kind = PheromoneKind::kVisit;
  bool request = false;       // visit: send me your waypoint list
  bool has_sighting = false;  // visit: where I last found resources (for dynamic depots)
  Waypoint sighting;
  std::vector<Waypoint> waypoints;  // visit: laid pheromone (0 or 1); reply: the live list
  std::vector<DepotNews> news;      // what the sender knows of depots that have died
};

struct DepotStatus {
  std::uint32_t tick = 0;
  BodyKey depot = 0;
  std::uint32_t seq = 0;
  Vec2 sender_position{0, 0};
  Vec2 position{0, 0};
  double radius = 0;
  std::uint32_t load = 0;
  std::uint32_t waypoints = 0;
  std::vector<DepotNews> news;  // what this depot knows of depots that have died
};

enum class RunPhase : std::uint8_t { kHello = 0, kRunning = 1, kFinished = 2 };

// World -> all: the clock and the phase of the run.
struct Clock {
  std::uint32_t tick = 0;
  double sim_time_s = 0;
  RunPhase phase = RunPhase::kHello;
};

struct Pose {
  std::uint32_t tick = 0;
  BodyKey body = 0;
  Vec2 position{0, 0};
  double heading = 0;
  Activity activity = Activity::kIdle;
  bool carrying = false;
};

// Radio messages a body holds for the coming tick, each list in (sender, seq) order. Nothing
// else reaches a body: it learns of a depot's death by its silence (agent/live_depots.hpp).
struct Inbox {
  std::vector<Pheromone> pheromones;
  std::vector<DepotStatus> depot_status;
  void clear() {
    pheromones.clear();
    depot_status.clear();
  }
};

// The per-recipient counts of a tick's radio messages, in recipient order.
std::vector<RadioSend> count_sends(const std::vector<Pheromone>& pheromones,
                                   const std::vector<DepotStatus>& status);

// What a body's logic emits in one tick besides its Command.
struct Outbox {
  std::vector<Pheromone> pheromones;
  std::vector<DepotStatus> depot_status;
  void clear() {
    pheromones.clear();
    depot_status.clear();
  }
};

}  // namespace swarm
