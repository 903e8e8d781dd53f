#include "sim/Loop.h"

#include <cmath>

namespace amos::sim {

LoopEnd runLoop(RobotIO& robot, TrialController* controller, const std::vector<TrialObserver*>& observers,
                Judge& judge, const LoopOptions& options) {
  LoopEnd end;
  judge.start(robot);
  for (TrialObserver* o : observers) o->start(robot);
  try {
    while (true) {
      if (options.stop && options.stop->load()) {
        end.verdict = {kStoppedOutcome, "stop requested"};
        break;
      }
      if ((end.verdict = judge.before(robot))) break;
      SensorFrame s{};
      if (options.sense) s = robot.sense();
      if ((end.verdict = judge.sensed(robot, s))) break;
      MotorFrame m{};
      if (controller) {
        m = controller->step(s);
        robot.command(m);
      }
      robot.advance();
      for (TrialObserver* o : observers) o->afterPeriod(robot, s, m);
      ++end.periods;
      if ((end.verdict = judge.judge(robot, s, m))) break;
    }
  } catch (const std::exception& e) {
    end.verdict = judge.failed(robot, e);
  }
  for (TrialObserver* o : observers) o->finish(end);
  return end;
}

std::string firstNonFiniteSensor(const SensorFrame& s) {
  auto bad = [](double v) { return !std::isfinite(v); };
  for (int i = 0; i < 2; ++i)
    if (bad(s.us[i])) return i == 0 ? "us_right" : "us_left";
  for (int l = 0; l < kLegs; ++l)
    if (bad(s.fc[l])) return std::string("fc_") + legName(l);
  for (int l = 0; l < kLegs; ++l)
    if (bad(s.ir[l])) return std::string("ir_") + legName(l);
  for (int m = 0; m < kMotors; ++m)
    if (bad(s.joint[m])) return "joint_" + motorName(m);
  if (bad(s.roll)) return "roll";
  if (bad(s.pitch)) return "pitch";
  if (bad(s.yaw)) return "yaw";
  return "";
}

}  // namespace amos::sim
