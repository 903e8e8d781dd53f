// Position servos on the 19 joints, modelled on a hobby servo: the board's position loop
// sets a PWM duty d = clamp(gain * (target - angle), -1, 1), and the DC motor behind the
// gearbox delivers the joint torque of its torque-speed line
//     tau = tau_stall * (d - omega / omega_0)
// (tau_stall at full duty and standstill, zero torque at the no-load speed omega_0; the
// -omega/omega_0 term is the back-EMF, which also damps the joint). Targets are discrete
// state, set once per control period. Joint stops are separate (MobilityLinearStop).
#pragma once

#include <Simbody.h>

#include <array>

#include "robot/RobotIO.h"

namespace amos::model {

struct ServoJoint {
  SimTK::MobilizedBodyIndex body;  // the pin's outboard body
  double stall_torque, no_load_speed, gain;
  double lo, hi;                   // joint range [rad]
};

struct ServoOutput {
  std::array<double, kMotors> torque{}, omega{}, duty{}, angle{};
};

class ServoForce : public SimTK::Force::Custom::Implementation {
 public:
  ServoForce(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::GeneralForceSubsystem& forces,
             std::array<ServoJoint, kMotors> joints);

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
  void realizeTopology(SimTK::State& s) const override;

  // Target angles [rad], clamped to the joint ranges.
  void setTargets(SimTK::State& s, const std::array<double, kMotors>& targets) const;
  std::array<double, kMotors> targets(const SimTK::State& s) const;
  // Angle, speed, duty and torque of every servo in state s (Velocity stage).
  ServoOutput evaluate(const SimTK::State& s) const;
  const std::array<ServoJoint, kMotors>& joints() const { return joints_; }

 private:
  const SimTK::SimbodyMatterSubsystem& matter_;
  const SimTK::GeneralForceSubsystem& forces_;
  std::array<ServoJoint, kMotors> joints_;
  mutable SimTK::DiscreteVariableIndex targetIndex_;
};

}  // namespace amos::model
