#include "model/Servo.h"

#include <algorithm>

using namespace SimTK;

namespace amos::model {

ServoForce::ServoForce(const SimbodyMatterSubsystem& matter, const GeneralForceSubsystem& forces,
                       std::array<ServoJoint, kMotors> joints)
    : matter_(matter), forces_(forces), joints_(joints) {}

void ServoForce::realizeTopology(State& s) const {
  targetIndex_ = s.allocateDiscreteVariable(forces_.getMySubsystemIndex(), Stage::Dynamics,
                                            new Value<Vec<kMotors>>(Vec<kMotors>(0)));
}

void ServoForce::setTargets(State& s, const std::array<double, kMotors>& targets) const {
  Vec<kMotors>& t = Value<Vec<kMotors>>::updDowncast(s.updDiscreteVariable(forces_.getMySubsystemIndex(), targetIndex_));
  for (int i = 0; i < kMotors; ++i) t[i] = std::clamp(targets[i], joints_[i].lo, joints_[i].hi);
}

std::array<double, kMotors> ServoForce::targets(const State& s) const {
  const Vec<kMotors>& t = Value<Vec<kMotors>>::downcast(s.getDiscreteVariable(forces_.getMySubsystemIndex(), targetIndex_));
  std::array<double, kMotors> out;
  for (int i = 0; i < kMotors; ++i) out[i] = t[i];
  return out;
}

ServoOutput ServoForce::evaluate(const State& s) const {
  const Vec<kMotors>& t = Value<Vec<kMotors>>::downcast(s.getDiscreteVariable(forces_.getMySubsystemIndex(), targetIndex_));
  ServoOutput out;
  for (int i = 0; i < kMotors; ++i) {
    const ServoJoint& j = joints_[i];
    const MobilizedBody& b = matter_.getMobilizedBody(j.body);
    const double q = b.getOneQ(s, 0), w = b.getOneU(s, 0);
    const double d = std::clamp(j.gain * (t[i] - q), -1.0, 1.0);
    out.angle[i] = q;
    out.omega[i] = w;
    out.duty[i] = d;
    out.torque[i] = j.stall_torque * (d - w / j.no_load_speed);
  }
  return out;
}

void ServoForce::calcForce(const State& s, Vector_<SpatialVec>&, Vector_<Vec3>&, Vector& mobilityForces) const {
  const ServoOutput out = evaluate(s);
  for (int i = 0; i < kMotors; ++i)
    matter_.getMobilizedBody(joints_[i].body).applyOneMobilityForce(s, 0, out.torque[i], mobilityForces);
}

}  // namespace amos::model
