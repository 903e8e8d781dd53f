// The loop (sim/Loop.h) on a fake robot: the order of the calls in a period, the observers
// in the order given, stop requests, exceptions, the limits, a loop that senses nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "FakeRobot.h"
#include "sim/Limits.h"
#include "sim/Loop.h"

using namespace amos;
using test::CallLog;

namespace {

// Logs its hooks; ends after `periods` periods.
class LoggingJudge : public sim::Judge {
 public:
  LoggingJudge(CallLog& log, long periods) : log_(log), periods_(periods) {}
  void start(const RobotIO&) override { log_.push_back("judge.start"); }
  sim::Verdict before(const RobotIO&) override {
    log_.push_back("judge.before");
    return {};
  }
  sim::Verdict sensed(const RobotIO&, const SensorFrame&) override {
    log_.push_back("judge.sensed");
    return {};
  }
  sim::Verdict judge(const RobotIO&, const SensorFrame&, const MotorFrame&) override {
    log_.push_back("judge");
    return ++n_ >= periods_ ? sim::Verdict{"done", "enough"} : sim::Verdict{};
  }

 private:
  CallLog& log_;
  long periods_, n_ = 0;
};

}  // namespace

TEST(Loop, OnePeriodIsSenseStepCommandAdvanceObserversJudge) {
  CallLog log;
  test::FakeRobot robot(log);
  test::FakeController controller(log);
  test::NamedObserver a(log, "a"), b(log, "b");
  LoggingJudge judge(log, 2);
  const sim::LoopEnd end = sim::runLoop(robot, &controller, {&a, &b}, judge);
  const CallLog period = {"judge.before", "sense", "judge.sensed", "step", "command", "advance", "a.after", "b.after", "judge"};
  CallLog expected = {"judge.start", "a.start", "b.start"};
  expected.insert(expected.end(), period.begin(), period.end());
  expected.insert(expected.end(), period.begin(), period.end());
  expected.push_back("a.finish done");
  expected.push_back("b.finish done");
  EXPECT_EQ(log, expected);
  EXPECT_EQ(end.verdict.outcome, "done");
  EXPECT_EQ(end.verdict.reason, "enough");
  EXPECT_EQ(end.periods, 2);
}

TEST(Loop, AStopRequestEndsItBeforeTheNextPeriod) {
  CallLog log;
  test::FakeRobot robot(log);
  test::FakeController controller(log);
  std::atomic<bool> stop{false};
  test::NamedObserver a(log, "a");
  int periods = 0;
  a.on_after = [&] {
    if (++periods == 3) stop.store(true);  // as SIGINT's handler sets the flag
  };
  sim::PeriodLimit never(0);
  sim::LoopOptions lo;
  lo.stop = &stop;
  const sim::LoopEnd end = sim::runLoop(robot, &controller, {&a}, never, lo);
  EXPECT_EQ(end.verdict.outcome, sim::kStoppedOutcome);
  EXPECT_EQ(end.periods, 3);
  EXPECT_EQ(robot.advances(), 3);
  EXPECT_EQ(std::count(log.begin(), log.end(), "sense"), 3);  // no sense() after the request
  EXPECT_EQ(log.back(), "a.finish stopped");
}

TEST(Loop, AStopRequestedBeforehandRunsNoPeriod) {
  CallLog log;
  test::FakeRobot robot(log);
  test::FakeController controller(log);
  std::atomic<bool> stop{true};
  sim::PeriodLimit never(0);
  sim::LoopOptions lo;
  lo.stop = &stop;
  EXPECT_EQ(sim::runLoop(robot, &controller, {}, never, lo).periods, 0);
  EXPECT_TRUE(log.empty());
}

TEST(Loop, AnExceptionIsRethrownUnlessTheJudgeTurnsItIntoAnEnd) {
  CallLog log;
  test::FakeRobot robot(log);
  robot.throw_at_period = 1;
  test::FakeController controller(log);
  test::NamedObserver a(log, "a");
  sim::PeriodLimit never(0);
  EXPECT_THROW(sim::runLoop(robot, &controller, {&a}, never), std::runtime_error);
  EXPECT_EQ(log.back(), "advance");  // no finish() after an error

  class Mapping : public sim::PeriodLimit {
   public:
    Mapping() : PeriodLimit(0) {}
    sim::Verdict failed(const RobotIO&, const std::exception& e) override { return {"error", e.what()}; }
  } mapping;
  CallLog log2;
  test::FakeRobot robot2(log2);
  robot2.throw_at_period = 2;
  const sim::LoopEnd end = sim::runLoop(robot2, &controller, {}, mapping);
  EXPECT_EQ(end.verdict.outcome, "error");
  EXPECT_EQ(end.verdict.reason, "boom");
  EXPECT_EQ(end.periods, 2);
}

TEST(Loop, PeriodLimitRunsThatManyPeriods) {
  CallLog log;
  test::FakeRobot robot(log);
  test::FakeController controller(log);
  sim::PeriodLimit three(3);
  const sim::LoopEnd end = sim::runLoop(robot, &controller, {}, three);
  EXPECT_EQ(end.periods, 3);
  EXPECT_EQ(robot.advances(), 3);
  EXPECT_EQ(end.verdict.outcome, "completed");
}

TEST(Loop, TimeLimitLooksBeforeEveryPeriod) {
  CallLog log;
  test::FakeRobot robot(log);
  test::FakeController controller(log);
  sim::TimeLimit limit(0.25);  // periods start at 0, 0.1, 0.2; not at 0.3
  EXPECT_EQ(sim::runLoop(robot, &controller, {}, limit).periods, 3);
  CallLog none;
  test::FakeRobot idle(none);
  sim::TimeLimit zero(0);
  EXPECT_EQ(sim::runLoop(idle, &controller, {}, zero).periods, 0);
  EXPECT_TRUE(none.empty());
}

TEST(Loop, WithoutControllerOrSensingItOnlyAdvances) {
  CallLog log;
  test::FakeRobot robot(log);
  sim::PeriodLimit two(2);
  sim::LoopOptions lo;
  lo.sense = false;
  sim::runLoop(robot, nullptr, {}, two, lo);
  EXPECT_EQ(log, (CallLog{"advance", "advance"}));
}

TEST(Loop, FirstNonFiniteSensorNamesIt) {
  SensorFrame s;
  EXPECT_EQ(sim::firstNonFiniteSensor(s), "");  // current_a NaN: no sensor, not looked at
  s.joint[motorIndex(JointKind::CTr, L1)] = INFINITY;
  EXPECT_EQ(sim::firstNonFiniteSensor(s), "joint_CL1");
  s.us[1] = std::nan("");
  EXPECT_EQ(sim::firstNonFiniteSensor(s), "us_left");
}
