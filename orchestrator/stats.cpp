// Order statistics, ranks with ties, and least squares.
#include "orchestrator/stats.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace swarm::orchestrator {
namespace {
double quantile(const std::vector<double>& sorted, double q) {
  const double h = (sorted.size() - 1) * q;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - lo) * (sorted[hi] - sorted[lo]);
}
}  // namespace

BoxStats box_stats(std::vector<double> v) {
  BoxStats b;
  b.n = v.size();
  if (v.empty()) return b;
  std::sort(v.begin(), v.end());
  b.min = v.front();
  b.max = v.back();
  b.median = quantile(v, 0.5);
  b.q1 = quantile(v, 0.25);
  b.q3 = quantile(v, 0.75);
  b.mean = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
  const double half = 1.57 * (b.q3 - b.q1) / std::sqrt(static_cast<double>(v.size()));
  b.notch_low = b.median - half;
  b.notch_high = b.median + half;
  return b;
}

MannWhitney mann_whitney(const std::vector<double>& a, const std::vector<double>& b) {
  MannWhitney r;
  const double n1 = a.size(), n2 = b.size();
  if (a.empty() || b.empty()) return r;
  std::vector<std::pair<double, int>> all;
  for (double x : a) all.push_back({x, 0});
  for (double x : b) all.push_back({x, 1});
  std::sort(all.begin(), all.end());
  const double n = all.size();
  double rank_a = 0, ties = 0;
  for (std::size_t i = 0; i < all.size();) {
    std::size_t j = i;
    while (j < all.size() && all[j].first == all[i].first) ++j;
    const double t = j - i;
    const double rank = (i + 1 + j) / 2.0;  // mean of ranks i+1 .. j
    for (std::size_t k = i; k < j; ++k)
      if (all[k].second == 0) rank_a += rank;
    ties += t * t * t - t;
    i = j;
  }
  r.u = rank_a - n1 * (n1 + 1) / 2;
  const double mu = n1 * n2 / 2;
  const double sigma = std::sqrt(n1 * n2 / 12.0 * ((n + 1) - ties / (n * (n - 1))));
  if (sigma <= 0) return r;
  const double d = std::abs(r.u - mu);
  r.z = (r.u > mu ? 1 : -1) * std::max(0.0, d - 0.5) / sigma;
  r.p = std::erfc(std::abs(r.z) / std::sqrt(2.0));
  return r;
}

Fit least_squares(const std::vector<double>& x, const std::vector<double>& y) {
  Fit f;
  f.n = std::min(x.size(), y.size());
  if (f.n < 2) return f;
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < f.n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= f.n;
  my /= f.n;
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < f.n; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
    syy += (y[i] - my) * (y[i] - my);
  }
  if (sxx <= 0) return f;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  f.r2 = syy > 0 ? sxy * sxy / (sxx * syy) : 1.0;
  return f;
}

}  // namespace swarm::orchestrator
