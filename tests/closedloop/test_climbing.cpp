// The backbone joint helps: with BJC off the robot gets over low steps only; with a fixed
// hand-chosen rho1 (0.5) the wave gait gets over an 8 cm step.
#include <gtest/gtest.h>

#include "Harness.h"

using namespace amos;

TEST(Climbing, BjcOffClimbsOnlyLowSteps) {
  const auto low = test::runNeural(test::neuralConfig(0.03, 0.0, false), "step:h=0.04", 180, 1.0);
  EXPECT_EQ(low.outcome, "success") << low.reason;
  EXPECT_EQ(low.at_obstacle, "climbed");
  const auto high = test::runNeural(test::neuralConfig(0.03, 0.0, false), "step:h=0.08", 180, 1.0);
  EXPECT_NE(high.outcome, "success");
  EXPECT_LT(high.distance_m, 0.6);  // stuck in front of the step
  EXPECT_TRUE(high.at_obstacle == "stuck" || high.at_obstacle == "reflex") << high.at_obstacle;
}

TEST(Climbing, LeaningWithAFixedRho1GetsOverAnEightCentimetreStep) {
  const auto r = test::runNeural(test::neuralConfig(0.03, 0.5), "step:h=0.08", 180, 1.0);
  EXPECT_EQ(r.outcome, "success") << r.reason;
  EXPECT_GT(r.max_pitch_deg, 8);  // the trunk tilted up onto the step
  EXPECT_EQ(r.at_obstacle, "climbed");
  // Without leaning (rho1 = 0) the reflex fires: the robot runs into the step.
  const auto none = test::runNeural(test::neuralConfig(0.03, 0.0), "step:h=0.08", 180, 1.0);
  EXPECT_EQ(none.outcome, "reflex") << none.reason;
  EXPECT_EQ(none.at_obstacle, "reflex");
}

// The study's headline in the heatmap trial (step 0.75 m ahead, goal 1.2 m): the wave gait
// with a rho1 as learned at 15 cm (0.46-0.51 with mu = 0.1) gets over 15 cm, 85 % of the
// leg length; the fast tripod does not. One fixed noise seed (deterministic): over five
// seeds the wave gait got over in 4 of 5 (docs/closedloop.md), so a model change may flip
// this case; check the rate then (amos run heatmap --rho1 0.5 --trials 5).
TEST(Climbing, WaveGetsOverFifteenCentimetresTheFastTripodDoesNot) {
  const auto wave = test::runNeural(test::neuralConfig(0.03, 0.5), "step:h=0.15,d=0.75", 180, 1.2);
  EXPECT_EQ(wave.outcome, "success") << wave.reason;
  EXPECT_GT(wave.max_pitch_deg, 25);
  EXPECT_EQ(wave.at_obstacle, "climbed");
  const auto tripod = test::runNeural(test::neuralConfig(0.18, 0.5), "step:h=0.15,d=0.75", 180, 1.2);
  EXPECT_NE(tripod.outcome, "success");
  EXPECT_LT(tripod.distance_m, 1.0);
  EXPECT_NE(tripod.at_obstacle, "climbed");
}
