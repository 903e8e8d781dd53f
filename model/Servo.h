// Position servos on the 19 joints, modelled on a hobby servo: the board's position loop
// sets a PWM duty d = clamp(gain * (target - angle), -1, 1), and the DC motor behind the
// gearbox delivers the joint torque of its torque-speed line
//     tau = tau_stall * (d - omega / omega_0)
// (tau_stall at full duty and standstill, zero torque at the no-load speed omega_0; the
// -omega/omega_0 term is the back-EMF, which also damps the joint). Targets are discrete
// state, set once per control period.
//
// The joint's mechanical stops belong to the same element: outside [lo, hi] a one-sided
// spring-damper k x (1 +- d qdot) pushes back (Simbody's MobilityLinearStop law), so one
// force element holds everything that acts on a joint and SimRobot's stepper can add it
// in one call at Velocity stage.
#pragma once

#include <Simbody.h>

#include <array>

#include "robot/RobotIO.h"

namespace amos::model {

struct ServoJoint {
  SimTK::MobilizedBodyIndex body;  // the pin's outboard body
  double stall_torque, no_load_speed, gain;
  double lo, hi;                   // joint range [rad]
  double stop_stiffness = 0, stop_dissipation = 0;  // the mechanical stops at lo and hi
};

struct ServoOutput {
  std::array<double, kMotors> torque{}, omega{}, duty{}, angle{};
};

// The mean of two outputs, field by field: a step's midpoint value to second order.
ServoOutput midpoint(const ServoOutput& a, const ServoOutput& b);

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
  // Angle, speed, duty and torque of every servo in state s (needs only q and u).
  ServoOutput evaluate(const SimTK::State& s) const;
  // Adds the servo torques of `o` (evaluated in s) and the stop forces to mobilityForces.
  void addForces(const SimTK::State& s, const ServoOutput& o, SimTK::Vector& mobilityForces) const;
  // Index of joint i's coordinate in State::getQ() and of its speed in getU().
  int qIndex(const SimTK::State& s, int i) const { return indices(s).q[i]; }
  int uIndex(const SimTK::State& s, int i) const { return indices(s).u[i]; }
  const std::array<ServoJoint, kMotors>& joints() const { return joints_; }

 private:
  struct Indices {
    bool resolved = false;
    std::array<int, kMotors> q{}, u{};
  };
  const Indices& indices(const SimTK::State& s) const;

  const SimTK::SimbodyMatterSubsystem& matter_;
  const SimTK::GeneralForceSubsystem& forces_;
  std::array<ServoJoint, kMotors> joints_;
  mutable SimTK::DiscreteVariableIndex targetIndex_;
  // Fixed by the topology: resolved once (Model stage) so the hot path reads q and u
  // by index instead of through the MobilizedBody handles.
  mutable Indices indices_;
};

}  // namespace amos::model
