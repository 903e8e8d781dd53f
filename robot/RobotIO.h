// The robot interface: what one control step reads and writes.
//
// model::SimRobot (Simbody) and bridge::SerialRobot (the real AMOS II) implement
// RobotIO; control::Controller consumes SensorFrame and produces MotorFrame.
// Plain C++ only: nothing here knows about Simbody, Eigen or termios.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <string>

namespace amos {

// Legs in the study's order: R0 R1 R2 L0 L1 L2 (0 front, 1 middle, 2 hind).
constexpr int kLegs = 6;
enum Leg : int { R0 = 0, R1, R2, L0, L1, L2 };
inline const char* legName(int leg) {
  static const char* names[kLegs] = {"R0", "R1", "R2", "L0", "L1", "L2"};
  return names[leg];
}
inline bool isLeftLeg(int leg) { return leg >= L0; }
inline int legPair(int leg) { return leg % 3; }  // 0 front, 1 middle, 2 hind

// The 19 motors in the study's order (the reference vectors use it too):
// TR0 TR1 TR2 TL0 TL1 TL2 CR0 CR1 CR2 CL0 CL1 CL2 FR0 FR1 FR2 FL0 FL1 FL2 BJ.
constexpr int kMotors = 19;
enum class JointKind : int { TC = 0, CTr = 1, FTi = 2, BJ = 3 };
inline int motorIndex(JointKind kind, int leg) {  // leg ignored for BJ
  return kind == JointKind::BJ ? 18 : static_cast<int>(kind) * 6 + leg;
}
inline JointKind motorKind(int motor) {
  return motor == 18 ? JointKind::BJ : static_cast<JointKind>(motor / 6);
}
inline int motorLeg(int motor) { return motor == 18 ? -1 : motor % 6; }
inline std::string motorName(int motor) {
  if (motor == 18) return "BJ";
  static const char kind[3] = {'T', 'C', 'F'};
  const int leg = motor % 6;
  return std::string(1, kind[motor / 6]) + (isLeftLeg(leg) ? 'L' : 'R') +
         static_cast<char>('0' + legPair(leg));
}

// Motor commands in [-1, 1], mapped linearly onto each joint's range by the robot.
struct MotorFrame {
  std::array<double, kMotors> cmd{};
};

// One reading of every sensor the study's controller (and its logging) uses.
// Units: US, FC, IR normalised to [0, 1] as in the original (US: (range-d)/range,
// 0 = nothing within range, 1 = touching; FC: 1 = full ground contact; IR: 1 = obstacle
// at the tibia). Angles in radians. current_a is NaN where the robot has no sensor.
struct SensorFrame {
  double time_s = 0.0;
  std::array<double, 2> us{};            // [0] right, [1] left
  std::array<double, kLegs> fc{};        // foot contact, leg order
  std::array<double, kLegs> ir{};        // tibia infrared reflex sensors
  std::array<double, kMotors> joint{};   // joint angles [rad], motor order
  double roll = 0.0, pitch = 0.0;        // inclinometer of the rear (main) trunk [rad]
  double yaw = 0.0;                      // heading of the trunk [rad] (compass / sim)
  double current_a = std::nan("");       // total servo current [A]
};

// Where the trunk is: position of the rear segment's reference point [m] and its
// orientation as roll/pitch/yaw [rad]; x is the lane's forward axis, z up.
struct TrunkPose {
  double x = 0, y = 0, z = 0;
  double roll = 0, pitch = 0, yaw = 0;
};

// Per-joint servo quantities, means over the last control period (physics steps
// averaged), for energetics and logs.
struct ServoSample {
  std::array<double, kMotors> torque_nm{};   // joint torque delivered by the servo
  std::array<double, kMotors> omega_rad_s{}; // joint angular velocity
  std::array<double, kMotors> duty{};        // position loop's PWM duty in [-1, 1]
};

// One robot, simulated or real. advance() runs one control period with the last
// commanded targets; it throws std::runtime_error if the robot can no longer run.
class RobotIO {
 public:
  virtual ~RobotIO() = default;
  virtual SensorFrame sense() = 0;
  virtual void command(const MotorFrame& m) = 0;
  virtual void advance() = 0;
  virtual double time() const = 0;
  virtual double controlPeriod() const = 0;
  virtual TrunkPose trunkPose() const = 0;
  virtual ServoSample servoSample() const = 0;
};

}  // namespace amos
