// Welch's test from the samples' mean and sample variance (records::Stats, as every table).
#include "reports/Welch.h"

#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>

#include "records/Stats.h"

namespace amos::reports {

WelchTest welchTest(const std::vector<double>& a, const std::vector<double>& b) {
  WelchTest w;
  w.n1 = static_cast<int>(a.size());
  w.n2 = static_cast<int>(b.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const records::Stats sa = records::stats(a), sb = records::stats(b);
  if (w.n1 > 0 && w.n2 > 0) w.mean_difference = sa.mean - sb.mean;
  if (w.n1 < 2 || w.n2 < 2) {
    w.t = w.df = w.p = nan;
    return w;
  }
  const double s1 = sa.sd * sa.sd / w.n1, s2 = sb.sd * sb.sd / w.n2, se2 = s1 + s2;
  if (!(se2 > 0)) {
    w.t = w.df = w.p = nan;
    return w;
  }
  w.t = w.mean_difference / std::sqrt(se2);
  w.df = se2 * se2 / (s1 * s1 / (w.n1 - 1) + s2 * s2 / (w.n2 - 1));
  const boost::math::students_t dist(w.df);
  w.p = 2 * boost::math::cdf(boost::math::complement(dist, std::abs(w.t)));
  return w;
}

}  // namespace amos::reports
