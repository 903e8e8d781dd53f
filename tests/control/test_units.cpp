// Independent unit tests of the modules and switches.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "Harness.h"
#include "control/ElevatorReflex.h"
#include "control/MotorMapping.h"

using namespace amos::control;
using namespace amos::control::test;

namespace {
// Mean period (steps) of the CPG from upward zero crossings between steps 300 and 1000.
double cpgPeriod(double c) {
  Cpg cpg;
  std::vector<int> ups;
  double prev = cpg.net.out(0);
  for (int k = 0; k < 1000; ++k) {
    cpg.step(c);
    if (k >= 300 && prev < 0.0 && cpg.net.out(0) >= 0.0) ups.push_back(k);
    prev = cpg.net.out(0);
  }
  return ups.size() < 2 ? 0.0 : double(ups.back() - ups.front()) / double(ups.size() - 1);
}
}  // namespace

TEST(Cpg, PeriodShrinksAsCGrows) {
  double last = 1e9;
  for (double c : {0.03, 0.06, 0.09, 0.12, 0.15, 0.18}) {
    const double p = cpgPeriod(c);
    EXPECT_LT(p, last) << "c = " << c;
    last = p;
  }
  EXPECT_NEAR(cpgPeriod(0.03), 87.4, 0.5);  // vectors' README
  EXPECT_NEAR(cpgPeriod(0.18), 30.4, 0.5);
}

TEST(Cpg, InvalidCRejectedWithTheValue) {
  for (double c : {0.0, -0.05, 0.2, 1.0, std::numeric_limits<double>::quiet_NaN()}) {
    ControllerConfig cfg;
    cfg.c = c;
    try {
      Controller ctl(cfg);
      ADD_FAILURE() << "accepted c = " << c;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::isnan(c) ? "nan" : std::to_string(c)),
                std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(validateC(0.19));
  EXPECT_NO_THROW(validateC(0.001));
  // Also rejected when changed on a running controller or passed to step().
  Controller ctl;
  ControllerConfig bad;
  bad.c = 0.25;
  EXPECT_THROW(ctl.setConfig(bad), std::invalid_argument);
  ControllerState s = makeState(ControllerConfig{});
  EXPECT_THROW(stepOriginal(bad, s, flatGround()), std::invalid_argument);
}

TEST(Cpg, GaitNames) {
  EXPECT_EQ(gaitByName("wave"), 0.03);
  EXPECT_EQ(gaitByName("tetrapod"), 0.06);
  EXPECT_EQ(gaitByName("caterpillar"), 0.09);
  EXPECT_EQ(gaitByName("intermixed"), 0.12);
  EXPECT_EQ(gaitByName("slow-tripod"), 0.15);
  EXPECT_EQ(gaitByName("fast-tripod"), 0.18);
  EXPECT_THROW(gaitByName("gallop"), std::invalid_argument);
}

TEST(DelayLines, DocumentedPhaseOffsets) {
  // TC: R2 0, R1 16, R0 32, L2 48, L1 64, L0 80; CTr: 0, 17, 34, 48, 65, 82 steps behind
  // the hind-leg motor neuron of the same side (the left side reads the right CTr line).
  const ControllerConfig cfg = ControllerConfig::original(0.09);
  ControllerState s = makeState(cfg);
  std::vector<std::array<double, amos::kMotors>> mn, pre;
  for (int k = 0; k < 400; ++k) {
    stepOriginal(cfg, s, flatGround());
    std::array<double, amos::kMotors> m{};
    for (int i = 0; i < amos::kMotors; ++i) m[i] = s.mn.out(i);
    mn.push_back(m);
    pre.push_back(s.pre);
  }
  const int tcDelay[6] = {32, 16, 0, 80, 64, 48}, ctrDelay[6] = {34, 17, 0, 82, 65, 48};
  for (int leg = 0; leg < 6; ++leg) {
    EXPECT_EQ(s.delays.tcDelay(leg), tcDelay[leg]);
    EXPECT_EQ(s.delays.ctrDelay(leg), ctrDelay[leg]);
  }
  const int trSrc = amos::motorIndex(amos::JointKind::TC, amos::R2);
  const int tlSrc = amos::motorIndex(amos::JointKind::TC, amos::L2);
  const int ctrSrc = amos::motorIndex(amos::JointKind::CTr, amos::R2);
  for (int k = 100; k < 400; ++k)
    for (int leg = 0; leg < 6; ++leg) {
      const int src = amos::isLeftLeg(leg) ? tlSrc : trSrc;
      EXPECT_EQ(pre[k][amos::motorIndex(amos::JointKind::TC, leg)], mn[k - tcDelay[leg]][src]);
      const double c = mn[k - ctrDelay[leg]][ctrSrc], cPrev = mn[k - 1 - ctrDelay[leg]][ctrSrc];
      // While the delayed CTr signal falls, the command is -1 (stance).
      EXPECT_EQ(pre[k][amos::motorIndex(amos::JointKind::CTr, leg)], cPrev > c ? -1.0 : c);
    }
}

TEST(Ico, RhoChangesOnlyOnPositiveReflexChanges) {
  IcoParams p;
  p.mu = 0.1;
  IcoLearner l(100);
  // No reflex: a strong predictive signal alone never changes rho1.
  for (int k = 0; k < 500; ++k) l.step(0.8, p, 100);
  EXPECT_GT(l.x1, 0.5);
  EXPECT_EQ(l.rho1, 0.0);
  // Reflex rising: rho1 grows, and only in steps with dx0 > 0.
  double rho = l.rho1;
  for (int k = 0; k < 200; ++k) {
    l.step(1.0, p, 100);
    if (l.d_reflex > 0.0) EXPECT_GT(l.rho1, rho);
    else EXPECT_EQ(l.rho1, rho);
    rho = l.rho1;
  }
  EXPECT_GT(rho, 0.0);
  EXPECT_TRUE(l.reflex_latch);
  // Reflex falling: rho1 never decreases.
  for (int k = 0; k < 200; ++k) {
    l.step(0.0, p, 100);
    EXPECT_EQ(l.rho1, rho);
  }
  // Learning switched off: no change even with a reflex.
  p.learning = false;
  for (int k = 0; k < 300; ++k) l.step(k < 150 ? 1.0 : 0.0, p, 100);
  EXPECT_EQ(l.rho1, rho);
}

TEST(Ico, ConvergenceAfter900sWithoutChange) {
  ControllerConfig cfg;  // control period 1/27 s
  Controller ctl(cfg);
  OriginalSensors in = flatGround();
  in.us = {1.0, 1.0};
  for (int k = 0; k < 300; ++k) ctl.stepOriginal(in);
  EXPECT_GT(ctl.outputs().rho1[0], 0.0);
  EXPECT_TRUE(ctl.outputs().reflex);
  EXPECT_FALSE(ctl.outputs().converged);
  in.us = {0.0, 0.0};
  const long needed = std::lround(900.0 * 27.0);
  long steps = 0;
  while (!ctl.outputs().converged && steps < 2 * needed) {
    ctl.stepOriginal(in);
    ++steps;
  }
  EXPECT_NEAR(steps, needed, 2);  // 24300 steps at 27 Hz, counted from the last change
}

TEST(Switches, BjcOffHoldsNormalPositionAndOmegaScalesRho1) {
  OriginalSensors in = flatGround();
  in.us = {0.8, 0.8};
  ControllerConfig on;
  on.rho1_initial = 0.02;
  ControllerConfig off = on;
  off.bjc_enabled = false;
  ControllerConfig five = on;
  five.ico.omega = 5.0;
  Controller a(on), b(off), c(five);
  for (int k = 0; k < 400; ++k) {
    a.stepOriginal(in);
    b.stepOriginal(in);
    c.stepOriginal(in);
  }
  EXPECT_GT(a.outputs().bj, 0.05);          // leaning before the obstacle
  EXPECT_EQ(b.outputs().bj, 0.0);           // BJC off
  EXPECT_EQ(b.state().cmd.cmd[18], 0.0);
  EXPECT_GT(c.outputs().bj, a.outputs().bj);
  EXPECT_LT(c.outputs().bj, 1.0);            // not saturated
  EXPECT_EQ(c.outputs().rho1[0], 0.02);      // learned weight itself unchanged (no reflex)
  EXPECT_NEAR(c.outputs().learner[0], 5.0 * a.outputs().learner[0], 1e-12);
  EXPECT_FALSE(a.outputs().reflex);
}

TEST(Switches, ReflexesOff) {
  ControllerConfig cfg = ControllerConfig::original();
  cfg.searching_reflex = false;
  ControllerState s = makeState(cfg);
  OriginalSensors in = flatGround();
  in.fs.fill(0.0);  // no ground anywhere: the searching reflex would drive hard
  for (int k = 0; k < 700; ++k) stepOriginal(cfg, s, in);
  for (double e : s.acc_error) EXPECT_EQ(e, 0.0);
  cfg.searching_reflex = true;
  ControllerState t = makeState(cfg);
  double maxAcc = 0.0;
  for (int k = 0; k < 700; ++k) {
    stepOriginal(cfg, t, in);
    for (double e : t.acc_error) maxAcc = std::max(maxAcc, e);
  }
  EXPECT_GT(maxAcc, 1.0);
}

TEST(ElevatorReflex, LiftsOnlyInSwing) {
  ElevatorInputs e;
  e.ir[amos::R1] = 1.0;
  e.fs.fill(-0.99);
  std::array<double, amos::kMotors> cmd{};
  applyElevatorReflex(e, cmd);  // TC not moving forward: stance -> no effect
  for (double v : cmd) EXPECT_EQ(v, 0.0);
  e.delta_tc[amos::R1] = 0.01;
  e.angle[amos::motorIndex(amos::JointKind::TC, amos::R1)] = 0.5;
  applyElevatorReflex(e, cmd);
  EXPECT_EQ(cmd[amos::motorIndex(amos::JointKind::CTr, amos::R1)], 1.0);
  EXPECT_EQ(cmd[amos::motorIndex(amos::JointKind::FTi, amos::R1)], 0.7);
  EXPECT_EQ(cmd[amos::motorIndex(amos::JointKind::TC, amos::R1)], -0.8);
  EXPECT_EQ(cmd[amos::motorIndex(amos::JointKind::CTr, amos::R0)], 0.0);
}

TEST(Sensors, SensorFrameConversion) {
  amos::SensorFrame f;
  for (int m = 0; m < amos::kMotors; ++m)
    f.joint[m] = commandToDegrees(m, 0.3) * M_PI / 180.0;  // joints at command 0.3
  f.fc = {1, 0, 1, 0, 1, 0};
  f.us = {0.2, 0.4};
  f.yaw = 0.1;
  const OriginalSensors o = fromSensorFrame(f);
  for (int m = 0; m < amos::kMotors; ++m) EXPECT_NEAR(o.angle[m], 0.3, 1e-12) << m;
  EXPECT_EQ(o.fs, f.fc);
  EXPECT_EQ(o.us, f.us);
  EXPECT_NEAR(o.by_ori, -std::sin(0.1), 1e-15);
  EXPECT_NEAR(fromSensorFrame(f, 0.1).by_ori, 0.0, 1e-15);
  // Command convention of the servos (the model maps them the same way).
  EXPECT_DOUBLE_EQ(commandToDegrees(12, -1.0), -130.0);
  EXPECT_DOUBLE_EQ(commandToDegrees(1, 1.0), 60.0);
  EXPECT_DOUBLE_EQ(commandToDegrees(0, 1.0), 70.0);
  EXPECT_DOUBLE_EQ(commandToDegrees(18, 1.0), 45.0);
}

TEST(Steering, HeadingHoldTurnsBackTowardsReference) {
  // Heading rotated clockwise (yaw < 0): BY_ori > 0 raises the left steer input, which
  // weakens (and reverses) the left TC swing, so the robot turns left (back).
  Controller ctl(ControllerConfig::original());
  amos::SensorFrame f;
  f.fc.fill(1.0);
  f.yaw = -0.2;
  for (int k = 0; k < 5; ++k) ctl.step(f);
  EXPECT_GT(ctl.state().steer[0], ctl.state().steer[1]);
}

TEST(ObstacleAvoidance, ABlockedTurnEndsAfterTheStageTimeoutAndRearms) {
  ControllerConfig cfg;
  cfg.avoidance.enabled = true;
  Controller ctl(cfg);
  amos::SensorFrame f;
  f.fc.fill(1.0);
  f.us = {1.0, 1.0};
  for (int k = 0; k < 50; ++k) ctl.step(f);
  ASSERT_EQ(ctl.state().avoid.turns, 1);
  f.us = {0.0, 0.0};  // reflex gone, but the heading never follows (yaw stays 0)
  for (int k = 0; k < cfg.avoidance.stage_timeout_steps + 10; ++k) ctl.step(f);
  EXPECT_EQ(ctl.state().avoid.pending_rad, 0.0);                  // the rest of the turn dropped
  EXPECT_NEAR(ctl.state().avoid.heading_ref, M_PI / 2, 1e-15);   // the first stage stays
  f.us = {1.0, 1.0};
  for (int k = 0; k < 50; ++k) ctl.step(f);
  EXPECT_EQ(ctl.state().avoid.turns, 2);  // re-armed: a new contact turns again
}

TEST(ObstacleAvoidance, ParametersOutOfRangeAreRefused) {
  for (auto bad : {+[](AvoidanceParams& p) { p.max_stage_rad = 0; }, +[](AvoidanceParams& p) { p.stage_done_rad = 2; },
                   +[](AvoidanceParams& p) { p.stage_timeout_steps = 0; }, +[](AvoidanceParams& p) { p.trigger = 0; }}) {
    ControllerConfig cfg;
    bad(cfg.avoidance);
    EXPECT_THROW(Controller{cfg}, std::invalid_argument);
  }
}

TEST(ObstacleAvoidance, ReflexTurnsHeadingAwayFromObstacleInStages) {
  ControllerConfig cfg;
  cfg.avoidance.enabled = true;
  ASSERT_NEAR(cfg.avoidance.turn_rad, M_PI, 1e-15);  // half a revolution by default
  Controller ctl(cfg);
  amos::SensorFrame f;
  f.fc.fill(1.0);
  f.us = {1.0, 0.95};  // obstacle ahead, a bit more on the right
  int turns = 0;
  for (int k = 0; k < 100; ++k) {  // (the whole unfinished turn stays below stage_timeout_steps)
    ctl.step(f);
    turns += ctl.outputs().avoidance_turn;
  }
  EXPECT_EQ(turns, 1);  // no re-trigger while the reflex persists
  // First stage: a quarter turn to the left; the rest waits until the heading follows.
  EXPECT_NEAR(ctl.state().avoid.heading_ref, M_PI / 2, 1e-15);
  EXPECT_NEAR(ctl.state().avoid.pending_rad, M_PI / 2, 1e-15);
  // The steer inputs now turn the robot: left side reversed, right side forward.
  EXPECT_EQ(ctl.state().steer[0], 1.0);
  EXPECT_EQ(ctl.state().steer[1], -1.0);
  // Reflex released, still 0.5 rad from the stage's heading: no next stage yet, and a
  // new contact while the turn is unfinished does not trigger.
  f.us = {0.0, 0.0};
  f.yaw = M_PI / 2 - 0.5;
  for (int k = 0; k < 100; ++k) ctl.step(f);
  f.us = {0.9, 1.0};
  for (int k = 0; k < 50; ++k) {
    ctl.step(f);
    turns += ctl.outputs().avoidance_turn;
  }
  EXPECT_EQ(turns, 1);
  EXPECT_NEAR(ctl.state().avoid.heading_ref, M_PI / 2, 1e-15);
  // Within stage_done_rad of it: the second quarter.
  f.us = {0.0, 0.0};
  f.yaw = M_PI / 2 - 0.2;
  ctl.step(f);
  EXPECT_NEAR(ctl.state().avoid.heading_ref, M_PI, 1e-15);
  EXPECT_EQ(ctl.state().avoid.pending_rad, 0.0);
  // After the turn, a contact on the left turns right.
  f.yaw = M_PI;
  f.us = {0.0, 0.0};
  for (int k = 0; k < 200; ++k) ctl.step(f);
  f.us = {0.9, 1.0};
  for (int k = 0; k < 300; ++k) {
    ctl.step(f);
    turns += ctl.outputs().avoidance_turn;
  }
  EXPECT_EQ(turns, 2);
  EXPECT_NEAR(ctl.state().avoid.heading_ref, M_PI / 2, 1e-15);  // left obstacle: turn right
  // Disabled by default.
  Controller plain{ControllerConfig{}};
  for (int k = 0; k < 300; ++k) plain.step(f);
  EXPECT_EQ(plain.state().avoid.turns, 0);
}
