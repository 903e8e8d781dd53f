#include "control/Sensors.h"

#include <cmath>

#include "control/MotorMapping.h"

namespace amos::control {

OriginalSensors fromOriginalArray(const double* s) {
  OriginalSensors o;
  for (int m = 0; m < kMotors; ++m) o.angle[m] = s[m];
  for (int l = 0; l < kLegs; ++l) o.fs[l] = s[19 + l];
  o.us = {s[25], s[26]};
  for (int l = 0; l < kLegs; ++l) o.ir[l] = s[kIrSensorIndex[l]];
  o.by_ori = s[119];
  return o;
}

OriginalSensors fromSensorFrame(const SensorFrame& f, double heading_ref) {
  OriginalSensors o;
  constexpr double kDeg = 180.0 / M_PI;
  for (int m = 0; m < kMotors; ++m) o.angle[m] = degreesToCommand(m, f.joint[m] * kDeg);
  o.fs = f.fc;
  o.us = f.us;
  o.ir = f.ir;
  o.by_ori = -std::sin(std::remainder(f.yaw - heading_ref, 2.0 * M_PI));
  return o;
}

}  // namespace amos::control
