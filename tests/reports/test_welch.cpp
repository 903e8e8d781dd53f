#include <gtest/gtest.h>

#include <cmath>

#include "reports/Welch.h"

using amos::reports::welchTest;

TEST(Welch, MatchesTheTextbookExample) {
  // Welch's t-test, example 1 of its Wikipedia article: t = -2.46, df = 25.0, p = 0.021;
  // p to 4 digits from an independent numerical integration of Student's t density.
  const std::vector<double> a = {27.5, 21.0, 19.0, 23.6, 17.0, 17.9, 16.9, 20.1, 21.9, 22.6, 23.1, 19.6, 19.0, 21.7, 21.4};
  const std::vector<double> b = {27.1, 22.0, 20.8, 23.4, 23.4, 23.5, 25.8, 22.0, 24.8, 20.2, 21.9, 22.1, 22.9, 20.5, 24.4};
  const auto w = welchTest(a, b);
  EXPECT_NEAR(w.t, -2.455356398, 1e-8);
  EXPECT_NEAR(w.df, 24.98852929, 1e-7);
  EXPECT_NEAR(w.p, 0.021378, 1e-5);
  EXPECT_EQ(w.n1, 15);
  EXPECT_NEAR(w.mean_difference, -32.5 / 15, 1e-9);  // 20.82 - 22.9867
  const auto r = welchTest(b, a);  // symmetric
  EXPECT_NEAR(r.p, w.p, 1e-15);
  EXPECT_NEAR(r.t, -w.t, 1e-12);
}

TEST(Welch, UnequalVariancesAndSizes) {
  // Same means: p = 1; far apart with small spread: p tiny.
  EXPECT_NEAR(welchTest({1, 2, 3}, {0, 2, 4, 2, 2}).p, 1.0, 1e-12);
  EXPECT_LT(welchTest({10.0, 10.1, 9.9, 10.05}, {1.0, 1.2, 0.8}).p, 1e-4);
}

TEST(Welch, UndefinedCasesGiveNaN) {
  EXPECT_TRUE(std::isnan(welchTest({1.0}, {2.0, 3.0}).p));      // n < 2
  EXPECT_TRUE(std::isnan(welchTest({}, {2.0, 3.0}).p));
  EXPECT_TRUE(std::isnan(welchTest({2.0, 2.0}, {2.0, 2.0}).p));  // no variance at all
  EXPECT_NEAR(welchTest({1.0}, {2.0, 4.0}).mean_difference, -2.0, 1e-12);
}
