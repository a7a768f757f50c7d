// DDSA robot controller: depart to the spiral, sweep it, carry finds home, return to the find
// and resume the leg it left; collision avoidance as in the CPFA.
#include "agent/ddsa_controller.hpp"

#include <cmath>

namespace swarm::agent {
namespace {

Activity activity_of(DdsaPhase p) {
  switch (p) {
    case DdsaPhase::kStart:
    case DdsaPhase::kDeparting:
      return Activity::kDeparting;
    case DdsaPhase::kSearching:
      return Activity::kSearching;
    case DdsaPhase::kReturning:
      return Activity::kReturning;
    case DdsaPhase::kAtDepot:
      return Activity::kAtDepot;
  }
  return Activity::kIdle;
}

// Clamped legs can be shorter than the target tolerance, and waypoints inside obstacles are
// skipped; never skip more than this many legs per tick.
constexpr int kMaxLegsPerTick = 8;
// Not in the dissertation: a target not approached by kProgressM for this long is given up
// (a waypoint the odometry error put inside an obstacle, or a jam), so no robot waits forever.
constexpr double kStallSeconds = 30;
constexpr double kProgressM = 0.01;

}  // namespace

const char* ddsa_phase_name(DdsaPhase p) {
  switch (p) {
    case DdsaPhase::kStart:
      return "start";
    case DdsaPhase::kDeparting:
      return "departing";
    case DdsaPhase::kSearching:
      return "searching";
    case DdsaPhase::kReturning:
      return "returning";
    case DdsaPhase::kAtDepot:
      return "at_depot";
  }
  return "?";
}

DdsaController::DdsaController(std::uint32_t index, std::uint32_t robot_count,
                               const RobotConfig& config, double gap_m, Vec2 nest_centre, Rng rng,
                               std::uint32_t home_depot)
    : index_(index),
      config_(config),
      rng_(rng),
      home_depot_(home_depot),
      spiral_(index + 1, robot_count, gap_m, nest_centre, config.forage_area) {
  return_depot_ = home_depot;
  live_ =
      LiveDepots(config.depot_near_m, config.depot_silence_ticks, config.depots, config.depot_news);
  avoid_.set_rule(config.collision_rule);
}

bool DdsaController::inside_home_zone(const Sense& s) const {
  for (const auto& b : s.beacons)
    if (b.depot == home_depot_) return within_range(pos_, b.position, b.radius);
  return false;
}

void DdsaController::track_progress() {
  const double d = (target_ - pos_).norm();
  if (!tracking_ || target_ != tracked_ || d < best_distance_ - kProgressM) {
    tracking_ = true;
    tracked_ = target_;
    best_distance_ = d;
    best_tick_ = tick_;
  }
}

bool DdsaController::stalled() const {
  return tracking_ && tracked_ == target_ &&
         (tick_ - best_tick_) >= kStallSeconds * config_.tick_rate_hz;
}

void DdsaController::depart_to_start() {
  // Robots start around the nest: the spiral begins at its centre.
  phase_ = DdsaPhase::kDeparting;
  resuming_ = false;
  target_ = spiral_.start();
  ++goal_seq_;
  goal_remembered_ = false;
}

void DdsaController::depart_to_find() {
  // Site fidelity on every trip (ch. 7.6): the world adds the odometry error of ch. 5.6.1.
  phase_ = DdsaPhase::kDeparting;
  resuming_ = true;
  target_ = config_.forage_area.clamp(find_);
  ++goal_seq_;
  goal_remembered_ = true;
}

void DdsaController::begin_search() {
  phase_ = DdsaPhase::kSearching;
  target_ = spiral_.target();  // the leg it was on: its remaining part is swept on the way
}

void DdsaController::begin_return(const Sense& s) {
  // The closest zone (the world lists beacons nearest first).
  phase_ = DdsaPhase::kReturning;
  if (const Beacon* b = live_.nearest(s.beacons)) {
    return_depot_ = b->depot;
    return_beacon_ = *b;
  }
  ++goal_seq_;
  goal_remembered_ = false;
}

bool DdsaController::departing(const Sense& s, Motion& m) {
  track_progress();
  const bool arrived = within_range(pos_, target_, config_.target_tolerance);
  // The start is the nest: being anywhere in its zone will do, so robots do not all converge on
  // its centre. Stalled: sweep on from here.
  if (arrived || (!resuming_ && inside_home_zone(s)) || stalled()) {
    begin_search();
    return false;
  }
  m = motion::drive_to(config_, pos_, heading_, target_);
  return true;
}

bool DdsaController::searching(const Sense& s, Command& cmd, Motion& m) {
  // Only what is within reach of the path (the research code): no detours to sensed resources.
  for (const auto& r : s.resources) {
    if (has_refused_ && r.id == refused_id_) continue;
    if (within_range(r.position, pos_, config_.pickup_radius)) {
      cmd.pickup = true;
      cmd.resource = r.id;
      pickup_pending_ = true;
      pickup_id_ = r.id;
      m = {};
      return true;
    }
    break;  // nearest first: the rest are farther still
  }
  track_progress();
  const bool skip = stalled();
  for (int k = 0; k < kMaxLegsPerTick; ++k) {
    // Reached; or never reachable: inside an obstacle (walls are already clamped away), stalled.
    const Vec2 t = spiral_.target();
    if (!within_range(pos_, t, config_.target_tolerance) && !config_.blocked(t) &&
        !(skip && k == 0))
      break;
    spiral_.advance();
    if (spiral_.exhausted()) {
      spiral_.restart();  // the whole area has been swept: sweep it again from the nest
      depart_to_start();
      return false;
    }
  }
  target_ = spiral_.target();
  m = motion::drive_to(config_, pos_, heading_, target_);
  return true;
}

bool DdsaController::returning(const Sense& s, Command& cmd, Motion& m) {
  if (live_.down(return_depot_)) {  // its depot died on the way: the nearest live one instead
    const Beacon* b = live_.nearest(s.beacons);
    if (b != nullptr && b->depot != return_depot_) begin_return(s);
  }
  for (const auto& b : s.beacons)
    if (b.depot == return_depot_) return_beacon_ = b;
  // A hair inside the zone, so that the world, which checks the same distance in true
  // coordinates, agrees despite rounding.
  if (within_range(pos_, return_beacon_.position, return_beacon_.radius * (1 - 1e-9))) {
    cmd.drop = carrying_;
    phase_ = DdsaPhase::kAtDepot;
    m = {};
    return true;
  }
  // The near half of the zone rather than its centre: robots from different sides spread out.
  const Vec2 from_centre = pos_ - return_beacon_.position;
  const double d = from_centre.norm();
  const Vec2 aim =
      d > 1e-9 ? Vec2(return_beacon_.position + (0.5 * return_beacon_.radius / d) * from_centre)
               : return_beacon_.position;
  m = motion::drive_to(config_, pos_, heading_, aim);
  return true;
}

bool DdsaController::at_depot(const Sense& s) {
  // The tick after the drop: back to the find (Fig. 7.1b, State C -> A).
  if (carrying_) {
    live_.refused(return_depot_, tick_);  // it still holds its load: the zone did not take it
    begin_return(s);
  } else if (has_find_) {
    depart_to_find();
  } else {
    depart_to_start();
  }
  return false;
}

Command DdsaController::step(const Sense& s, const Inbox& in, Outbox& /*out*/) {
  tick_ = s.tick;
  pos_ = s.position;
  heading_ = s.heading;
  Command cmd;
  if (pickup_pending_) {
    pickup_pending_ = false;
    if (s.carrying && phase_ == DdsaPhase::kSearching) {
      find_ = pos_;  // it stood still while picking up: this is on the leg it leaves
      has_find_ = true;
      spiral_.mark(pos_);
      has_refused_ = false;
      begin_return(s);
    } else if (!s.carrying) {
      has_refused_ = true;  // taken by another robot, or out of reach: keep sweeping
      refused_id_ = pickup_id_;
    }
  }
  carrying_ = s.carrying;
  live_.update(tick_, pos_, s.beacons, in.depot_status);
  if (carrying_ && (phase_ == DdsaPhase::kDeparting || phase_ == DdsaPhase::kSearching))
    begin_return(s);  // whatever it holds goes home first

  Motion m;
  for (int dispatch = 0; dispatch < 4; ++dispatch) {
    bool done = true;
    switch (phase_) {
      case DdsaPhase::kStart:
        depart_to_start();
        done = false;
        break;
      case DdsaPhase::kDeparting:
        done = departing(s, m);
        break;
      case DdsaPhase::kSearching:
        done = searching(s, cmd, m);
        break;
      case DdsaPhase::kReturning:
        done = returning(s, cmd, m);
        break;
      case DdsaPhase::kAtDepot:
        done = at_depot(s);
        break;
    }
    if (done) break;
    m = {};
  }
  motion::drive(cmd, avoid_, config_, s, heading_, m, moving_phase(), activity_of(phase_), rng_);
  cmd.goal_seq = goal_seq_;
  cmd.goal_remembered = goal_remembered_;
  cmd.goal = target_;
  cmd.depot =
      phase_ == DdsaPhase::kReturning || phase_ == DdsaPhase::kAtDepot ? return_depot_ : kNoDepot;
  return cmd;
}

}  // namespace swarm::agent
