// Sensor preprocessing (control.md section 1; the US chain lives in IcoLearning).
#pragma once

#include <array>

#include "robot/RobotIO.h"

namespace amos::control {

// Foot contact: one self-recurrent tanh neuron per foot (input weight 5, self weight 2)
// on the binarised signal m = +1 (no contact: 1-2*fc > 0.9) or -1 (contact). Output is
// ~ -1 in stance and ~ +1 in swing, with hysteresis.
struct FootPrepro {
  std::array<double, kLegs> out{};
  void step(const std::array<double, kLegs>& fc);
};

// Leg IR: binary at 0.4, leaky accumulator o = x + 0.5*o_prev, output 1 while o > 0.05
// (prolongs a detection by four steps).
struct IrPrepro {
  std::array<double, kLegs> acc{};
  std::array<double, kLegs> out{};
  void step(const std::array<double, kLegs>& ir);
};

}  // namespace amos::control
