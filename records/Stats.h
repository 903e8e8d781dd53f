// Mean, sample standard deviation and n of a set of values: the one summary statistic of
// amos's tables, figures and studies (run tables, weights.json, the report bundle,
// energy-study). Policy, the same everywhere:
//   n = 0: mean and SD undefined (NaN);
//   n = 1: mean = the value, SD undefined (NaN) — never 0, a single run has no spread;
//   n >= 2: SD with n - 1 in the denominator.
// Undefined values are written as CSV's NaN spelling of each file (empty in the run's
// tables, "NaN" in the bundle) and as null in JSON. The caller chooses the values (e.g.
// only finite ones); stats() takes them as given.
#pragma once

#include <limits>
#include <vector>

namespace amos::records {

struct Stats {
  int n = 0;
  double mean = std::numeric_limits<double>::quiet_NaN();  // NaN for n = 0
  double sd = std::numeric_limits<double>::quiet_NaN();    // NaN for n < 2
  bool hasSd() const;  // n >= 2 and finite
};

Stats stats(const std::vector<double>& values);

}  // namespace amos::records
