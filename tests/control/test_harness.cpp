// The two harnesses (control::Harness, issue 29): how a trial starts, what the reflex is,
// and what putting the robot back clears. The original's semantics are those of its
// harness (gorobots_edu .../adaptive_climbing_control_ii/sim/main.cpp: resetSignals() and
// the reset on ir_reflex_reset > 0.98 of both US sides).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "control/Controller.h"

using namespace amos::control;

namespace {

ControllerConfig config(Harness h) {
  ControllerConfig cfg;
  cfg.harness = h;
  cfg.ico.learning = true;
  cfg.ico.mu = 0.1;
  return cfg;
}

// Feet on the ground, the given US readings ((range - d)/range: 1 = touching).
OriginalSensors sensors(double usRight, double usLeft) {
  OriginalSensors s;
  s.fs.fill(1.0);
  s.us = {usRight, usLeft};
  return s;
}

}  // namespace

TEST(Harness, NamesRoundTripAndAnUnknownOneIsRefused) {
  EXPECT_EQ(harnessByName("fresh"), Harness::Fresh);
  EXPECT_EQ(harnessByName("original"), Harness::Original);
  EXPECT_STREQ(harnessName(Harness::Original), "original");
  EXPECT_THROW(harnessByName("warm"), std::invalid_argument);
}

TEST(Harness, OriginalStartsWithTheStartUpGatesOpen) {
  const ControllerConfig fresh = config(Harness::Fresh), original = config(Harness::Original);
  EXPECT_EQ(makeState(fresh).step, 0);
  EXPECT_GT(makeState(original).step, original.reflex_start_steps);
  EXPECT_GT(makeState(original).step, original.bjc_start_steps);
  // The searching reflex acts from the first steps: feet that find no ground are extended,
  // while the fresh controller holds it for reflex_start_steps.
  Controller a(fresh), b(original);
  OriginalSensors air = sensors(0.0, 0.0);
  air.fs.fill(0.0);
  double searchedA = 0, searchedB = 0;
  for (int k = 0; k < 200; ++k) {
    a.stepOriginal(air), b.stepOriginal(air);
    for (int leg = 0; leg < amos::kLegs; ++leg)
      searchedA = std::max(searchedA, std::abs(a.state().acc_error[leg])),
      searchedB = std::max(searchedB, std::abs(b.state().acc_error[leg]));
  }
  EXPECT_EQ(searchedA, 0.0);
  EXPECT_GT(searchedB, 0.0);
}

TEST(Harness, OriginalReflexNeedsBothSidesLatchedFreshEitherSideNow) {
  Controller fresh(config(Harness::Fresh)), original(config(Harness::Original));
  // The right side runs into the obstacle; the left sees nothing.
  for (int k = 0; k < 60; ++k) fresh.stepOriginal(sensors(1.0, 0.0)), original.stepOriginal(sensors(1.0, 0.0));
  EXPECT_TRUE(fresh.outputs().reflex);
  EXPECT_FALSE(original.outputs().reflex);
  EXPECT_TRUE(original.state().ico[0].reflex_latch);
  // The right side backs off (its x0 decays) and later the left side fires: the latches add up.
  for (int k = 0; k < 60; ++k) original.stepOriginal(sensors(0.0, 0.0));
  EXPECT_EQ(original.outputs().x0[0], 0.0);
  EXPECT_FALSE(original.outputs().reflex);
  for (int k = 0; k < 60; ++k) original.stepOriginal(sensors(0.0, 1.0));
  EXPECT_TRUE(original.outputs().reflex);
}

TEST(Harness, ResetSignalsClearsTheLearningSignalsAndKeepsWhatTheOriginalKeeps) {
  Controller c(config(Harness::Original));
  for (int k = 0; k < 80; ++k) c.stepOriginal(sensors(1.0, 1.0));
  const ControllerState before = c.state();
  ASSERT_TRUE(c.outputs().reflex);
  ASSERT_GT(before.ico[0].rho1, 0.0);
  ASSERT_GT(before.ico[0].prolong, 0.0);
  c.resetSignals();
  EXPECT_FALSE(c.outputs().reflex);
  for (int k = 0; k < 2; ++k) {
    const IcoLearner& l = c.state().ico[k];
    EXPECT_FALSE(l.reflex_latch);
    EXPECT_EQ(l.x0, 0.0);
    EXPECT_EQ(l.x1, 0.0);
    EXPECT_EQ(l.prolong, 0.0);
    EXPECT_EQ(l.bjc_in, 0.0);
    for (double v : l.delay.buffer) EXPECT_EQ(v, 0.0);
    // Kept: the weight, the activities, the learner output, the delay line's position.
    EXPECT_EQ(l.rho1, before.ico[k].rho1);
    EXPECT_EQ(l.a0, before.ico[k].a0);
    EXPECT_EQ(l.a1, before.ico[k].a1);
    EXPECT_EQ(l.learner, before.ico[k].learner);
    EXPECT_EQ(l.delay.pos, before.ico[k].delay.pos);
  }
  // Nothing else of the controller: the CPG and the step count go on.
  EXPECT_EQ(c.state().step, before.step);
  EXPECT_EQ(c.state().cpg.net.out(0), before.cpg.net.out(0));
  // The next approach's BJC input comes from what is learned now, not from the last approach:
  // with the US quiet, the delay line gives 0 for its whole delay, where a controller not
  // reset replays the last approach's lean.
  Controller kept(config(Harness::Original));
  kept.setState(before);
  double replayed = 0;
  for (int k = 0; k < 100; ++k) {
    c.stepOriginal(sensors(0.0, 0.0));
    kept.stepOriginal(sensors(0.0, 0.0));
    ASSERT_EQ(c.state().ico[0].bjc_in, 0.0) << "step " << k;
    replayed = std::max(replayed, kept.state().ico[0].bjc_in);
  }
  EXPECT_GT(replayed, 0.1);
}
