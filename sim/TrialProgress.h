// A trial observer that prints progress lines (sim/Heartbeat.h) while a trial runs: the
// simulated time against the time limit, the advance so far, wall time and ETA.
#pragma once

#include <string>

#include "sim/Heartbeat.h"
#include "sim/Loop.h"

namespace amos::sim {

class TrialProgress : public TrialObserver {
 public:
  TrialProgress(std::string label, double time_limit_s);  // label: "trial", "trial 3/30", ...
  void start(const RobotIO& robot) override;
  void afterPeriod(const RobotIO& robot, const SensorFrame&, const MotorFrame&) override;
  void close() { beat_.close(); }

 private:
  std::string label_;
  double limit_;
  double start_x_ = 0;
  Heartbeat beat_;
};

}  // namespace amos::sim
