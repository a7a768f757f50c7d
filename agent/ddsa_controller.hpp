// The searching robot of the DDSA (ch. 7.6, Fig. 7.1b): pure logic, a function of (own state,
// this tick's Sense). It follows its arm of the interlocking spirals, carries each find straight
// to the nest, returns to where it found it (site fidelity on every trip) and resumes the spiral
// leg it left. No radio: the Outbox stays empty; the Inbox only says which depots are dead.
#pragma once

#include <cstdint>

#include "agent/cpfa_controller.hpp"
#include "agent/ddsa_spiral.hpp"
#include "agent/live_depots.hpp"
#include "agent/motion.hpp"
#include "core/geometry.hpp"
#include "core/messages.hpp"
#include "core/rng.hpp"

namespace swarm::agent {

enum class DdsaPhase : std::uint8_t { kStart, kDeparting, kSearching, kReturning, kAtDepot };
const char* ddsa_phase_name(DdsaPhase p);

class DdsaController {
 public:
  // index is the robot's 0-based index (the spiral's i is index + 1) of robot_count (r);
  // gap_m is g; the spirals are centred on nest_centre (believed frame), the home depot's zone.
  DdsaController(std::uint32_t index, std::uint32_t robot_count, const RobotConfig& config,
                 double gap_m, Vec2 nest_centre, Rng rng, std::uint32_t home_depot);

  // One tick, as CpfaController::step; `in` is not read and `out` is left empty.
  Command step(const Sense& s, const Inbox& in, Outbox& out);

  std::uint32_t index() const { return index_; }
  DdsaPhase phase() const { return phase_; }
  // Travelling to a remembered place (the last find), not to the spiral's start.
  bool resuming() const { return resuming_; }
  bool avoiding() const { return avoid_.active(); }
  bool has_find() const { return has_find_; }
  Vec2 find_position() const { return find_; }  // where the last resource was picked up
  Vec2 target() const { return target_; }       // trip target, or the spiral leg's end
  const DdsaSpiral& spiral() const { return spiral_; }
  std::uint32_t return_depot() const { return return_depot_; }

 private:
  using Motion = motion::Motion;
  bool moving_phase() const {
    return phase_ == DdsaPhase::kDeparting || phase_ == DdsaPhase::kSearching ||
           phase_ == DdsaPhase::kReturning;
  }
  bool inside_home_zone(const Sense& s) const;
  // No progress towards target_ for kStallSeconds (a crowd, or a target it cannot reach).
  void track_progress();
  bool stalled() const;

  // Phase handlers return false when they changed phase and the tick must be re-dispatched.
  bool departing(const Sense& s, Motion& m);
  bool searching(const Sense& s, Command& cmd, Motion& m);
  bool returning(const Sense& s, Command& cmd, Motion& m);
  bool at_depot(const Sense& s);

  void depart_to_start();
  void depart_to_find();
  void begin_search();
  void begin_return(const Sense& s);

  std::uint32_t index_;
  RobotConfig config_;
  Rng rng_;  // the DDSA draws only the proximity rule's forward delays
  std::uint32_t home_depot_;
  DdsaSpiral spiral_;

  std::uint32_t tick_ = 0;
  Vec2 pos_{0, 0};
  double heading_ = 0;
  DdsaPhase phase_ = DdsaPhase::kStart;
  bool carrying_ = false;
  bool pickup_pending_ = false;
  std::uint32_t pickup_id_ = 0;
  bool has_refused_ = false;  // the last refused pickup, not retried
  std::uint32_t refused_id_ = 0;

  Vec2 target_{0, 0};
  bool resuming_ = false;
  std::uint32_t goal_seq_ = 0;
  bool goal_remembered_ = false;

  Vec2 tracked_{0, 0};  // the target progress is measured towards
  double best_distance_ = 0;
  std::uint32_t best_tick_ = 0;
  bool tracking_ = false;

  bool has_find_ = false;  // the place to return to after delivering
  Vec2 find_{0, 0};

  std::uint32_t return_depot_ = 0;
  Beacon return_beacon_;

  motion::Avoidance avoid_;
  LiveDepots live_;
};

}  // namespace swarm::agent
