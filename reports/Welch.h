// Welch's unequal-variance t-test between two samples (Table 1: is the energy of one omega
// different from another's?). Two-sided p-value from Student's t with the
// Welch-Satterthwaite degrees of freedom (Boost.Math).
#pragma once

#include <vector>

namespace amos::reports {

struct WelchTest {
  int n1 = 0, n2 = 0;
  double mean_difference = 0;  // mean(a) - mean(b)
  double t = 0, df = 0;
  double p = 0;                // two-sided; NaN when either sample has fewer than 2 values
                               // or both have zero variance
};

WelchTest welchTest(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace amos::reports
