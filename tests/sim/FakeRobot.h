// A RobotIO without Simbody for the loop's tests: it writes every call into a shared log
// and moves its trunk by a fixed step per advance().
#pragma once

#include <cmath>
#include <exception>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "robot/RobotIO.h"
#include "sim/Loop.h"

namespace amos::test {

using CallLog = std::vector<std::string>;

class FakeRobot : public RobotIO {
 public:
  explicit FakeRobot(CallLog& log) : log_(log) {}
  SensorFrame sense() override {
    log_.push_back("sense");
    SensorFrame s;
    s.time_s = t_;
    if (nan_at_period >= 0 && advances_ == nan_at_period) s.fc[2] = std::nan("");
    return s;
  }
  void command(const MotorFrame& m) override {
    log_.push_back("command");
    last = m;
  }
  void advance() override {
    log_.push_back("advance");
    if (throw_at_period >= 0 && advances_ == throw_at_period) std::rethrow_exception(make_error());
    ++advances_;
    t_ += period;
    pose.x += dx;
    pose.y += dy;
    pose.pitch += dpitch;
  }
  double time() const override { return t_; }
  double controlPeriod() const override { return period; }
  TrunkPose trunkPose() const override { return pose; }
  ServoSample servoSample() const override { return {}; }

  double period = 0.1, dx = 0.1, dy = 0, dpitch = 0;
  int nan_at_period = -1;    // sense() of this period (0 = the first) gives fc_R2 NaN
  int throw_at_period = -1;  // advance() of this period throws error()
  std::function<std::exception_ptr()> make_error = [] { return std::make_exception_ptr(std::runtime_error("boom")); };
  TrunkPose pose{};
  MotorFrame last{};
  int advances() const { return advances_; }

 private:
  CallLog& log_;
  double t_ = 0;
  int advances_ = 0;
};

// Logs its step; reflex() from a flag.
class FakeController : public sim::TrialController {
 public:
  explicit FakeController(CallLog& log) : log_(log) {}
  MotorFrame step(const SensorFrame&) override {
    log_.push_back("step");
    ++steps;
    return {};
  }
  bool reflex() const override { return reflex_after > 0 && steps >= reflex_after; }
  int steps = 0, reflex_after = 0;

 private:
  CallLog& log_;
};

class NamedObserver : public sim::TrialObserver {
 public:
  NamedObserver(CallLog& log, std::string name) : log_(log), name_(std::move(name)) {}
  void start(const RobotIO&) override { log_.push_back(name_ + ".start"); }
  void afterPeriod(const RobotIO&, const SensorFrame&, const MotorFrame&) override {
    log_.push_back(name_ + ".after");
    if (on_after) on_after();
  }
  void finish(const sim::LoopEnd& e) override { log_.push_back(name_ + ".finish " + e.verdict.outcome); }
  std::function<void()> on_after;

 private:
  CallLog& log_;
  std::string name_;
};

}  // namespace amos::test
