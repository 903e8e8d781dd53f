// A fixed open-loop tripod gait made of sinusoids: the stand-in controller used to
// test the model's walking before (and independently of) the neural controller.
// Tripod A = R0, L1, R2 and tripod B = L0, R1, L2 swing in antiphase; a leg swings
// forward (TC rising) with its femur lifted, and pushes back in stance.
#pragma once

#include <array>

#include "robot/RobotIO.h"
#include "sim/Loop.h"

namespace amos::sim {

struct OpenLoopGaitParams {
  double period_s = 1.5;
  double tc_amplitude = 0.25;    // command units
  double lift_amplitude = 0.25;  // CTr command added during swing
  std::array<double, kMotors> neutral{};
};

class OpenLoopGait {
 public:
  explicit OpenLoopGait(const OpenLoopGaitParams& p) : p_(p) {}
  MotorFrame step(double t) const;

 private:
  OpenLoopGaitParams p_;
};

// The gait as the loop's controller (amos trial --controller open-loop, amos bench).
class OpenLoopController : public TrialController {
 public:
  explicit OpenLoopController(const OpenLoopGaitParams& p) : gait_(p) {}
  MotorFrame step(const SensorFrame& s) override { return gait_.step(s.time_s); }

 private:
  OpenLoopGait gait_;
};

}  // namespace amos::sim
