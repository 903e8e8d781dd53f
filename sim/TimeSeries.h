// A trial's time series (timeseries.csv): one row per period with the pose of every body of
// the simulated robot, the 19 commands, joint angles and torques, the sensors the controller
// read, then the controller's and the other observers' log columns. An observer that goes
// last (it reads the others' values of the period); the file is written as FILE.part and
// renamed when the loop ends by a verdict (records/AtomicFile.h); left as FILE.part after an error.
#pragma once

#include <string>
#include <vector>

#include "records/AtomicFile.h"
#include "model/SimRobot.h"
#include "sim/Loop.h"

namespace amos::sim {

class TimeSeries : public TrialObserver {
 public:
  // Opens path and writes the header: robot's bodies, controller's and others' log names.
  TimeSeries(const std::string& path, const model::SimRobot& robot, const TrialController& controller,
             std::vector<const TrialObserver*> others);
  void afterPeriod(const RobotIO& robot, const SensorFrame& s, const MotorFrame& m) override;
  void finish(const LoopEnd&) override { file_.commit(); }

 private:
  records::PartFile file_;
  const model::SimRobot& sim_;
  const TrialController& controller_;
  std::vector<const TrialObserver*> others_;
};

}  // namespace amos::sim
