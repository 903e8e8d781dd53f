// The controller's sensor input in the ORIGINAL's conventions (LpzRobots AMOS II sensor
// vector), and the conversion from the project's SensorFrame. The networks and their
// thresholds were tuned on these conventions, so they are kept unchanged.
#pragma once

#include <array>

#include "robot/RobotIO.h"

namespace amos::control {

struct OriginalSensors {
  std::array<double, kMotors> angle{};  // normalized joint angles, motor order (s0..s18)
  std::array<double, kLegs> fs{};       // foot contact, 1 = contact (s19..s24)
  std::array<double, 2> us{};           // ultrasonic right, left: (range-d)/range (s25, s26)
  std::array<double, kLegs> ir{};       // tibia IR, leg order (s31 s29 s27 s32 s30 s28)
  double by_ori = 0.0;                  // BY_ori (s119), drives the VRN steering inputs
};

// Original sensor index of each leg's IR sensor (R0_irs=31, R1=29, R2=27, L0=32, L1=30, L2=28).
constexpr std::array<int, kLegs> kIrSensorIndex{31, 29, 27, 32, 30, 28};

// From the original's raw sensor array (at least 120 entries, indices as in
// amosiisensormotordefinition.h).
OriginalSensors fromOriginalArray(const double* s);

// From a SensorFrame. Angles [rad] go through the inverse of the servo command mapping
// (degreesToCommand), so a joint at its commanded target reads its command. BY_ori is the
// x component of the body's lateral axis (rotation matrix element R(0,1)), which for a
// heading yaw is -sin(yaw); heading_ref lets obstacle avoidance re-aim the heading hold.
OriginalSensors fromSensorFrame(const SensorFrame& f, double heading_ref = 0.0);

}  // namespace amos::control
