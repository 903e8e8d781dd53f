#include "control/ElevatorReflex.h"

#include "control/MotorMapping.h"

namespace amos::control {

void applyElevatorReflex(const ElevatorInputs& in, std::array<double, kMotors>& cmd) {
  for (int m = 0; m < kMotors - 1; ++m) {
    const int leg = motorLeg(m);
    const JointKind kind = motorKind(m);
    const bool trigger = (kind == JointKind::CTr && in.error_neg[leg] > 6.5) ||
                         in.ir[leg] > 0.9 ||
                         (kind == JointKind::TC && in.tc_error[leg] > 0.9) ||
                         in.fs[leg] == -1.0;
    if (!trigger || !(in.delta_tc[leg] > 0.0)) continue;
    if (kind == JointKind::TC) {
      if (in.angle[m] > 0.4) cmd[m] -= elevatorAmplitude(m);
    } else {
      cmd[m] = elevatorAmplitude(m);
    }
  }
}

std::array<double, kLegs> tcErrorFlags(const std::array<double, kMotors>& cmd,
                                       const std::array<double, kLegs>& fs) {
  std::array<double, kLegs> e{};
  for (int leg = 0; leg < kLegs; ++leg)
    e[leg] = cmd[motorIndex(JointKind::CTr, leg)] > 0.8 && fs[leg] < -0.99 ? 1.0 : 0.0;
  return e;
}

}  // namespace amos::control
