#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "energetics/CurrentSensor.h"

using namespace amos::energetics;

TEST(CurrentSensor, MatchesTheRobotsFormula) {
  const CurrentSensor s;
  for (int c = 0; c <= 255; ++c)
    EXPECT_NEAR(s.decode(c), (c * 5.0 / 256.0 - 2.5) / 0.037, 1e-12) << c;
  EXPECT_EQ(s.encode(0.0), 128);
  EXPECT_NEAR(s.ampsPerCount(), 0.5278716, 1e-6);
}

TEST(CurrentSensor, RoundTripsWithinOneCount) {
  const CurrentSensor s;
  for (int c = 0; c <= 255; ++c) EXPECT_EQ(s.encode(s.decode(c)), c);
  const double lsb = s.ampsPerCount();
  for (double a = s.minCurrent(); a <= s.maxCurrent(); a += 0.0137) {
    const double back = s.decode(s.encode(a));
    EXPECT_LE(std::abs(back - a), 0.5 * lsb + 1e-12) << a;  // half a count: within one count
  }
}

TEST(CurrentSensor, Saturates) {
  const CurrentSensor s;
  EXPECT_EQ(s.encode(1000.0), 255);
  EXPECT_EQ(s.encode(-1000.0), 0);
  EXPECT_EQ(s.decode(300), s.decode(255));
  EXPECT_EQ(s.decode(-4), s.decode(0));
}

TEST(CurrentSensor, NoiseDithersButKeepsTheMean) {
  CurrentSensorParams p;
  p.noise_counts_sd = 0.7;
  const CurrentSensor s(p);
  std::mt19937_64 rng(42);
  const double amps = 2.8;  // a fraction of a count away from a code
  double sum = 0;
  int distinct_low = 0, distinct_high = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const int c = s.encode(amps, rng);
    sum += s.decode(c);
    distinct_low += c < s.encode(amps);
    distinct_high += c > s.encode(amps);
  }
  EXPECT_GT(distinct_low, 0);
  EXPECT_GT(distinct_high, 0);
  EXPECT_NEAR(sum / n, amps, 0.03);  // dither removes the quantisation bias on average
}
