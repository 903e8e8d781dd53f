// NLC module 5: pre-motor neurons (19 tanh neurons, motor order; BJ unconnected).
// TC <- -2.5*VRN of its side; CTr <- +-5*PSN11, bias -0.5; FTi <- PSN10/PSN11 with
// +-2.2 or +-5, bias -0.5. Only the hind-leg (and FR1) neurons feed the delay lines;
// the others are kept for inspection, as in the original.
#pragma once

#include "control/Network.h"
#include "robot/RobotIO.h"

namespace amos::control {

struct MotorNeurons {
  Network<kMotors> net;
  MotorNeurons();
  void step(double vrnLeft, double vrnRight, double psn10, double psn11);  // previous step
  double out(int motor) const { return net.out(motor); }
};

}  // namespace amos::control
