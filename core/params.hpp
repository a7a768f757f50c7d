// The seven evolved parameters of Table 5.1 and the shipped sets of the research code.
#pragma once

#include "core/geometry.hpp"

namespace swarm {

struct ForagingParams {
  double p_switch_to_search = 0;  // p_s
  double p_give_up = 0;           // p_r
  double sigma = 0;               // uninformed search variation, radians
  double lambda_id = 0;           // rate of informed search decay
  double lambda_sf = 0;           // rate of site fidelity
  double lambda_lp = 0;           // rate of laying pheromone
  double lambda_pd = 0;           // rate of pheromone decay, per second
};

inline constexpr double kDegree = kPi / 180.0;

// Sets shipped with the research code (order p_s, p_r, sigma, lambda_id, lambda_sf, lambda_lp,
// lambda_pd). Their files give sigma in degrees, read as degrees by ARGoS: kept that way here.
inline constexpr ForagingParams kCpfaStaticSet{0.7231, 0.01476, 2.819 * kDegree, 0.2058,
                                               14.15,  14.70,   0.02451};
inline constexpr ForagingParams kDynamicMpfaSet{0.7650, 0.01894, 3.674 * kDegree, 0.3461,
                                                1.376,  14.44,   0.3375};
inline constexpr ForagingParams kGlobalStaticMpfaSet{0.8904, 0.03709, 2.703 * kDegree, 0.2562,
                                                     1.592,  19.36,   0.2358};

}  // namespace swarm
