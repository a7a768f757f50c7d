// The statistics the dissertation reports: medians and quartiles with notches (Fig. 5.7),
// the Mann-Whitney U test, and least-squares log-log slopes (Fig. 6.3).
#pragma once

#include <vector>

namespace swarm::orchestrator {

struct BoxStats {
  std::size_t n = 0;
  double median = 0, q1 = 0, q3 = 0, min = 0, max = 0, mean = 0;
  double notch_low = 0, notch_high = 0;  // median -/+ 1.57 IQR / sqrt(n): ~95% interval
};
// Quartiles by linear interpolation between order statistics (R's type 7).
BoxStats box_stats(std::vector<double> v);

struct MannWhitney {
  double u = 0;  // U of the first sample
  double z = 0;
  double p = 1;  // two-sided, normal approximation with tie and continuity corrections
};
MannWhitney mann_whitney(const std::vector<double>& a, const std::vector<double>& b);

struct Fit {
  double slope = 0, intercept = 0, r2 = 0;
  std::size_t n = 0;
};
// Least squares of y on x.
Fit least_squares(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace swarm::orchestrator
