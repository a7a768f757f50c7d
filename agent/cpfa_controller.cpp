// CPFA / MPFA robot controller: travel, uninformed and informed correlated walks, giving up,
// density sensing, site fidelity, pheromone laying and following, collision avoidance.
#include "agent/cpfa_controller.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::agent {
namespace {

constexpr double kWallTurn = 37.5 * kPi / 180.0;  // the research code's turn at the forage edge

Activity activity_of(Phase p) {
  switch (p) {
    case Phase::kStart:
    case Phase::kDeparting:
      return Activity::kDeparting;
    case Phase::kSearching:
      return Activity::kSearching;
    case Phase::kSurveying:
      return Activity::kSurveying;
    case Phase::kReturning:
      return Activity::kReturning;
    case Phase::kAtDepot:
      return Activity::kAtDepot;
  }
  return Activity::kIdle;
}

}  // namespace

double poisson_cdf(double k, double lambda) {
  if (k < 0) return 0.0;
  const auto n = static_cast<long>(std::floor(k));
  double term = 1.0, sum = 1.0;
  for (long i = 1; i <= n; ++i) {
    term *= lambda / static_cast<double>(i);
    sum += term;
  }
  return std::exp(-lambda) * sum;
}

const char* phase_name(Phase p) {
  switch (p) {
    case Phase::kStart:
      return "start";
    case Phase::kDeparting:
      return "departing";
    case Phase::kSearching:
      return "searching";
    case Phase::kSurveying:
      return "surveying";
    case Phase::kReturning:
      return "returning";
    case Phase::kAtDepot:
      return "at_depot";
  }
  return "?";
}

RobotConfig robot_config(const Scenario& s) {
  RobotConfig c;
  const auto& r = s.robots();
  c.tick_rate_hz = s.timing().tick_rate_hz();
  c.forward_speed = r.forward_speed_mps();
  c.rotation_speed = r.rotation_speed_radps();
  c.search_step = r.search_step_m();
  c.pickup_radius = r.pickup_radius_m();
  c.avoidance_step = r.avoidance_step_m();
  c.target_tolerance = r.target_tolerance_m();
  c.angle_tolerance = r.angle_tolerance_rad();
  c.survey = r.survey();
  c.collision_rule = r.collision_rule();
  c.avoidance_cone = r.avoidance_cone_deg() * kPi / 180;
  c.avoidance_delay_min = r.avoidance_delay_min_s();
  c.avoidance_delay_max = r.avoidance_delay_max_s();
  c.probability_check_ticks = std::max<std::uint32_t>(
      1, static_cast<std::uint32_t>(
             std::lround(s.timing().probability_check_period_s() * c.tick_rate_hz)));
  c.informed_clock_in_steps = s.timing().informed_decay_clock() == scenario::STEPS;
  c.informed_turn = r.informed_turn() == scenario::EQ_5_2 ? InformedTurn::kEq52
                    : s.algorithm() == scenario::CPFA     ? InformedTurn::kCpfaFolder
                                                          : InformedTurn::kMpfaFolders;
  c.clock_start = s.timing().controller_clock_start();
  c.timed_search_steps = r.search_steps() == scenario::TIMED;
  c.informed_trip_patience = r.informed_trip_patience();
  c.search_step_patience = r.search_step_patience();
  const auto half_second = static_cast<std::uint32_t>(std::lround(0.5 * c.tick_rate_hz));
  c.search_period_ticks = std::max<std::uint32_t>(1, half_second);
  c.reply_timeout_ticks = std::max<std::uint32_t>(
      1, static_cast<std::uint32_t>(std::lround(r.depot_reply_timeout_s() * c.tick_rate_hz)));
  // Half the communication radius: a live depot's status, sent every period, surely reaches
  // there; two periods: one may fall just before the robot came near.
  c.depot_near_m = s.radio().communication_radius_m() / 2;
  c.depot_silence_ticks =
      2 * std::max<std::uint32_t>(1, static_cast<std::uint32_t>(std::lround(
                                         s.radio().depot_status_period_s() * c.tick_rate_hz)));
  c.depot_news = s.radio().depot_news();
  c.forage_area =
      Rect::centred(s.arena().width_m(), s.arena().height_m()).inset(s.arena().forage_inset_m());
  if (s.algorithm() == scenario::MPFA_CENTRAL) {
    // Twice the longest round trip a depot makes to the central depot, from the arena's corner.
    const double corner = std::hypot(s.arena().width_m(), s.arena().height_m()) / 2;
    c.closed_patience_ticks = static_cast<std::uint32_t>(
        std::ceil(2 * (2 * corner / s.depots().transport_speed_mps()) * c.tick_rate_hz));
  }
  for (const auto& o : s.obstacles()) {
    const double hw = o.width_m() / 2 + r.radius_m(), hh = o.height_m() / 2 + r.radius_m();
    c.obstacles.push_back(
        {o.centre().x() - hw, o.centre().y() - hh, o.centre().x() + hw, o.centre().y() + hh});
  }
  return c;
}

CpfaController::CpfaController(std::uint32_t index, const ForagingParams& params,
                               const RobotConfig& config, Rng rng, std::uint32_t home_depot)
    : index_(index), p_(params), config_(config), rng_(rng), home_depot_(home_depot) {
  return_depot_ = home_depot;
  live_ =
      LiveDepots(config.depot_near_m, config.depot_silence_ticks, config.depots, config.depot_news);
  avoidance_.set_rule(config.collision_rule);
}

CpfaController::Motion CpfaController::drive_to(const Vec2& target) const {
  return motion::drive_to(config_, pos_, heading_, target);
}

CpfaController::Motion CpfaController::rotate(double& remaining) const {
  return motion::rotate(config_, remaining);
}

double CpfaController::turning_sd() const {
  if (!informed_search_) return p_.sigma;
  const double steps = static_cast<double>(search_steps_);
  if (config_.informed_turn == InformedTurn::kCpfaFolder)
    return p_.sigma + (2 * kTwoPi - p_.sigma) * std::exp(-p_.lambda_id * steps);
  const double t = config_.informed_clock_in_steps
                       ? static_cast<double>(search_steps_)
                       : (tick_ - search_start_tick_) / config_.tick_rate_hz;
  return p_.sigma + (kTwoPi - p_.sigma) * std::exp(-p_.lambda_id * t);  // eq. 5.2
}

void CpfaController::depart_uninformed() {
  // Algorithm 1 line 1 / 18: a uniformly random direction, travelled until p_s says search.
  phase_ = Phase::kDeparting;
  informed_trip_ = false;
  const double theta = rng_.uniform(0.0, kTwoPi);
  target_ = config_.forage_area.ray_exit(config_.forage_area.clamp(pos_), theta);
  ++goal_seq_;
  goal_remembered_ = false;
}

void CpfaController::depart_informed(const Vec2& goal) {
  phase_ = Phase::kDeparting;
  informed_trip_ = true;
  target_ = config_.forage_area.clamp(goal);
  trip_deadline_ = deadline(target_, config_.informed_trip_patience);
  ++goal_seq_;
  goal_remembered_ = true;  // the world applies the odometry error of ch. 5.6.1 to this trip
  has_fidelity_ = false;    // a remembered place is used once; a new find sets a new one
}

std::optional<std::uint32_t> CpfaController::deadline(const Vec2& goal, double patience) const {
  if (patience <= 0) return std::nullopt;
  // A half turn on the spot and the straight drive, times the patience.
  const double straight_s =
      std::sqrt(distance_sq(pos_, goal)) / config_.forward_speed + kPi / config_.rotation_speed;
  return tick_ +
         static_cast<std::uint32_t>(std::ceil(patience * straight_s * config_.tick_rate_hz));
}

void CpfaController::begin_search(bool informed) {
  phase_ = Phase::kSearching;
  informed_search_ = informed;
  search_start_tick_ = tick_;
  search_steps_ = 0;
  step_active_ = false;
}

double CpfaController::search_turn() {
  if (config_.informed_turn != InformedTurn::kMpfaFolders || !informed_search_)
    return rng_.normal(0.0, turning_sd());
  // The MPFA folders: the decay blends the drawn turn towards 2 pi, that is, no turn at all.
  const double r = rng_.normal(0.0, p_.sigma);
  return wrap_angle(r +
                    (kTwoPi - r) * std::exp(-p_.lambda_id * static_cast<double>(search_steps_)));
}

void CpfaController::next_search_step() {
  double theta = heading_ + search_turn();
  Vec2 next = pos_ + config_.search_step * unit(theta);
  for (int k = 0; k < 10 && config_.blocked(next); ++k) {
    theta -= kWallTurn;  // at the forage edge the research code turns right and tries again
    next = pos_ + config_.search_step * unit(theta);
  }
  step_target_ = config_.forage_area.clamp(next);
  step_deadline_ = deadline(step_target_, config_.search_step_patience);
  step_active_ = true;
  ++search_steps_;
}

void CpfaController::begin_return(const Sense& s) {
  choose_depot(s);
  start_return();
}

void CpfaController::start_return() {
  phase_ = Phase::kReturning;
  closed_since_.reset();
  ++goal_seq_;
  goal_remembered_ = false;
}

void CpfaController::choose_depot(const Sense& s) {
  // The closest depot (the world lists beacons nearest first); the CPFA has only one.
  if (config_.home_only) {
    return_depot_ = home_depot_;  // ch. 6: a robot serves its own region's zone
    for (const auto& b : s.beacons)
      if (b.depot == home_depot_) return_beacon_ = b;
  } else if (const Beacon* b = live_.nearest(s.beacons)) {
    return_depot_ = b->depot;
    return_beacon_ = *b;
  }
}

bool CpfaController::departing(Motion& m) {
  if (informed_trip_) {
    const bool overdue = trip_deadline_ && tick_ >= *trip_deadline_;  // a crowd holds the place
    if (overdue || std::sqrt(distance_sq(pos_, target_)) <= config_.target_tolerance) {
      begin_search(true);
      return false;
    }
  } else {
    if (decision_tick() && rng_.uniform() < p_.p_switch_to_search) {
      begin_search(false);
      return false;
    }
    if (std::sqrt(distance_sq(pos_, target_)) <= config_.target_tolerance) {
      depart_uninformed();  // reached the forage edge without switching: a new direction
    }
  }
  m = drive_to(target_);
  return true;
}

bool CpfaController::searching(const Sense& s, Command& cmd, Motion& m) {
  if (decision_tick() && rng_.uniform() < p_.p_give_up) {
    has_fidelity_ = false;  // giving up forgets the site: no pheromone, no site fidelity
    begin_return(s);
    return false;
  }
  if (!s.resources.empty()) {
    const SensedResource& r = s.resources[0];
    if (within_range(r.position, pos_, config_.pickup_radius)) {
      cmd.pickup = true;
      cmd.resource = r.id;
      pickup_pending_ = true;
      m = {};
      return true;
    }
    m = drive_to(r.position);
    return true;
  }
  if (!step_active_ || step_done()) next_search_step();
  m = drive_to(step_target_);
  return true;
}

bool CpfaController::step_done() const {
  const double d = std::sqrt(distance_sq(pos_, step_target_));
  const bool overdue = step_deadline_ && tick_ >= *step_deadline_;  // a crowd holds its end
  if (!config_.timed_search_steps) return overdue || d <= config_.target_tolerance;
  // The research code's Searching() runs every half second and, uninformed, compares the squared
  // distance with the tolerance: every step ends on its next half second, even if blocked.
  if ((tick_ + config_.clock_start) % config_.search_period_ticks != 0) return false;
  return overdue ||
         d <= (informed_search_ ? config_.target_tolerance : std::sqrt(config_.target_tolerance));
}

bool CpfaController::surveying(Motion& m) {
  if (!config_.survey || survey_remaining_ <= 0) {
    start_return();  // to the depot chosen at the pickup (the research code's SetClosestNest)
    return false;
  }
  m = rotate(survey_remaining_);
  return true;
}

void CpfaController::arrive(Command& cmd, Outbox& out) {
  Pheromone visit;
  visit.kind = PheromoneKind::kVisit;
  visit.to = depot_key(return_depot_);
  bool use_site_fidelity = false;
  bool laid = false;
  if (carrying_) {
    cmd.drop = true;
    if (has_fidelity_) {
      // Algorithm 1 lines 8-12, decided at the depot from the c sensed at pickup.
      laid = rng_.uniform() < poisson_cdf(density_, p_.lambda_lp);
      if (laid) visit.waypoints.push_back({fidelity_, 1.0, density_});
      use_site_fidelity = rng_.uniform() < poisson_cdf(density_, p_.lambda_sf);
    }
  }
  // The place of the find it delivers is a sighting its depot may steer by (eq. 5.1), as in
  // the research code: unless a pheromone now carries it. A visit without one withdraws the last.
  if (carrying_ && has_fidelity_ && !laid) {
    visit.has_sighting = true;
    visit.sighting = {fidelity_, 1.0, density_};
  }
  visit.request = !use_site_fidelity;
  live_.news(visit.news);
  out.pheromones.push_back(std::move(visit));
  if (use_site_fidelity) {
    depart_informed(fidelity_);
  } else {
    phase_ = Phase::kAtDepot;
    wait_since_ = tick_;
  }
}

bool CpfaController::returning(const Sense& s, Command& cmd, Outbox& out, Motion& m) {
  // Its depot died on the way (the transport said so): the nearest live one instead.
  if (live_.down(return_depot_) && !config_.home_only) {
    const Beacon* b = live_.nearest(s.beacons);
    if (b != nullptr && b->depot != return_depot_) begin_return(s);
  }
  for (const auto& b : s.beacons)
    if (b.depot == return_depot_) return_beacon_ = b;
  // mpfa_central: while the depot carries its load to the centre, its foragers wait (ch. 5.7.5),
  // but not past the longest trip: one that died away stays closed and is taken for dead.
  if (!return_beacon_.open) {
    if (!closed_since_) closed_since_ = tick_;
    if (config_.closed_patience_ticks > 0 &&
        tick_ - *closed_since_ >= config_.closed_patience_ticks) {
      closed_since_.reset();
      live_.refused(return_depot_, tick_);
      begin_return(s);  // the nearest live depot, or this one again if none is left
      return false;
    }
    m = {};
    return true;
  }
  closed_since_.reset();
  // Inside the zone (the research code's test); a hair inside so that the world, which checks
  // the same distance in true coordinates, agrees despite rounding.
  if (within_range(pos_, return_beacon_.position, return_beacon_.radius * (1 - 1e-9))) {
    arrive(cmd, out);
    m = {};
    return true;
  }
  // Head for the near half of the zone rather than its centre: robots arriving from different
  // sides do not all converge on one point.
  const Vec2 from_centre = pos_ - return_beacon_.position;
  const double d = from_centre.norm();
  const Vec2 aim =
      d > 1e-9 ? Vec2(return_beacon_.position + (0.5 * return_beacon_.radius / d) * from_centre)
               : return_beacon_.position;
  m = drive_to(aim);
  return true;
}

bool CpfaController::at_depot(const Inbox& in, Motion& m) {
  const BodyKey depot = depot_key(return_depot_);
  if (live_.down(return_depot_)) {
    depart_uninformed();  // a dead depot will not answer
    return false;
  }
  for (const auto& p : in.pheromones) {
    if (p.kind != PheromoneKind::kReply || p.sender != depot || p.to != robot_key(index_)) continue;
    live_.learn(p.news);
    // Roulette wheel on strength (Algorithm 1 line 14): stronger trails recruit more robots.
    double total = 0;
    for (const auto& w : p.waypoints) total += w.strength;
    if (total > 0) {
      const double u = rng_.uniform() * total;
      double acc = 0;
      for (const auto& w : p.waypoints) {
        acc += w.strength;
        if (u < acc) {
          depart_informed(w.position);
          return false;
        }
      }
      depart_informed(p.waypoints.back().position);
      return false;
    }
    depart_uninformed();
    return false;
  }
  if (tick_ - wait_since_ >= config_.reply_timeout_ticks) {
    depart_uninformed();  // the depot did not answer: search on without its waypoints
    return false;
  }
  m = {};
  return true;
}

Command CpfaController::step(const Sense& s, const Inbox& in, Outbox& out) {
  tick_ = s.tick;
  pos_ = s.position;
  heading_ = s.heading;
  Command cmd;
  if (pickup_pending_) {
    pickup_pending_ = false;
    if (s.carrying && phase_ == Phase::kSearching) {
      fidelity_ = pos_;  // l_f (Algorithm 1 line 6)
      has_fidelity_ = true;
      density_ = s.carried_density;
      phase_ = Phase::kSurveying;
      survey_remaining_ = kTwoPi;
      choose_depot(s);
    }
  }
  carrying_ = s.carrying;
  live_.update(tick_, pos_, s.beacons, in.depot_status);
  // Still holding what it dropped: the depot refused it, so it is dead (though perhaps not yet
  // silent for long). Take it to the nearest depot still believed alive.
  if (carrying_ &&
      (phase_ == Phase::kAtDepot || phase_ == Phase::kDeparting || phase_ == Phase::kSearching)) {
    if (phase_ == Phase::kAtDepot || phase_ == Phase::kDeparting)
      live_.refused(return_depot_, tick_);
    begin_return(s);
  }

  Motion m;
  for (int dispatch = 0; dispatch < 4; ++dispatch) {
    bool done = true;
    switch (phase_) {
      case Phase::kStart:
        depart_uninformed();
        done = false;
        break;
      case Phase::kDeparting:
        done = departing(m);
        break;
      case Phase::kSearching:
        done = searching(s, cmd, m);
        break;
      case Phase::kSurveying:
        done = surveying(m);
        break;
      case Phase::kReturning:
        done = returning(s, cmd, out, m);
        break;
      case Phase::kAtDepot:
        done = at_depot(in, m);
        break;
    }
    if (done) break;
    m = {};
  }
  motion::drive(cmd, avoidance_, config_, s, heading_, m, moving_phase(), activity_of(phase_),
                rng_);
  cmd.goal_seq = goal_seq_;
  cmd.goal_remembered = goal_remembered_;
  cmd.goal = target_;
  cmd.depot = phase_ == Phase::kReturning || phase_ == Phase::kAtDepot ? return_depot_ : kNoDepot;
  return cmd;
}

}  // namespace swarm::agent
