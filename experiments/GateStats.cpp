#include "experiments/GateStats.h"

#include <algorithm>
#include <cmath>

#include "records/Stats.h"

namespace amos::app {

Interval wilson(int k, int n, double z) {
  if (n <= 0) return {0, 1};
  const double p = double(k) / n, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z * std::sqrt(p * (1 - p) / n + z2 / (4.0 * n * n)) / (1 + z2 / n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

Interval rateDifference(int k1, int n1, int k2, int n2) {
  const double p1 = double(k1) / n1, p2 = double(k2) / n2, d = p1 - p2;
  const Interval a = wilson(k1, n1), b = wilson(k2, n2);
  return {d - std::hypot(p1 - a.lo, b.hi - p2), d + std::hypot(a.hi - p1, p2 - b.lo)};
}

bool ratesAgree(int k1, int n1, int k2, int n2) {
  if (n1 <= 0 || n2 <= 0) return false;
  return rateDifference(k1, n1, k2, n2).contains(0.0);
}

bool withinOneSd(const std::vector<double>& candidate, const std::vector<double>& reference) {
  const records::Stats c = records::stats(candidate), r = records::stats(reference);
  if (c.n == 0 || !r.hasSd()) return false;
  return std::abs(c.mean - r.mean) <= r.sd + 1e-12;
}

double seOfDifference(const std::vector<double>& a, const std::vector<double>& b) {
  const records::Stats sa = records::stats(a), sb = records::stats(b);
  const double va = sa.hasSd() ? sa.sd * sa.sd / sa.n : 0, vb = sb.hasSd() ? sb.sd * sb.sd / sb.n : 0;
  return std::sqrt(va + vb);
}

bool meansAgree(const std::vector<double>& a, const std::vector<double>& b, double tolerance_pct) {
  const records::Stats sa = records::stats(a), sb = records::stats(b);
  if (sa.n == 0 || sb.n == 0) return false;
  const double diff = std::abs(sa.mean - sb.mean);
  return diff <= std::max(tolerance_pct / 100 * std::abs(sb.mean), 2 * seOfDifference(a, b)) + 1e-12;
}

double energyAtQuiescent(double energy_ws, double iq0_a, double iq_a, double supply_v, int motors, double duration_s) {
  return energy_ws + supply_v * motors * (iq_a - iq0_a) * duration_s;
}

}  // namespace amos::app
