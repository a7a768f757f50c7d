// The world: physical truth of a run. It senses for every body, applies their commands in key
// order, steps physics, arbitrates pickups and drops, checks conservation and keeps metrics.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/layout.hpp"
#include "core/messages.hpp"
#include "core/rng.hpp"
#include "core/scenario.hpp"
#include "world/event_log.hpp"
#include "world/physics.hpp"
#include "world/resources.hpp"

namespace swarm::world {

// The conservation invariant failed: the run stops with this error.
class InvariantViolation : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct WorldOptions {
  bool keep_event_lines = false;  // keep the text of the event log (for --out)
  bool record_trails = false;     // sample robot positions for the arena picture
  double trail_period_s = 1.0;
  // Distributed runs: each Sense carries the manifest of the radio messages its body must hold
  // before it acts (who in range sent how many, one tick earlier). The in-process Bus delivers
  // synchronously and needs none.
  bool radio_manifests = false;
};

struct WorldMetrics {
  std::uint32_t ticks = 0;
  double sim_seconds = 0;
  std::uint32_t resources_initial = 0;
  std::uint32_t resources_placed = 0;     // initial + replenished
  std::uint32_t resources_collected = 0;  // delivered to a final zone
  // Placed and no longer on the ground at the end of the run (the ch. 3-4 code's "collected").
  std::uint32_t resources_picked_up = 0;
  std::optional<double> time_to_fraction_s;
  double seconds_by_activity[kActivityCount] = {};  // summed over robots
  std::vector<std::uint32_t> collected_per_minute;
  std::vector<std::uint32_t> collected_per_zone;
  std::uint64_t resources_lost = 0;
  std::uint64_t resources_duplicated = 0;
  std::uint64_t contacts = 0;           // penetrating contacts Bullet reported
  std::uint64_t commands_rejected = 0;  // not finite, or out of bounds
  std::uint64_t commands_missing = 0;   // a live body sent none for a tick
  std::uint64_t pickups_refused = 0;    // lost the arbitration or out of reach
  std::uint64_t drops_refused = 0;      // a drop in the zone of a dead depot: the robot keeps it
  std::uint64_t deaths = 0, rejoins = 0;
  std::uint64_t central_deliveries =
      0;  // mpfa_central: resources full depots carried to the centre
  std::uint64_t central_trips = 0;
  std::uint64_t delivery_trips = 0;  // ch. 6: loads delivery depots unloaded
  std::string event_log_sha256;

  double collision_s() const { return seconds_by_activity[int(Activity::kAvoiding)]; }
  double search_s() const { return seconds_by_activity[int(Activity::kSearching)]; }
  double travel_s() const {
    return seconds_by_activity[int(Activity::kDeparting)] +
           seconds_by_activity[int(Activity::kReturning)];
  }
  // "Collected" as the scenario counts it (metrics.collected): delivered or picked up.
  std::uint32_t collected(scenario::CollectedCount count) const {
    return count == scenario::PICKED_UP ? resources_picked_up : resources_collected;
  }
};

struct RobotView {
  Vec2 position{0, 0};
  double heading = 0;
  bool carrying = false;
  std::vector<Vec2> trail;
};

// What the live view draws of one robot.
struct RobotState {
  Vec2 position{0, 0};
  double heading = 0;
  Activity activity = Activity::kIdle;
  bool carrying = false;
  bool alive = true;
};

class World {
 public:
  World(const Scenario& s, const Layout& layout, WorldOptions options = {});
  ~World();

  // Every body, robots then depots: key order, which is also the order commands are applied in.
  const std::vector<BodyKey>& bodies() const { return keys_; }
  std::uint32_t tick() const { return tick_; }
  double sim_time() const { return tick_ / hz_; }
  bool finished() const { return finished_; }

  // The Sense of the current tick for body `index` (position in bodies()).
  void sense(std::size_t index, Sense& out) const;
  // Applies the current tick's commands (indexed like bodies(); nullptr: none arrived), steps
  // and advances to the next tick. Throws InvariantViolation if a resource went missing.
  void step(const std::vector<const Command*>& commands);
  // Closes the event log and audits conservation one last time.
  void finish();

  // Faults. A dead body's commands are ignored and its body stays where it stopped. A robot that
  // dies drops what it carries where it stands; a dead depot keeps what it holds (counted as
  // held) and takes no deliveries until it rejoins. `why` goes into the event log.
  void set_alive(std::size_t index, bool alive, const char* why);
  bool alive(std::size_t index) const;
  bool carrying(std::uint32_t robot) const;
  // A line in the event log at the current tick (the fault history beside ordinary events).
  void note(const char* kind, const std::string& text);

  const WorldMetrics& metrics() const { return metrics_; }
  const EventLog& events() const { return events_; }
  const ResourceField& resources() const { return field_; }
  const Layout& layout() const { return layout_; }
  const Scenario& scenario() const { return scenario_; }
  std::vector<RobotView> robots() const;
  RobotState robot_state(std::uint32_t i) const;
  std::size_t robot_count() const;
  // Where depot j stands now (moving depots leave their layout site).
  Vec2 depot_position(std::uint32_t j) const;
  std::uint32_t depot_load(std::uint32_t j) const;  // held at a zone, or carried by a depot

 private:
  struct Robot;
  struct Depot;

  void apply_robot(std::uint32_t i, const Command* cmd);
  // False: no command or one the world refuses (counted); the robot idles this tick.
  bool accept(std::uint32_t i, const Command* cmd);
  void pick_up(std::uint32_t i, std::uint32_t resource);  // granted or counted as refused
  void drop(std::uint32_t i);                             // a delivery, a drop or a refusal
  void sense_depot(std::uint32_t j, Sense& out) const;
  void add_resources(const Robot& r, Sense& out) const;
  void add_robot_neighbors(std::uint32_t index, Sense& out) const;
  void add_beacons(std::uint32_t index, Sense& out) const;
  // Returns true when the depot moved.
  bool apply_depot(std::uint32_t j, const Command* cmd);
  bool move_depot(Depot& d, const Command& cmd, double vmax, bool movable);
  void transfer(std::uint32_t j, const Command& cmd);
  void collect(std::uint32_t n);
  void rebuild_depot_grid();
  void rebuild_robot_grid();
  Vec2 grid_point(std::uint32_t j) const;
  void update_oracle();
  void add_manifest(std::size_t index, Sense& out) const;
  void refresh_beacon_candidates(const Robot& r) const;
  void add_neighbors(std::uint32_t depot, Sense& out) const;
  // The robot's proximity readings (robots.collision_rule: proximity, iant).
  void add_proximity(std::uint32_t index, Sense& out) const;
  // Zone markers (also solid in Bullet) and the walls the ring sees.
  void add_proximity_bodies(const Scenario& s, const Layout& layout);
  // Calls offer(d2, j) for each solid body j (robots, then solid depots) within the collision
  // sensing radius of p, except `self`.
  template <class Offer>
  void for_each_solid_within(const Vec2& p, std::uint32_t self, Offer&& offer) const;
  void replenish();
  void check_conservation();
  void record_delivery(std::uint32_t depot);

  Scenario scenario_;
  Layout layout_;
  WorldOptions options_;
  double hz_;
  std::uint32_t tick_ = 0;
  std::uint32_t max_ticks_;
  std::uint32_t target_collected_ = 0;  // for time_to_fraction
  std::uint32_t stop_collected_ = 0;    // 0: no fraction stop
  bool finished_ = false;

  std::vector<BodyKey> keys_;
  std::vector<Robot> robots_;
  std::vector<Depot> depots_;
  ResourceField field_;
  Physics physics_;
  MovingGrid robot_grid_;
  std::unique_ptr<CellGrid> depot_grid_;  // zones, for the nearest beacons; rebuilt when one moves
  std::uint64_t depot_epoch_ = 0;
  bool moving_ = false;  // this algorithm's zones move
  std::uint32_t contact_passes_ = 1;
  bool global_ = false;         // mpfa_global_*: the world tells depots the k-means centroids
  bool traffic_rules_ = false;  // ch. 6: solid delivery depots sense the bodies around them
  std::vector<Vec2> oracle_goals_;
  std::vector<std::uint32_t> zone_ids_;      // depots robots deliver to (role kZone)
  std::vector<std::uint32_t> solid_depots_;  // delivery depots that collide (ch. 6)
  std::vector<Vec2> grid_points_;            // robots, then solid depots
  struct Marker {
    Vec2 centre;
    double radius;
  };
  std::vector<Marker> markers_;     // solid cylinders at static zones' centres
  bool proximity_ = false;          // robots read the proximity ring
  std::vector<Rect> sensed_walls_;  // arena.sensed_walls: the four walls, for the ring
  double max_solid_radius_ = 0;     // of robots and solid depots
  double depot_cell_ = 1;
  std::vector<Vec2> positions_;  // physics handles: robots, then depots
  Rng replenish_rng_;
  Rect resource_area_;
  // Radio manifests: what each body sent at the last tick, from where, and where every body was.
  struct Sent {
    BodyKey sender;
    Vec2 from;
    std::vector<RadioSend> sends;
  };
  std::vector<Sent> last_sent_;
  std::vector<Vec2> last_radio_positions_;
  EventLog events_;
  WorldMetrics metrics_;
};

}  // namespace swarm::world
