#include "control/MotorMapping.h"

#include "robot/RobotIO.h"

namespace amos::control {

namespace {
double tcGain(int motor) { return legPair(motorLeg(motor)) == 1 ? 60.0 : 70.0; }
}  // namespace

double commandToDegrees(int motor, double cmd) {
  switch (motorKind(motor)) {
    case JointKind::TC: return tcGain(motor) * cmd;
    case JointKind::CTr: return 75.0 * cmd;
    case JointKind::FTi: return 55.0 * cmd - 75.0;
    case JointKind::BJ: return 45.0 * cmd;
  }
  return 0.0;
}

double degreesToCommand(int motor, double deg) {
  switch (motorKind(motor)) {
    case JointKind::TC: return deg / tcGain(motor);
    case JointKind::CTr: return deg / 75.0;
    case JointKind::FTi: return (deg + 75.0) / 55.0;
    case JointKind::BJ: return deg / 45.0;
  }
  return 0.0;
}

// Linear map of v from [inLo, inHi] onto [outLo, outHi]; the operation order is the
// original's, so the final commands reproduce the reference vectors exactly.
static double window(double v, double inLo, double inHi, double outLo, double outHi) {
  return ((v - inLo) / (inHi - inLo)) * (outHi - outLo) + outLo;
}

double walkingWindow(int motor, double pre, double search) {
  const int pair = legPair(motorLeg(motor));
  switch (motorKind(motor)) {
    case JointKind::TC: {
      static const double lo[3] = {0.0, -30.0, -60.0}, hi[3] = {50.0, 20.0, -10.0};
      const double k = pair == 1 ? 0.0167 : 0.0143;  // command units per degree
      return window(pre, -0.91, 0.91, k * lo[pair], k * hi[pair]);
    }
    case JointKind::CTr: {
      // The hind legs' offset is scaled down (115/150 instead of 115/110).
      const double offset = pair == 2 ? search * (115.0 / (110.0 + 40)) : search * (115.0 / 110.0);
      return window(pre, -1.0, 0.96, 0.0133 * (45.0 - offset), 0.0133 * (75.0 - offset));
    }
    case JointKind::FTi: {
      const double offset = search * (110.0 / 110.0);
      return window(pre, -1.0, 1.0, 0.0182 * (-130.0 + offset) + 1.3636,
                    0.0182 * (-120.0 + offset) + 1.3636);
    }
    case JointKind::BJ: return pre;
  }
  return pre;
}

double elevatorAmplitude(int motor) {
  switch (motorKind(motor)) {
    case JointKind::TC: return 0.8;
    case JointKind::CTr: return 1.0;
    case JointKind::FTi: return 0.7;
    case JointKind::BJ: return 0.0;
  }
  return 0.0;
}

}  // namespace amos::control
