// NLC module 6: delay lines that derive all legs from the hind legs' motor neurons.
// Ipsilateral legs are tau steps apart (hind -> middle -> front), the left side lags the
// right by tau_l steps; CTr lags one extra step per leg. Post-processing: while the
// delayed CTr signal is falling the command is -1 (leg kept down in stance); FR1/FL1
// come from a separate, scaled FR1 line; front/hind FTi are scaled by 1.5 and by the
// steering input of their side.
// The delays are counted in steps (the original's 16 and 48; the paper's 0.8 s and 2.4 s
// at 20 Hz): the CPG period is counted in steps as well, so the legs' phase relations
// stay the same at every control rate.
#pragma once

#include <array>

#include "control/DelayLine.h"
#include "robot/RobotIO.h"

namespace amos::control {

struct MotorDelays {
  int tau = 16, tau_l = 48;
  DelayLine tr, tl, ctr, fti, ftim;
  std::array<double, kLegs> ctr_prev{};  // delayed CTr signal of the previous step
  std::array<double, kLegs> ctr_now{};

  explicit MotorDelays(int tau = 16, int tau_l = 48);
  // Delay (steps) behind the hind-leg neuron of each joint kind, per leg.
  int tcDelay(int leg) const;
  int ctrDelay(int leg) const;
  int ftiDelay(int leg) const { return tcDelay(leg); }

  // mn: the pre-motor neuron outputs of this step. steerLeft/Right: the current VRN steer
  // inputs. Writes the 18 leg entries of pre (TC, CTr, FTi) and returns via deltaTc the
  // change of each TC signal (swing phase when > 0).
  void step(const std::array<double, kMotors>& mn, double steerLeft, double steerRight,
            std::array<double, kMotors>& pre, std::array<double, kLegs>& deltaTc);
};

}  // namespace amos::control
