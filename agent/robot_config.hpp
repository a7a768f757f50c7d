// What a searching robot knows a priori, whatever its algorithm: its body, its clock, the
// forage area and the arena's obstacles.
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "core/scenario.hpp"

namespace swarm::agent {

// How an informed robot turns (robots.informed_turn, resolved for the robot's algorithm).
enum class InformedTurn { kEq52, kCpfaFolder, kMpfaFolders };

// Everything a robot knows a priori: its body, its clock and the forage area.
struct RobotConfig {
  double tick_rate_hz = 32;
  double forward_speed = 0.16;
  double rotation_speed = 1.33;
  double search_step = 0.08;
  double pickup_radius = 0.13;
  double avoidance_step = 0.08;
  double target_tolerance = 0.05;
  double angle_tolerance = 0.1;
  bool survey = true;
  scenario::CollisionRule collision_rule = scenario::PROXIMITY;
  double avoidance_cone = 37.5 * kPi / 180;                 // proximity: trigger angle (rad)
  double avoidance_delay_min = 0, avoidance_delay_max = 1;  // s: turns driven forward after one
  std::uint32_t probability_check_ticks = 160;  // p_s and p_r are sampled on these ticks
  std::uint32_t clock_start = 1;                // the periodic checks' clock on the first tick
  bool timed_search_steps = false;              // robots.search_steps: timed
  double informed_trip_patience = 0;            // x the straight travel time; 0: no limit
  double search_step_patience = 0;              // the same for a search step
  std::uint32_t search_period_ticks = 16;       // timed: steps are chosen on these ticks (0.5 s)
  bool informed_clock_in_steps = false;         // eq. 5.2's t: seconds (false) or search steps
  InformedTurn informed_turn = InformedTurn::kEq52;
  std::uint32_t reply_timeout_ticks = 32;
  // A depot this near that has said nothing for this long is taken for dead
  // (agent/live_depots.hpp).
  double depot_near_m = 1.0;
  std::uint32_t depot_silence_ticks = 64;
  std::uint32_t depots = 0;  // in the layout
  bool depot_news = true;    // radio.depot_news: pass on what it learns of dead depots
  Rect forage_area;
  // The arena's static obstacles, grown by the robot's radius: known a priori like the walls.
  std::vector<Rect> obstacles;
  bool home_only = false;  // ch. 6: deliver only to the home zone (the region's)
  // mpfa_central: how long a robot waits for a closed depot (away at the central depot) before
  // it takes it for dead, 0: as long as it takes. A depot that dies away stays closed.
  std::uint32_t closed_patience_ticks = 0;
  bool blocked(const Vec2& p) const {
    if (!forage_area.contains(p)) return true;
    for (const auto& o : obstacles)
      if (o.contains(p)) return true;
    return false;
  }
};
RobotConfig robot_config(const Scenario& s);

}  // namespace swarm::agent
