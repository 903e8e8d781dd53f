// Compliant contact of the robot's spheres (feet, shins, knees, trunk) with the terrain.
//
// Simbody 3.7 has no sphere-box tracker, and its general contact subsystem costs far
// more per step than this robot needs, so contact is one Force::Custom:
//  - normal: linear spring-damper on the penetration depth, never pulling;
//  - friction: an elasto-plastic bristle per (sphere, surface) pair. The bristle
//    stretches with the contact point's tangential slip and holds up to friction x
//    normal force, then slides. Unlike regularised (velocity-only) friction it has true
//    stiction, so a robot standing on a slope or resting on an edge does not creep.
// The bristles are auto-update discrete state: calcForce writes their next value, the
// stepper commits it after each step (State::autoUpdateDiscreteVariables()).
#pragma once

#include <Simbody.h>

#include <vector>

#include "model/Terrain.h"

namespace amos::model {

enum class SphereKind { Foot, Shin, Knee, Trunk };

struct ContactSphere {
  SimTK::MobilizedBodyIndex body;
  SimTK::Vec3 station;  // centre in the body frame
  double radius;
  SphereKind kind;
  int leg;              // -1 for trunk spheres
};

struct ContactParams {
  double stiffness, dissipation, friction, tangential_stiffness, tangential_damping;
};

// What one step of contact leaves behind: bristle stretch of each active pair and the
// normal force on every sphere (foot sensors read it).
struct ContactState {
  struct Pair {
    int sphere, surface;
    SimTK::Vec3 stretch;
    double normal_force;  // [N]
  };
  std::vector<Pair> pairs;
  std::vector<double> normal_force;  // per sphere [N]
};

// One active contact's normal spring-damper, linearised for an implicit step: the force
// k depth - c vn along `normal` at `station` of `body`, with vn the point's normal speed.
struct ContactNormalRow {
  SimTK::MobilizedBodyIndex body;
  SimTK::Vec3 station;  // contact point, body frame
  SimTK::Vec3 normal;   // out of the surface, ground frame
  double vn;            // normal speed [m/s] (positive: separating)
};

class ContactForce : public SimTK::Force::Custom::Implementation {
 public:
  ContactForce(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::GeneralForceSubsystem& forces,
               std::vector<ContactSphere> spheres, const Terrain& terrain, ContactParams params, double step);

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
  void realizeTopology(SimTK::State& s) const override;

  // Contact state committed at the end of the last step.
  const ContactState& committed(const SimTK::State& s) const;
  const std::vector<ContactSphere>& spheres() const { return spheres_; }
  // The pushing contacts of the last calcForce (for the stepper's implicit normal terms).
  const std::vector<ContactNormalRow>& normalRows() const { return rows_; }
  const ContactParams& params() const { return p_; }

 private:
  const SimTK::SimbodyMatterSubsystem& matter_;
  const SimTK::GeneralForceSubsystem& forces_;
  std::vector<ContactSphere> spheres_;
  const Terrain& terrain_;
  ContactParams p_;
  double h_;  // the fixed integration step, for the bristle update
  mutable SimTK::DiscreteVariableIndex stateIndex_;
  mutable std::vector<const SimTK::MobilizedBody*> bodies_;  // of each sphere
  mutable std::vector<ContactNormalRow> rows_;
  // Runs of at most 8 consecutive spheres of one body and a sphere bounding them (body
  // frame): a run whose bound touches no surface is skipped whole (exactly: the test is
  // conservative), which spares the trunk's ~80 spheres most of the time.
  struct Run {
    int begin, end;
    SimTK::Vec3 centre;
    double radius;
  };
  std::vector<Run> runs_;
};

}  // namespace amos::model
