#include "model/Servo.h"

#include <algorithm>
#include <cmath>

using namespace SimTK;

namespace amos::model {

ServoForce::ServoForce(const SimbodyMatterSubsystem& matter, const GeneralForceSubsystem& forces,
                       std::array<ServoJoint, kMotors> joints)
    : matter_(matter), forces_(forces), joints_(joints) {}

void ServoForce::realizeTopology(State& s) const {
  targetIndex_ = s.allocateDiscreteVariable(forces_.getMySubsystemIndex(), Stage::Dynamics,
                                            new Value<Vec<kMotors>>(Vec<kMotors>(0)));
  indices_ = Indices{};
}

const ServoForce::Indices& ServoForce::indices(const State& s) const {
  if (!indices_.resolved) {
    for (int i = 0; i < kMotors; ++i) {
      const MobilizedBody& b = matter_.getMobilizedBody(joints_[i].body);
      indices_.q[i] = b.getFirstQIndex(s);
      indices_.u[i] = b.getFirstUIndex(s);
    }
    indices_.resolved = true;
  }
  return indices_;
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
  const Indices& ix = indices(s);
  const Vector& qs = s.getQ();
  const Vector& us = s.getU();
  ServoOutput out;
  for (int i = 0; i < kMotors; ++i) {
    const ServoJoint& j = joints_[i];
    const double q = qs[ix.q[i]], w = us[ix.u[i]];
    const double d = std::clamp(j.gain * (t[i] - q), -1.0, 1.0);
    out.angle[i] = q;
    out.omega[i] = w;
    out.duty[i] = d;
    out.torque[i] = j.stall_torque * (d - w / j.no_load_speed);
  }
  return out;
}

ServoOutput midpoint(const ServoOutput& a, const ServoOutput& b) {
  ServoOutput m;
  for (int i = 0; i < kMotors; ++i) {
    m.torque[i] = 0.5 * (a.torque[i] + b.torque[i]);
    m.omega[i] = 0.5 * (a.omega[i] + b.omega[i]);
    m.duty[i] = 0.5 * (a.duty[i] + b.duty[i]);
    m.angle[i] = 0.5 * (a.angle[i] + b.angle[i]);
  }
  return m;
}

void ServoForce::addForces(const State& s, const ServoOutput& o, Vector& mobilityForces) const {
  const Indices& ix = indices(s);
  for (int i = 0; i < kMotors; ++i) {
    const ServoJoint& j = joints_[i];
    double f = o.torque[i];
    const double q = o.angle[i], w = o.omega[i];  // a pin: qdot = u
    if (q > j.hi) f += std::min(0.0, -j.stop_stiffness * (q - j.hi) * (1 + j.stop_dissipation * w));
    else if (q < j.lo) f += std::max(0.0, -j.stop_stiffness * (q - j.lo) * (1 - j.stop_dissipation * w));
    mobilityForces[ix.u[i]] += f;
  }
}

void ServoForce::calcForce(const State& s, Vector_<SpatialVec>&, Vector_<Vec3>&, Vector& mobilityForces) const {
  addForces(s, evaluate(s), mobilityForces);
}

}  // namespace amos::model
