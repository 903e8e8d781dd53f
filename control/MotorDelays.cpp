#include "control/MotorDelays.h"

namespace amos::control {

MotorDelays::MotorDelays(int tau_, int tau_l_)
    : tau(tau_), tau_l(tau_l_),
      // Buffer sizes of the original; each exceeds the longest read.
      tr(2 * tau_ + 1), tl(tau_l_ + 2 * tau_ + 1), ctr(tau_l_ + 2 * tau_ + 3),
      fti(tau_l_ + 2 * tau_ + 1), ftim(tau_l_ + 2 * tau_ + 1) {}

int MotorDelays::tcDelay(int leg) const {
  return (2 - legPair(leg)) * tau + (isLeftLeg(leg) ? tau_l : 0);
}
int MotorDelays::ctrDelay(int leg) const { return tcDelay(leg) + (2 - legPair(leg)); }

void MotorDelays::step(const std::array<double, kMotors>& mn, double steerLeft,
                       double steerRight, std::array<double, kMotors>& pre,
                       std::array<double, kLegs>& deltaTc) {
  tr.write(mn[motorIndex(JointKind::TC, R2)]);
  tl.write(mn[motorIndex(JointKind::TC, L2)]);
  ctr.write(mn[motorIndex(JointKind::CTr, R2)]);
  ftim.write(mn[motorIndex(JointKind::FTi, R1)]);
  fti.write(mn[motorIndex(JointKind::FTi, R2)]);

  for (int leg = 0; leg < kLegs; ++leg) {
    const int tc = motorIndex(JointKind::TC, leg);
    const double v = (isLeftLeg(leg) ? tl : tr).read(tcDelay(leg));
    deltaTc[leg] = v - pre[tc];
    pre[tc] = v;

    ctr_prev[leg] = ctr_now[leg];
    ctr_now[leg] = ctr.read(ctrDelay(leg));
    pre[motorIndex(JointKind::CTr, leg)] = ctr_prev[leg] > ctr_now[leg] ? -1 : ctr_now[leg];

    pre[motorIndex(JointKind::FTi, leg)] = fti.read(ftiDelay(leg));
  }
  pre[motorIndex(JointKind::FTi, R1)] = -1.2 * ftim.read(tau - 1);
  pre[motorIndex(JointKind::FTi, L1)] = -1.2 * ftim.read(tau + tau_l - 1);
  pre[motorIndex(JointKind::FTi, R0)] *= -1.5 * -steerRight;
  pre[motorIndex(JointKind::FTi, L0)] *= -1.5 * -steerLeft;
  pre[motorIndex(JointKind::FTi, R2)] *= 1.5 * -steerRight;
  pre[motorIndex(JointKind::FTi, L2)] *= 1.5 * -steerLeft;

  tr.advance();
  tl.advance();
  ctr.advance();
  fti.advance();
  ftim.advance();
}

}  // namespace amos::control
