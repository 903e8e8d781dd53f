// records::stats: the one mean / sample SD, with its policy at n = 0, 1 and 2.
#include <gtest/gtest.h>

#include <cmath>

#include "records/Stats.h"

using amos::records::stats;

TEST(Stats, NoValuesHaveNoMeanAndNoSd) {
  const auto s = stats({});
  EXPECT_EQ(s.n, 0);
  EXPECT_TRUE(std::isnan(s.mean));
  EXPECT_TRUE(std::isnan(s.sd));
  EXPECT_FALSE(s.hasSd());
}

TEST(Stats, OneValueHasItsMeanAndAnUndefinedSdNeverZero) {
  const auto s = stats({0.25});
  EXPECT_EQ(s.n, 1);
  EXPECT_DOUBLE_EQ(s.mean, 0.25);
  EXPECT_TRUE(std::isnan(s.sd));
  EXPECT_FALSE(s.hasSd());
}

TEST(Stats, TwoValuesUseTheSampleSd) {
  const auto s = stats({1.0, 3.0});
  EXPECT_EQ(s.n, 2);
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  EXPECT_DOUBLE_EQ(s.sd, std::sqrt(2.0));  // n - 1: sqrt((1 + 1) / 1), not 1 (n)
  EXPECT_TRUE(s.hasSd());
}

TEST(Stats, ManyValues) {
  const auto s = stats({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_NEAR(s.sd, std::sqrt(32.0 / 7.0), 1e-12);
}
