// One trial: the closed loop sense -> controller -> command -> advance at the control
// rate, judged every period, optionally recorded as a time series.
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "model/SimRobot.h"
#include "robot/RobotIO.h"

namespace amos::app {

// What drives the robot in a trial (the neural controller, the open-loop gait, ...).
class TrialController {
 public:
  virtual ~TrialController() = default;
  virtual MotorFrame step(const SensorFrame& s) = 0;
  virtual bool reflex() const { return false; }  // the robot ran into an obstacle
  // Extra values for the time series, named once in logNames().
  virtual std::vector<std::string> logNames() const { return {}; }
  virtual std::vector<double> logValues() const { return {}; }
};

struct TrialResult;

// Something that watches a trial period by period (energy accounting, extra logs) and
// adds its figures to the trial's summary. The loop calls it after every advance().
class TrialObserver {
 public:
  virtual ~TrialObserver() = default;
  virtual void start(const model::SimRobot&) {}
  virtual void afterPeriod(const model::SimRobot&, const SensorFrame&, const MotorFrame&) {}
  virtual std::vector<std::string> logNames() const { return {}; }
  virtual std::vector<double> logValues() const { return {}; }
  virtual void summarize(const model::SimRobot&, const TrialResult&, nlohmann::json&) const {}
};

struct TrialSpec {
  double time_limit_s = 60;
  double distance_m = 0;        // > 0: success when the trunk has advanced this far
  double lane_half_width_m = 0.5;
  double fall_angle_deg = 60;   // roll or pitch beyond this counts as fallen
  std::string timeseries_path;  // empty: no time series
  std::vector<TrialObserver*> observers;
};

// What happened at the obstacle, apart from why the trial stopped (outcome):
//   climbed      the whole trunk got past the obstacle's face (x > face)
//   reflex       the reflex fired: the robot ran into it
//   stuck        the front came within kReachedMargin of the face but the trunk never got past
//   not-reached  the front never came that close
//   none         no obstacle
struct TrialResult {
  std::string outcome;  // success | reflex | timeout | left-lane | fell | diverged | ended
  std::string reason;
  std::string at_obstacle = "none";
  double time_s = 0, distance_m = 0, lateral_m = 0;
  double max_pitch_deg = 0, max_roll_deg = 0;
  long steps = 0;
};

constexpr double kReachedMargin = 0.03;  // [m] front face this close to the obstacle's face: reached

TrialResult runTrial(model::SimRobot& robot, TrialController& controller, const TrialSpec& spec);

// The result's fields of a trial summary (outcome ... control_steps), shared by `amos trial`
// and the energy runs so both summaries keep the same names; callers add the rest.
nlohmann::json trialResultJson(const TrialResult& r);

}  // namespace amos::app
