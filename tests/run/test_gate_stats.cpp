// The statistics of `amos bench --accuracy` (experiments/GateStats.h): the Wilson and
// Newcombe intervals against published values, and the rules at their edges.
#include <gtest/gtest.h>

#include "experiments/GateStats.h"

using namespace amos::app;

TEST(GateStats, WilsonIntervalMatchesPublishedValues) {
  // Newcombe (1998), Table I: 81/263 -> 0.2553-0.3662; 15/148 -> 0.0624-0.1605; 0/20 -> 0-0.1611.
  Interval a = wilson(81, 263);
  EXPECT_NEAR(a.lo, 0.2553, 5e-4);
  EXPECT_NEAR(a.hi, 0.3662, 5e-4);
  a = wilson(15, 148);
  EXPECT_NEAR(a.lo, 0.0624, 5e-4);
  EXPECT_NEAR(a.hi, 0.1605, 5e-4);
  a = wilson(0, 20);
  EXPECT_DOUBLE_EQ(a.lo, 0.0);
  EXPECT_NEAR(a.hi, 0.1611, 5e-4);
  a = wilson(20, 20);
  EXPECT_NEAR(a.lo, 0.8389, 5e-4);
  EXPECT_DOUBLE_EQ(a.hi, 1.0);
}

TEST(GateStats, NewcombeDifferenceMatchesPublishedValues) {
  // Newcombe (1998), Table II, method 10: 56/70 - 48/80 -> 0.0524 to 0.3339.
  const Interval d = rateDifference(56, 70, 48, 80);
  EXPECT_NEAR(d.lo, 0.0524, 5e-4);
  EXPECT_NEAR(d.hi, 0.3339, 5e-4);
}

TEST(GateStats, RatesAgreeIsATestOfTheDifference) {
  EXPECT_TRUE(ratesAgree(20, 20, 20, 20));
  EXPECT_TRUE(ratesAgree(19, 20, 20, 20));  // one trial of 20 is no evidence
  EXPECT_TRUE(ratesAgree(17, 20, 20, 20));
  EXPECT_FALSE(ratesAgree(15, 20, 20, 20));  // Fisher's exact p = 0.047
  EXPECT_FALSE(ratesAgree(10, 20, 20, 20));
  EXPECT_FALSE(ratesAgree(0, 20, 12, 20));
  EXPECT_TRUE(ratesAgree(0, 20, 2, 20));
  EXPECT_FALSE(ratesAgree(1, 0, 1, 20));  // no trials: nothing agrees
}

TEST(GateStats, WithinOneSdOfTheReference) {
  EXPECT_TRUE(withinOneSd({0.30}, {0.28, 0.30, 0.32}));   // SD 0.02, difference 0.0
  EXPECT_TRUE(withinOneSd({0.32}, {0.28, 0.30, 0.32}));   // exactly one SD
  EXPECT_FALSE(withinOneSd({0.33}, {0.28, 0.30, 0.32}));
  EXPECT_FALSE(withinOneSd({0.30}, {0.30}));  // a single reference run has no SD
  EXPECT_FALSE(withinOneSd({}, {0.28, 0.30}));
}

TEST(GateStats, MeansAgreeWithinToleranceOrTwoStandardErrors) {
  // Tight samples: only the 2 % tolerance can pass them.
  EXPECT_TRUE(meansAgree({101.9, 101.9}, {100, 100}, 2.0));
  EXPECT_FALSE(meansAgree({102.1, 102.1}, {100, 100}, 2.0));
  // Wide samples (SD 8.16, n 4: SE of the difference 5.77): 10 apart is within 2 SE.
  EXPECT_TRUE(meansAgree({100, 110, 120, 110}, {90, 100, 110, 100}, 2.0));
  EXPECT_FALSE(meansAgree({130, 140, 150, 140}, {90, 100, 110, 100}, 2.0));
  EXPECT_NEAR(seOfDifference({100, 110, 120, 110}, {90, 100, 110, 100}), 5.7735, 1e-4);
}

TEST(GateStats, QuiescentCurrentIsTheOneAffineParameter) {
  // 19 servos at 5 V for 40 s: 0.01 A more per servo is 38 W s more.
  EXPECT_NEAR(energyAtQuiescent(1000, 0.06, 0.07, 5.0, 19, 40.0), 1038.0, 1e-9);
}
