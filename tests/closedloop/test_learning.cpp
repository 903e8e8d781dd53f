// ICO learning closes the loop: at 8 cm (wave gait, mu = 0.1) rho1 converges (unchanged
// for 900 s) and the robot then gets over without reflex; at 4 cm less leaning is learned.
#include <gtest/gtest.h>

#include "Harness.h"
#include "sim/Learning.h"

using namespace amos;

namespace {
sim::LearnResult learn(double h) {
  sim::LearnSpec spec;
  spec.cfg = test::neuralConfig(0.03);
  spec.cfg.ico.mu = 0.1;
  spec.sim.obstacle = "step:h=" + std::to_string(h) + ",d=0.75";
  spec.sim.noise = 0.02;
  spec.sim.control_period_s = spec.cfg.control_period_s;
  spec.max_time_s = 4000;
  return sim::runLearning(test::description(), spec);
}
}  // namespace

TEST(Learning, ConvergesAtEightCentimetresAndLearnsLessForFour) {
  const sim::LearnResult r8 = learn(0.08);
  EXPECT_TRUE(r8.converged) << r8.reason;
  EXPECT_GT(r8.reflexes, 0);
  EXPECT_GT(r8.rho1, 0.0);
  EXPECT_GE(r8.successes, 5);  // climbing without reflex once learned
  const sim::LearnResult r4 = learn(0.04);
  EXPECT_TRUE(r4.converged) << r4.reason;
  EXPECT_LT(r4.rho1, r8.rho1);
  std::cout << "rho1*: 8 cm " << r8.rho1 << " (" << r8.reflexes << " reflexes), 4 cm " << r4.rho1 << " ("
            << r4.reflexes << " reflexes)\n";
}
