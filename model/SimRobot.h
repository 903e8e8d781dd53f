// AMOS II simulated on Simbody, behind the robot interface.
//
// The System (bodies, joints, servos, contact, terrain) is built once from a
// Description and an obstacle spec and never changes; everything that evolves lives in
// the SimTK::State (joint coordinates and speeds, servo targets, contact bristles), so a
// trial is reset by restoring the initial State and checkpointed by copying it.
//
// Integration: fixed-step semi-implicit (symplectic) Euler, h = control period / n with
// n the smallest count that keeps h <= simulation.max_step_s, one force evaluation per
// step. A step realizes the State only to Velocity: the force elements are summed by
// hand and M udot comes from one inverse-dynamics pass, instead of Simbody's Dynamics
// and Acceleration stages (articulated-body inertias and forward dynamics, whose udot the
// step below would only multiply by M again). Two servo terms are added to the mass matrix, which Simbody's multibody model has
// no place for: each motor's rotor inertia seen through its gear (N^2 J, larger than a
// tibia's own inertia) and, implicitly, the back-EMF damping (h * tau_stall/omega_0):
//     (M + A + h B) du = h M udot_simbody
// with M refactored once per control period (it changes by < 1 % in 37 ms). Without
// them the light femur/tibia modes make explicit steps above ~0.4 ms unstable.
// `amos bench --accuracy` checks the step against one of half the size.
#pragma once

#include <Simbody.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/ContactForce.h"
#include "model/Description.h"
#include "model/Diverged.h"
#include "model/ImplicitContactSolve.h"
#include "model/Servo.h"
#include "model/Terrain.h"
#include "robot/RobotIO.h"

namespace amos::model {

struct BodyPose {
  std::string name;
  double x, y, z;           // body frame origin in ground [m]
  double qw, qx, qy, qz;    // orientation quaternion
};

// The fixed physics step for a control period: period / n with n the smallest count that
// keeps it <= max_step_s (so a control period is a whole number of steps).
double physicsStep(double period_s, double max_step_s);

// The stepper's name and revision, as manifests and amos bench record it. Revision 1 (every
// result in results/study) took the back-EMF damping by backward Euler and gave the energy
// the servo output at each step's start; revision 2 takes the trapezoid rule and the step's
// midpoint (docs/model.md, Integration).
inline constexpr const char* kIntegrator =
    "semi-implicit Euler, fixed step, revision 2 (back-EMF by the trapezoid rule, energy at step midpoints)";

struct SimOptions {
  std::string obstacle = "none";
  std::uint64_t seed = 1;
  double max_step_s = 0;    // 0: the description's value
  double noise = -1;        // < 0: the description's value
  double control_period_s = 0;  // 0: the description's value
};

// Where a trial's CPU time goes, summed over the physics steps (and, for the sensors,
// over the control periods) since enableProfile(true); for amos bench.
struct StepProfile {
  long steps = 0, periods = 0;
  double kinematics_s = 0;  // Simbody: realize Position and Velocity
  double contact_s = 0;     // contact forces (ContactForce)
  double actuation_s = 0;   // servo outputs, torques and stops, gravity
  double dynamics_s = 0;    // inverse dynamics, mass-matrix factor and solve, state update
  double checks_s = 0;      // divergence checks
  double listener_s = 0;    // the step listener (energetics at the physics step)
  double sensors_s = 0;     // sense(): US beams, IR, foot contact, inclinometer
};

class SimRobot : public RobotIO {
 public:
  SimRobot(const Description& d, const SimOptions& opt);
  ~SimRobot() override;
  SimRobot(const SimRobot&) = delete;
  SimRobot& operator=(const SimRobot&) = delete;

  SensorFrame sense() override;
  void command(const MotorFrame& m) override;
  void advance() override;
  double time() const override { return state_.getTime(); }
  double controlPeriod() const override { return period_; }
  TrunkPose trunkPose() const override;
  ServoSample servoSample() const override { return sample_; }

  // Back to the state right after construction (robot standing at the start); the
  // sensor-noise generator restarts from the seed unless reseedNoise is false.
  void reset(bool reseedNoise = true);
  std::vector<BodyPose> bodyPoses() const;
  std::vector<std::string> bodyNames() const;
  const Terrain& terrain() const { return terrain_; }
  const Description& description() const { return desc_; }
  double stepSize() const { return h_; }
  // The contact Jacobian row the implicit step uses, dense (for its test against Simbody's
  // station Jacobian): n . d(velocity of station_b on body)/du at the current state.
  SimTK::Vector contactJacobianRow(SimTK::MobilizedBodyIndex body, const SimTK::Vec3& station_b,
                                   const SimTK::Vec3& normal) const;
  SimTK::Vector stationJacobianRowFromSimbody(SimTK::MobilizedBodyIndex body, const SimTK::Vec3& station_b,
                                              const SimTK::Vec3& normal) const;
  int substeps() const { return substeps_; }
  // Optional: called once per physics step inside advance(), after the step is taken,
  // with the step size and the servo output (angle, speed, duty, torque) at the step's
  // midpoint (the mean of its two ends, same targets), e.g. for energetics at the physics
  // step. Empty function: none.
  using StepListener = std::function<void(double h, const ServoOutput&)>;
  void setStepListener(StepListener f) { stepListener_ = std::move(f); }
  double weight() const;  // m g [N]
  // Largest joint excursion beyond its range [rad] in the current state (0 inside).
  double worstJointOvershoot() const;
  // Deepest overlap of any robot sphere with the terrain [m], and which kind it is.
  double deepestPenetration(SphereKind* kind = nullptr) const;
  // Every touching (sphere, surface) pair of the last step.
  struct Touch {
    SphereKind kind;
    int leg;        // -1 for the trunk
    int surface;    // 0 ground, 1.. obstacle boxes
    double force;   // normal force [N]
  };
  std::vector<Touch> touches() const;
  // Normal force on each foot [N].
  std::array<double, kLegs> footForces() const;
  // Current joint angles [rad] and the angle a command maps to.
  std::array<double, kMotors> jointAngles() const;
  const SimTK::State& state() const { return state_; }
  // M udot of the current state with servo output o, as the stepper computes it, and
  // as Simbody's own Dynamics and Acceleration stages give it (for tests).
  void calcGeneralizedForce(const ServoOutput& o, SimTK::Vector& f) const;
  SimTK::Vector referenceGeneralizedForce() const;
  const ServoForce& servo() const { return *servo_; }
  const ContactForce& contact() const { return *contact_; }
  void enableProfile(bool on) { profiling_ = on, profile_ = StepProfile{}; }
  const StepProfile& profile() const { return profile_; }

 private:
  void build();
  void placeAtStart();
  void step(const ServoOutput& o);
  SensorFrame senseNow();
  void refactorMassMatrix();
  void checkFinite() const;

  Description desc_;
  SimOptions opt_;
  Terrain terrain_;
  double period_, h_;
  int substeps_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  SimTK::Force::Gravity gravity_;
  SimTK::MobilizedBody rear_, front_;
  std::array<SimTK::MobilizedBody, kMotors> joint_;  // outboard body of each joint
  std::array<SimTK::MobilizedBody, kLegs> tibia_;
  std::vector<std::pair<std::string, SimTK::MobilizedBodyIndex>> named_;
  const ServoForce* servo_ = nullptr;
  const ContactForce* contact_ = nullptr;
  std::vector<int> footSphere_;  // sphere index of each leg's foot
  SimTK::State state_, initial_;
  std::mt19937_64 rng_;
  ServoSample sample_{};
  std::array<double, kMotors> armature_{};  // N^2 J + (h/2) tau_stall/omega_0 per joint (trapezoidal back-EMF)
  SimTK::FactorLU lu_;  // of M + A + h B, once per control period
  // Implicit contact normals (simulation.contact_normal): M + A + h B of this control
  // period, to which each step adds its pushing contacts' terms before a Cholesky solve.
  bool implicitContact_ = false;
  ImplicitContactSolve implicit_;
  // The mobilities above each body, for the contact Jacobian rows: a pin's u index, its
  // body and its axis in the body frame; the free joint is the chain's end.
  struct ChainPin {
    int u;
    const SimTK::MobilizedBody* body;
    SimTK::Vec3 axis_b, origin_b;  // the pin's axis and centre in its body's frame
  };
  std::vector<std::vector<ChainPin>> chain_;  // by MobilizedBodyIndex
  int freeU_ = 0;                              // first u of the free joint
  void addImplicitContact();
  // n . d(velocity of station on body)/du, as (u index, value) pairs; returns their count
  // (at most kMaxChain). Position stage must be realized.
  static constexpr int kMaxChain = 16;
  int contactRow(SimTK::MobilizedBodyIndex body, const SimTK::Vec3& station_b, const SimTK::Vec3& normal,
                 int* u, double* value) const;
  StepListener stepListener_;
  std::array<int, kMotors> qIndex_{};  // of each joint in State::getQ()
  int quatIndex_ = 0;                  // of the free joint's quaternion in getQ()
  struct BodyWeight {
    const SimTK::MobilizedBody* body;
    SimTK::Vec3 com;  // mass centre in the body frame
    double weight_n;  // m g
  };
  std::vector<BodyWeight> weights_;  // every body: gravity as the stepper applies it
  // Work vectors of the stepper, kept to avoid allocations per step.
  mutable SimTK::Vector_<SimTK::SpatialVec> bodyForces_;
  mutable SimTK::Vector_<SimTK::Vec3> particleForces_;
  mutable SimTK::Vector mobilityForces_;
  SimTK::Vector force_, du_, qdot_;
  bool profiling_ = false;
  mutable StepProfile profile_;
};

}  // namespace amos::model
