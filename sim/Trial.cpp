#include "sim/Trial.h"

#include <optional>

#include "sim/TimeSeries.h"

namespace amos::sim {

TrialSite siteOf(const model::SimRobot& robot) {
  TrialSite site;
  // The rear segment's reference point is the trunk's middle at the normal BJ angle.
  site.half_trunk_m = robot.description().trunk.length / 2;
  site.has_obstacle = robot.terrain().spec != "none" && !robot.terrain().spec.empty();
  site.face_x_m = robot.terrain().faceX;
  return site;
}

TrialResult runTrial(model::SimRobot& robot, TrialController& controller, const TrialSpec& spec) {
  std::vector<TrialObserver*> observers = spec.observers;
  std::optional<TimeSeries> series;
  if (!spec.timeseries_path.empty()) {
    series.emplace(spec.timeseries_path, robot, controller,
                   std::vector<const TrialObserver*>(spec.observers.begin(), spec.observers.end()));
    observers.push_back(&*series);
  }
  TrialJudge judge(spec, siteOf(robot), controller);
  const LoopEnd end = runLoop(robot, &controller, observers, judge);
  return judge.result(end);
}

nlohmann::json trialResultJson(const TrialResult& r) {
  return {{"outcome", r.outcome},
          {"reason", r.reason},
          {"at_obstacle", r.at_obstacle},
          {"time_s", r.time_s},
          {"distance_m", r.distance_m},
          {"lateral_m", r.lateral_m},
          {"speed_m_s", r.time_s > 0 ? r.distance_m / r.time_s : 0.0},
          {"max_pitch_deg", r.max_pitch_deg},
          {"max_roll_deg", r.max_roll_deg},
          {"control_steps", r.steps}};
}

}  // namespace amos::sim
