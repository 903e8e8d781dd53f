#include "sim/TrialJudge.h"

#include <algorithm>
#include <cmath>

#include "model/Diverged.h"
#include "common/Number.h"

namespace amos::sim {
namespace {
constexpr double kRad2Deg = 180.0 / M_PI;
}

TrialJudge::TrialJudge(const TrialRules& rules, const TrialSite& site, const TrialController& controller)
    : rules_(rules), site_(site), controller_(controller) {}

void TrialJudge::start(const RobotIO& robot) {
  start_ = robot.trunkPose();
  r_ = TrialResult{};
  reached_ = climbed_ = false;
}

Verdict TrialJudge::sensed(const RobotIO& robot, const SensorFrame& s) {
  const std::string bad = firstNonFiniteSensor(s);
  if (bad.empty()) return {};
  r_.time_s = robot.time();
  return {"diverged", "sensor " + bad + " is not finite at t=" + amos::shortNumber(s.time_s)};
}

Verdict TrialJudge::judge(const RobotIO& robot, const SensorFrame&, const MotorFrame&) {
  ++r_.steps;
  const TrunkPose p = robot.trunkPose();
  r_.time_s = robot.time();
  r_.distance_m = p.x - start_.x;
  r_.lateral_m = p.y - start_.y;
  r_.max_pitch_deg = std::max(r_.max_pitch_deg, std::abs(p.pitch) * kRad2Deg);
  r_.max_roll_deg = std::max(r_.max_roll_deg, std::abs(p.roll) * kRad2Deg);
  const double half = site_.half_trunk_m, face = site_.face_x_m;
  reached_ = reached_ || p.x + half >= face - kReachedMargin;
  climbed_ = climbed_ || p.x - half > face;
  if (std::abs(p.roll) * kRad2Deg > rules_.fall_angle_deg || std::abs(p.pitch) * kRad2Deg > rules_.fall_angle_deg)
    return {"fell", "trunk tilted beyond " + amos::shortNumber(rules_.fall_angle_deg) + " degrees"};
  if (controller_.reflex()) return {"reflex", "the reflex fired: the robot ran into the obstacle"};
  if (std::abs(r_.lateral_m) > rules_.lane_half_width_m) return {"left-lane", "trunk left the lane sideways"};
  if (rules_.distance_m > 0 && r_.distance_m >= rules_.distance_m) return {"success", "advanced the goal distance"};
  if (r_.time_s >= rules_.time_limit_s - 1e-9) {
    if (rules_.distance_m > 0) return {"timeout", "time limit reached before the goal"};
    return {"completed", "time limit reached, no distance goal"};
  }
  return {};
}

Verdict TrialJudge::failed(const RobotIO& robot, const std::exception& e) {
  if (!dynamic_cast<const model::Diverged*>(&e)) throw;
  r_.time_s = robot.time();
  return {"diverged", e.what()};
}

TrialResult TrialJudge::result(const LoopEnd& end) const {
  TrialResult r = r_;
  r.outcome = end.verdict.outcome;
  r.reason = end.verdict.reason;
  if (site_.has_obstacle)
    r.at_obstacle = climbed_ ? "climbed" : r.outcome == "reflex" ? "reflex" : reached_ ? "stuck" : "not-reached";
  return r;
}

}  // namespace amos::sim
