// The simplest judges: a number of periods (amos robot and log --duration, amos validate's
// one period per logged record) and a simulated time (amos bench's open-loop walk). Both
// look before every period, as a `while` condition does, so a limit already reached runs
// no period at all.
#pragma once

#include <string>

#include "sim/Loop.h"

namespace amos::sim {

// Ends before period max_periods + 1 with outcome "completed"; max_periods <= 0: never.
class PeriodLimit : public Judge {
 public:
  explicit PeriodLimit(long max_periods) : max_(max_periods) {}
  Verdict before(const RobotIO&) override {
    if (max_ > 0 && periods_ >= max_) return {"completed", "ran " + std::to_string(max_) + " periods"};
    return {};
  }
  Verdict judge(const RobotIO&, const SensorFrame&, const MotorFrame&) override {
    ++periods_;
    return {};
  }
  long periods() const { return periods_; }

 private:
  long max_;
  long periods_ = 0;
};

// Ends before the first period that would start at or after limit_s (1 ns tolerance).
class TimeLimit : public Judge {
 public:
  explicit TimeLimit(double limit_s) : limit_(limit_s) {}
  Verdict before(const RobotIO& robot) override {
    if (robot.time() < limit_ - 1e-9) return {};
    return {"completed", "time limit reached"};
  }
  Verdict judge(const RobotIO&, const SensorFrame&, const MotorFrame&) override { return {}; }

 private:
  double limit_;
};

}  // namespace amos::sim
