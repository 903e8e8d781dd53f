// Autonomous learning (no resets, paper Video S1): in the arena the reflex turns the robot
// half a revolution away from the face it ran into; it walks back across, meets the
// opposite face, and once rho1 has grown it climbs terrace after terrace without a reflex.
#include <gtest/gtest.h>

#include "Harness.h"
#include "sim/Learning.h"

#include <cmath>

using namespace amos;

namespace {
sim::LearnResult autonomousRun(control::Harness h) {
  sim::LearnSpec spec;
  spec.cfg = test::neuralConfig(0.03);
  spec.cfg.ico.mu = 0.1;
  spec.cfg.convergence_time_s = 300;
  spec.cfg.harness = h;
  spec.autonomous = true;
  spec.sim.obstacle = "arena:h=0.08,d=0.75,levels=3";
  spec.sim.noise = 0.02;
  spec.sim.control_period_s = spec.cfg.control_period_s;
  spec.max_time_s = 900;
  return sim::runLearning(test::description(), spec);
}

void expectTurnsAwayThenClimbs(const sim::LearnResult& r) {
  EXPECT_TRUE(r.converged) << r.reason;
  EXPECT_EQ(r.trials, 1);  // never put back
  EXPECT_EQ(r.falls, 0);
  EXPECT_GE(r.reflexes, 1);  // it ran into the first face, learned from it ...
  EXPECT_EQ(r.turns, r.reflexes);  // ... and turned away each time (one reflex a collision)
  EXPECT_GT(r.rho1, 0.0);
  // ... then climbed at least two levels with the whole trunk, after the last reflex.
  EXPECT_GE(r.climbs, 2);
  EXPECT_GE(r.highest_level_m, 2 * 0.08 - 1e-9);
  EXPECT_EQ(r.successes, 0);  // no "success" events without a goal line
  EXPECT_GT(r.convergence_time_s, 0.0);
}
}  // namespace

TEST(AutonomousLearning, TurnsAwayThenClimbsTerracesWithoutReset) {
  expectTurnsAwayThenClimbs(autonomousRun(control::Harness::Fresh));
}

// The original harness's reflex is a latch: it is cleared once the robot is away from the face
// (x0 decayed on both sides), so a collision counts once, as with the fresh harness.
TEST(AutonomousLearning, TheOriginalHarnessCountsEachCollisionOnce) {
  expectTurnsAwayThenClimbs(autonomousRun(control::Harness::Original));
}

// The half turn completes with the slowest gait: the wave gait needs about 330 control
// steps per quarter turn, so a stage timeout shorter than that would cut it to a quarter.
TEST(AutonomousLearning, TheWaveGaitCompletesTheHalfTurnAwayFromAStep) {
  control::ControllerConfig cfg = test::neuralConfig(0.03);
  cfg.avoidance.enabled = true;
  control::Controller controller(cfg);
  model::SimOptions so;
  so.obstacle = "step:h=0.12,d=0.3";  // too high without leaning: the reflex fires
  so.control_period_s = cfg.control_period_s;
  model::SimRobot robot(test::description(), so);
  while (robot.time() < 200) {
    robot.command(controller.step(robot.sense()));
    robot.advance();
  }
  EXPECT_EQ(controller.state().avoid.turns, 1);
  EXPECT_EQ(controller.state().avoid.pending_rad, 0.0);
  EXPECT_NEAR(std::abs(controller.state().avoid.heading_ref), M_PI, 1e-12);
  EXPECT_LT(std::abs(std::remainder(robot.trunkPose().yaw - controller.state().avoid.heading_ref, 2 * M_PI)), 0.5);
}
