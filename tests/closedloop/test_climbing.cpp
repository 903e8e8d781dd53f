// The backbone joint helps: with BJC off the robot gets over low steps only; with a fixed
// hand-chosen rho1 (0.5) the wave gait gets over an 8 cm step.
#include <gtest/gtest.h>

#include "Harness.h"

using namespace amos;

TEST(Climbing, BjcOffClimbsOnlyLowSteps) {
  const auto low = test::runNeural(test::neuralConfig(0.03, 0.0, false), "step:h=0.04", 180, 1.0);
  EXPECT_EQ(low.outcome, "success") << low.reason;
  const auto high = test::runNeural(test::neuralConfig(0.03, 0.0, false), "step:h=0.08", 180, 1.0);
  EXPECT_NE(high.outcome, "success");
  EXPECT_LT(high.distance_m, 0.6);  // stuck in front of the step
}

TEST(Climbing, LeaningWithAFixedRho1GetsOverAnEightCentimetreStep) {
  const auto r = test::runNeural(test::neuralConfig(0.03, 0.5), "step:h=0.08", 180, 1.0);
  EXPECT_EQ(r.outcome, "success") << r.reason;
  EXPECT_GT(r.max_pitch_deg, 8);  // the trunk tilted up onto the step
  // Without leaning (rho1 = 0) the reflex fires: the robot runs into the step.
  const auto none = test::runNeural(test::neuralConfig(0.03, 0.0), "step:h=0.08", 180, 1.0);
  EXPECT_EQ(none.outcome, "reflex") << none.reason;
}
