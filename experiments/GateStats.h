// The statistics of the accuracy gates (AccuracyGates.h): when is a finding at step h the
// same finding as at h/2? Each rule compares two ensembles of the study's own outputs.
//   success rate (k of n trials): the 95 % interval of the difference of the two rates
//     (Newcombe's hybrid score interval, built from the two Wilson intervals) holds 0;
//   learned rho1* (runs): the mean at h lies within one SD of the h/2 ensemble's mean;
//   energy P_t (repetitions): the means differ by at most the tolerance, or by at most two
//     standard errors of their difference (then n cannot tell them apart).
// Pure functions, unit-tested in tests/run/test_gate_stats.cpp.
#pragma once

#include <vector>

namespace amos::app {

struct Interval {
  double lo = 0, hi = 0;
  bool contains(double x) const { return x >= lo - 1e-12 && x <= hi + 1e-12; }
};

// Wilson score interval of k successes in n trials at z (1.96: 95 %); n = 0 gives [0, 1].
Interval wilson(int k, int n, double z = 1.96);

// Newcombe's hybrid score interval (his method 10) of p1 - p2 at 95 %.
Interval rateDifference(int k1, int n1, int k2, int n2);

// k1/n1 and k2/n2 agree: rateDifference holds 0 (a two-sided test at about 5 %).
bool ratesAgree(int k1, int n1, int k2, int n2);

// The mean of `candidate` lies within one sample SD of the mean of `reference` (the SD
// of a single run is undefined: fewer than two reference values never agree).
bool withinOneSd(const std::vector<double>& candidate, const std::vector<double>& reference);

// Standard error of the difference of the two means (Welch), in the values' unit.
double seOfDifference(const std::vector<double>& a, const std::vector<double>& b);

// |mean(a) - mean(b)| <= max(tolerance_pct % of |mean(b)|, 2 SE of the difference).
bool meansAgree(const std::vector<double>& a, const std::vector<double>& b, double tolerance_pct);

// The one calibrated electrical parameter: energy is affine in the servos' quiescent
// current I_q (the mechanics do not depend on it), E(I_q) = E(I_q0) + U * motors * (I_q - I_q0) * T.
double energyAtQuiescent(double energy_ws, double iq0_a, double iq_a, double supply_v, int motors, double duration_s);

}  // namespace amos::app
