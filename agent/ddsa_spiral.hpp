// The DDSA's interlocking square spirals (ch. 7.6, eqs. 7.1-7.2): pure geometry.
//
// Robot i of r follows legs N, E, S, W, N, E, ... (N = +y, E = +x) from the nest centre; leg
// lengths are F steps of g metres. Robot i's circuit c runs on the square of half-side
// ((c-1) r + i) g (its N leg on the previous circuit's west line), so the r spirals nest inside
// one another g apart and together sweep the plane ring by ring, nearest first.
//
// Walls: a waypoint outside the forage area is clamped onto its boundary, so a leg that would
// leave the area runs along the boundary instead (the robot never drives into a wall, and the
// strip between its outermost line and the wall is still swept). Legs that clamping shrinks to
// nothing are skipped. Once a whole circuit has run along the boundary, the next one would
// repeat it exactly: the spiral is then exhausted (the area is covered) and may be restarted.
#pragma once

#include <cstdint>

#include "core/geometry.hpp"

namespace swarm::agent {

// F^dir_{c,i}: steps of robot i (1-based) of r on its circuit c (1-based) in direction dir
// ('N', 'E', 'S' or 'W'), eqs. 7.1-7.2:
//   F^N = F^E = i if c = 1, else (2c - 3) r + 2i;   F^S = F^W = 2i if c = 1, else F^N + r.
// Throws std::invalid_argument for another dir, c = 0, i = 0 or i > r.
std::uint32_t ddsa_leg_steps(char dir, std::uint32_t circuit_c, std::uint32_t robot_i,
                             std::uint32_t robots_r);

// One leg of a spiral as driven: its end points clamped to the forage area.
struct SpiralLeg {
  std::uint32_t circuit = 1;  // c
  char direction = 'N';
  std::uint32_t steps = 0;  // F^direction_{c,i}
  Vec2 from{0, 0};
  Vec2 to{0, 0};
};

// Robot i's spiral as a cursor: the current leg, and a remembered point along it to resume
// from after an interruption (a trip to the nest with a find).
class DdsaSpiral {
 public:
  // robot_i is 1-based (i of eqs. 7.1-7.2); gap_m is g; the spiral starts at `centre`.
  // Throws std::invalid_argument for i = 0, i > r, g <= 0 or an empty area.
  DdsaSpiral(std::uint32_t robot_i, std::uint32_t robots_r, double gap_m, Vec2 centre,
             Rect forage_area);

  std::uint32_t robot() const { return i_; }
  std::uint32_t robots() const { return r_; }
  double gap() const { return g_; }
  // Where the spiral begins: the nest centre (clamped to the area).
  Vec2 start() const { return area_.clamp(centre_); }

  const SpiralLeg& leg() const { return leg_; }
  // 0-based position of the current leg in the unclipped sequence: 4 (c - 1) + {N:0,E:1,S:2,W:3}.
  std::uint64_t leg_index() const { return leg_index_; }
  // The waypoint the robot drives to now: the current leg's end.
  Vec2 target() const { return leg_.to; }
  bool exhausted() const { return exhausted_; }
  // How many times restart() has been called.
  std::uint32_t passes() const { return passes_; }

  // On to the next leg that is not empty after clamping (or to exhaustion).
  void advance();
  // Back to the first leg, for another sweep of the area.
  void restart();

  // Remembers the point of the current leg nearest `p` (where the robot left it).
  void mark(const Vec2& p);
  // Metres from the current leg's start to the marked point, and the point itself.
  double resume_along() const { return resume_along_; }
  Vec2 resume_point() const;

 private:
  // Half-side, in steps, of circuit c's square (c = 0: the nest centre).
  std::int64_t ring(std::uint32_t c) const { return c == 0 ? 0 : std::int64_t(c - 1) * r_ + i_; }
  Vec2 at(std::int64_t sx, std::int64_t sy) const;
  // Every side of circuit c lies outside the area: clamping puts the whole circuit on its boundary.
  bool circuit_outside(std::uint32_t c) const;
  void set_leg();  // leg_ from leg_index_ and raw_from_, updating raw_to_

  std::uint32_t i_, r_;
  double g_;
  Vec2 centre_;
  Rect area_;

  std::uint64_t leg_index_ = 0;
  std::int64_t from_x_ = 0, from_y_ = 0;  // unclipped leg ends, in whole steps from the centre
  std::int64_t to_x_ = 0, to_y_ = 0;
  SpiralLeg leg_;
  bool exhausted_ = false;
  std::uint32_t passes_ = 0;
  double resume_along_ = 0;
};

}  // namespace swarm::agent
