#include "reports/Welch.h"

#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>

namespace amos::reports {

WelchTest welchTest(const std::vector<double>& a, const std::vector<double>& b) {
  WelchTest w;
  w.n1 = static_cast<int>(a.size());
  w.n2 = static_cast<int>(b.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto meanVar = [](const std::vector<double>& v, double& m, double& var) {
    m = 0;
    for (double x : v) m += x / double(v.size());
    var = 0;
    for (double x : v) var += (x - m) * (x - m) / double(v.size() - 1);
  };
  if (w.n1 < 2 || w.n2 < 2) {
    w.t = w.df = w.p = nan;
    if (w.n1 > 0 && w.n2 > 0) {
      double m1 = 0, m2 = 0;
      for (double x : a) m1 += x / w.n1;
      for (double x : b) m2 += x / w.n2;
      w.mean_difference = m1 - m2;
    }
    return w;
  }
  double m1, v1, m2, v2;
  meanVar(a, m1, v1);
  meanVar(b, m2, v2);
  w.mean_difference = m1 - m2;
  const double s1 = v1 / w.n1, s2 = v2 / w.n2, se2 = s1 + s2;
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
