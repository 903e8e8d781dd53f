// The judge of a trial: why it stops (success / reflex / timeout / left-lane / fell /
// diverged / ended) and what happened at the obstacle, from the trunk's pose period by
// period. Over RobotIO and plain numbers (TrialSite): no Simbody, so tests/sim judges a fake robot.
#pragma once

#include <exception>
#include <string>

#include "robot/RobotIO.h"
#include "sim/Loop.h"

namespace amos::sim {

// When a trial ends.
struct TrialRules {
  double time_limit_s = 60;
  double distance_m = 0;        // > 0: success when the trunk has advanced this far
  double lane_half_width_m = 0.5;
  double fall_angle_deg = 60;   // roll or pitch beyond this counts as fallen
};

// The trial's geometry, from the simulated robot (sim/Trial.h: siteOf).
struct TrialSite {
  double half_trunk_m = 0;    // the rear segment's reference point to either end of the trunk
  bool has_obstacle = false;
  double face_x_m = 0;        // the obstacle's face
};

// What happened at the obstacle, apart from why the trial stopped (outcome):
//   climbed      the whole trunk got past the obstacle's face (x > face)
//   reflex       the reflex fired: the robot ran into it
//   stuck        the front came within kReachedMargin of the face but the trunk never got past
//   not-reached  the front never came that close
//   none         no obstacle
struct TrialResult {
  std::string outcome;  // success | reflex | timeout | left-lane | fell | diverged | completed
  std::string reason;
  std::string at_obstacle = "none";
  double time_s = 0, distance_m = 0, lateral_m = 0;
  double max_pitch_deg = 0, max_roll_deg = 0;
  long steps = 0;
};

constexpr double kReachedMargin = 0.03;  // [m] front face this close to the obstacle's face: reached

class TrialJudge : public Judge {
 public:
  // controller: asked for reflex() after every period.
  TrialJudge(const TrialRules& rules, const TrialSite& site, const TrialController& controller);
  void start(const RobotIO& robot) override;
  // A sensor that is NaN or infinite: diverged, naming it.
  Verdict sensed(const RobotIO& robot, const SensorFrame& s) override;
  // In this order: fell, reflex, left-lane, success, timeout/completed (completed: the time
  // limit reached without a distance goal, which is all such a trial was asked to do).
  Verdict judge(const RobotIO& robot, const SensorFrame& s, const MotorFrame& m) override;
  // model::Diverged: diverged with its message; anything else is rethrown.
  Verdict failed(const RobotIO& robot, const std::exception& e) override;
  // The trial's result once the loop ended with `end`.
  TrialResult result(const LoopEnd& end) const;

 private:
  TrialRules rules_;
  TrialSite site_;
  const TrialController& controller_;
  TrunkPose start_{};
  TrialResult r_;
  bool reached_ = false, climbed_ = false;
};

}  // namespace amos::sim
