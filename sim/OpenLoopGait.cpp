#include "sim/OpenLoopGait.h"

#include <algorithm>
#include <cmath>

namespace amos::sim {

MotorFrame OpenLoopGait::step(double t) const {
  MotorFrame m;
  m.cmd = p_.neutral;
  for (int leg = 0; leg < kLegs; ++leg) {
    const bool tripodA = leg == R0 || leg == L1 || leg == R2;
    const double phase = 2 * M_PI * t / p_.period_s + (tripodA ? 0.0 : M_PI);
    const int tc = motorIndex(JointKind::TC, leg), ctr = motorIndex(JointKind::CTr, leg);
    m.cmd[tc] = std::clamp(p_.neutral[tc] + p_.tc_amplitude * std::sin(phase), -1.0, 1.0);
    m.cmd[ctr] = std::clamp(p_.neutral[ctr] + p_.lift_amplitude * std::max(0.0, std::cos(phase)), -1.0, 1.0);
  }
  return m;
}

}  // namespace amos::sim
