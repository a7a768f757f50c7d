// The searching robot of the CPFA and MPFA (Algorithm 1, eqs. 5.2-5.4): pure logic, a function
// of (own state, this tick's Sense and inbox, own random stream).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "agent/live_depots.hpp"
#include "agent/motion.hpp"
#include "agent/robot_config.hpp"
#include "core/geometry.hpp"
#include "core/messages.hpp"
#include "core/params.hpp"
#include "core/rng.hpp"
#include "core/scenario.hpp"

namespace swarm::agent {

// POIS(k, lambda) = exp(-lambda) sum_{i=0..floor(k)} lambda^i / i!  (eq. 5.3)
double poisson_cdf(double k, double lambda);

enum class Phase : std::uint8_t {
  kStart,
  kDeparting,
  kSearching,
  kSurveying,
  kReturning,
  kAtDepot
};
const char* phase_name(Phase p);

class CpfaController {
 public:
  CpfaController(std::uint32_t index, const ForagingParams& params, const RobotConfig& config,
                 Rng rng, std::uint32_t home_depot);

  Command step(const Sense& s, const Inbox& in, Outbox& out);

  Phase phase() const { return phase_; }
  bool informed_search() const { return informed_search_; }
  bool informed_trip() const { return informed_trip_; }
  bool avoiding() const { return avoidance_.active(); }
  bool has_site_fidelity() const { return has_fidelity_; }
  Vec2 site_fidelity() const { return fidelity_; }
  Vec2 target() const { return target_; }
  Vec2 search_step() const { return step_target_; }  // where the current search step ends
  std::uint32_t return_depot() const { return return_depot_; }
  // Standard deviation of the next search turn (eq. 5.2 or the CPFA folder's while informed; the
  // MPFA folders' informed turn is no draw of it: search_turn).
  double turning_sd() const;

 private:
  using Motion = motion::Motion;
  bool decision_tick() const {
    return (tick_ + config_.clock_start) % config_.probability_check_ticks == 0;
  }
  bool moving_phase() const {
    return phase_ == Phase::kDeparting || phase_ == Phase::kSearching ||
           phase_ == Phase::kReturning;
  }
  Motion drive_to(const Vec2& target) const;
  Motion rotate(double& remaining) const;
  // `patience` times the straight travel to `goal` from here, as a tick; none for 0.
  std::optional<std::uint32_t> deadline(const Vec2& goal, double patience) const;

  // Phase handlers return false when they changed phase and the tick must be re-dispatched.
  bool departing(Motion& m);
  bool searching(const Sense& s, Command& cmd, Motion& m);
  bool surveying(Motion& m);
  bool returning(const Sense& s, Command& cmd, Outbox& out, Motion& m);
  bool at_depot(const Inbox& in, Motion& m);

  void depart_uninformed();
  void depart_informed(const Vec2& goal);
  void begin_search(bool informed);
  double search_turn();  // the next search step's turn from the heading
  void next_search_step();
  bool step_done() const;             // the current search step has ended (robots.search_steps)
  void begin_return(const Sense& s);  // choose_depot, then start_return
  void choose_depot(const Sense& s);  // the nearest live depot (home_only: the home zone)
  void start_return();
  void arrive(Command& cmd, Outbox& out);

  std::uint32_t index_;
  ForagingParams p_;
  RobotConfig config_;
  Rng rng_;
  std::uint32_t home_depot_;

  std::uint32_t tick_ = 0;
  Vec2 pos_{0, 0};
  double heading_ = 0;
  Phase phase_ = Phase::kStart;
  bool carrying_ = false;
  bool pickup_pending_ = false;

  Vec2 target_{0, 0};                           // trip target (departing)
  bool informed_trip_ = false;                  // travelling to a remembered place
  std::optional<std::uint32_t> trip_deadline_;  // when an informed trip gives up arriving
  std::uint32_t goal_seq_ = 0;
  bool goal_remembered_ = false;

  bool informed_search_ = false;
  std::uint32_t search_start_tick_ = 0;
  std::uint32_t search_steps_ = 0;
  bool step_active_ = false;
  Vec2 step_target_{0, 0};
  std::optional<std::uint32_t> step_deadline_;  // when a search step gives up arriving

  bool has_fidelity_ = false;  // l_f: where the last resource was found
  Vec2 fidelity_{0, 0};
  std::uint32_t density_ = 0;  // c at l_f

  double survey_remaining_ = 0;
  std::uint32_t return_depot_ = 0;
  Beacon return_beacon_;
  std::uint32_t wait_since_ = 0;
  std::optional<std::uint32_t> closed_since_;  // waiting for a closed depot since

  motion::Avoidance avoidance_;
  LiveDepots live_;
};

}  // namespace swarm::agent
