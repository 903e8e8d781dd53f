// The trial judge (sim/TrialJudge.h) on a fake robot: each outcome with its reason, what
// happened at the obstacle, a NaN sensor and a model::Diverged as "diverged".
#include <gtest/gtest.h>

#include <algorithm>

#include "FakeRobot.h"
#include "model/Diverged.h"
#include "sim/TrialJudge.h"

using namespace amos;
using test::CallLog;

namespace {

struct TrialRun {
  sim::TrialResult result;
  CallLog log;
};

// A trial of the fake robot (0.1 s periods, dx per period) under rules and site.
TrialRun trial(const sim::TrialRules& rules, const sim::TrialSite& site, const std::function<void(test::FakeRobot&)>& setup = {},
          int reflex_after = 0) {
  TrialRun run;
  test::FakeRobot robot(run.log);
  if (setup) setup(robot);
  test::FakeController controller(run.log);
  controller.reflex_after = reflex_after;
  sim::TrialJudge judge(rules, site, controller);
  run.result = judge.result(sim::runLoop(robot, &controller, {}, judge));
  return run;
}

sim::TrialRules rules(double limit_s, double distance_m = 0) {
  sim::TrialRules r;
  r.time_limit_s = limit_s;
  r.distance_m = distance_m;
  return r;
}

}  // namespace

TEST(TrialJudge, TimeLimitEndsWithOrWithoutAGoal) {
  const TrialRun ended = trial(rules(1.0), {});
  EXPECT_EQ(ended.result.outcome, "completed");
  EXPECT_EQ(ended.result.reason, "time limit reached, no distance goal");
  EXPECT_EQ(ended.result.steps, 10);
  EXPECT_NEAR(ended.result.time_s, 1.0, 1e-12);
  EXPECT_NEAR(ended.result.distance_m, 1.0, 1e-12);
  EXPECT_EQ(ended.result.at_obstacle, "none");
  const TrialRun timeout = trial(rules(1.0, 5.0), {});
  EXPECT_EQ(timeout.result.outcome, "timeout");
  EXPECT_EQ(timeout.result.reason, "time limit reached before the goal");
}

TEST(TrialJudge, SuccessAtTheGoalDistance) {
  const TrialRun r = trial(rules(60, 0.35), {});
  EXPECT_EQ(r.result.outcome, "success");
  EXPECT_EQ(r.result.reason, "advanced the goal distance");
  EXPECT_EQ(r.result.steps, 4);
}

TEST(TrialJudge, FellLeftLaneAndReflex) {
  const TrialRun fell = trial(rules(60), {}, [](test::FakeRobot& r) { r.dpitch = 0.3; });  // 17 degrees per period
  EXPECT_EQ(fell.result.outcome, "fell");
  EXPECT_EQ(fell.result.reason, "trunk tilted beyond 60 degrees");
  EXPECT_EQ(fell.result.steps, 4);
  EXPECT_NEAR(fell.result.max_pitch_deg, 1.2 * 180 / M_PI, 1e-9);
  const TrialRun lane = trial(rules(60), {}, [](test::FakeRobot& r) { r.dy = -0.2; });
  EXPECT_EQ(lane.result.outcome, "left-lane");
  EXPECT_EQ(lane.result.steps, 3);
  EXPECT_NEAR(lane.result.lateral_m, -0.6, 1e-12);
  const TrialRun reflex = trial(rules(60), {}, {}, 2);
  EXPECT_EQ(reflex.result.outcome, "reflex");
  EXPECT_EQ(reflex.result.reason, "the reflex fired: the robot ran into the obstacle");
  EXPECT_EQ(reflex.result.steps, 2);
}

TEST(TrialJudge, WhatHappenedAtTheObstacle) {
  sim::TrialSite site;
  site.has_obstacle = true;
  site.half_trunk_m = 0.1;
  site.face_x_m = 0.5;
  EXPECT_EQ(trial(rules(1.0), site).result.at_obstacle, "climbed");  // trunk x reaches 1.0 > 0.6
  EXPECT_EQ(trial(rules(0.45), site).result.at_obstacle, "stuck");   // front 0.6 >= 0.47, rear never past
  EXPECT_EQ(trial(rules(0.2), site).result.at_obstacle, "not-reached");
  EXPECT_EQ(trial(rules(60), site, {}, 2).result.at_obstacle, "reflex");
}

TEST(TrialJudge, ANanSensorEndsItAsDivergedNamingTheSensor) {
  const TrialRun r = trial(rules(60), {}, [](test::FakeRobot& robot) { robot.nan_at_period = 3; });
  EXPECT_EQ(r.result.outcome, "diverged");
  EXPECT_EQ(r.result.reason, "sensor fc_R2 is not finite at t=0.3");
  EXPECT_EQ(r.result.steps, 3);
  EXPECT_NEAR(r.result.time_s, 0.3, 1e-12);
  // The controller never saw the frame: the last calls are that period's sense.
  EXPECT_EQ(r.log.back(), "sense");
  EXPECT_EQ(std::count(r.log.begin(), r.log.end(), "step"), 3);
}

TEST(TrialJudge, DivergedFromTheModelEndsItOtherErrorsPropagate) {
  const TrialRun r = trial(rules(60), {}, [](test::FakeRobot& robot) {
    robot.throw_at_period = 2;
    robot.make_error = [] { return std::make_exception_ptr(model::Diverged("joint speed runaway at t=0.2")); };
  });
  EXPECT_EQ(r.result.outcome, "diverged");
  EXPECT_EQ(r.result.reason, "joint speed runaway at t=0.2");
  EXPECT_EQ(r.result.steps, 2);
  EXPECT_NEAR(r.result.time_s, 0.2, 1e-12);
  EXPECT_THROW(trial(rules(60), {}, [](test::FakeRobot& robot) { robot.throw_at_period = 1; }), std::runtime_error);
}
