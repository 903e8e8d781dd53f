#include "sim/TrialProgress.h"

#include <iomanip>
#include <iostream>
#include <sstream>

namespace amos::sim {

TrialProgress::TrialProgress(std::string label, double time_limit_s)
    : label_(std::move(label)), limit_(time_limit_s), beat_(std::cerr) {}

void TrialProgress::start(const RobotIO& robot) { start_x_ = robot.trunkPose().x; }

void TrialProgress::afterPeriod(const RobotIO& robot, const SensorFrame&, const MotorFrame&) {
  if (!beat_.due()) return;
  const double t = robot.time();
  std::ostringstream line;
  line << std::fixed << std::setprecision(1) << label_ << ": " << t << " s simulated of " << limit_ << " ("
       << 100.0 * t / limit_ << " %), advanced " << std::setprecision(3) << robot.trunkPose().x - start_x_ << " m, "
       << beat_.timing(t, limit_);
  beat_.show(line.str());
}

}  // namespace amos::sim
