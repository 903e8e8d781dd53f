// Autonomous learning (no resets, paper Video S1): in the arena the reflex turns the robot
// half a revolution away from the face it ran into; it walks back across, meets the
// opposite face, and once rho1 has grown it climbs terrace after terrace without a reflex.
#include <gtest/gtest.h>

#include "Harness.h"
#include "app/Learning.h"

using namespace amos;

TEST(AutonomousLearning, TurnsAwayThenClimbsTerracesWithoutReset) {
  app::LearnSpec spec;
  spec.cfg = test::neuralConfig(0.03);
  spec.cfg.ico.mu = 0.1;
  spec.cfg.convergence_time_s = 300;
  spec.autonomous = true;
  spec.sim.obstacle = "arena:h=0.08,d=0.75,levels=3";
  spec.sim.noise = 0.02;
  spec.sim.control_period_s = spec.cfg.control_period_s;
  spec.max_time_s = 900;
  const app::LearnResult r = app::runLearning(test::description(), spec);
  EXPECT_TRUE(r.converged) << r.reason;
  EXPECT_EQ(r.trials, 1);  // never put back
  EXPECT_EQ(r.falls, 0);
  EXPECT_GE(r.reflexes, 1);  // it ran into the first face, learned from it ...
  EXPECT_EQ(r.turns, r.reflexes);  // ... and turned away each time
  EXPECT_GT(r.rho1, 0.0);
  // ... then climbed at least two levels with the whole trunk, after the last reflex.
  EXPECT_GE(r.climbs, 2);
  EXPECT_GE(r.highest_level_m, 2 * 0.08 - 1e-9);
  EXPECT_EQ(r.successes, 0);  // no "success" events without a goal line
  EXPECT_GT(r.convergence_time_s, 0.0);
}
