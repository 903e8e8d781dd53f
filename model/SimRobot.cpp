#include "model/SimRobot.h"

#include <algorithm>
#include <cmath>
#include <chrono>
#include <sstream>

#include "model/Obstacles.h"
#include "common/Number.h"

using namespace SimTK;

namespace amos::model {
namespace {

// Adds the time since `t` to `into` and restarts `t` (only while profiling).
void lap(bool on, std::chrono::steady_clock::time_point& t, double& into) {
  if (!on) return;
  const auto now = std::chrono::steady_clock::now();
  into += std::chrono::duration<double>(now - t).count();
  t = now;
}

// Mass elements of one body, summed into Simbody mass properties about the body origin.
struct MassSum {
  double m = 0;
  Vec3 mc = Vec3(0);
  SymMat33 I = SymMat33(0);
  void add(double mass, const Vec3& com, const UnitInertia& central) {
    m += mass;
    mc += mass * com;
    I += mass * central.asSymMat33() + Inertia::pointMassAt(com, mass).asSymMat33();
  }
  MassProperties props() const { return MassProperties(m, mc / m, Inertia(I)); }
};

Rotation axisZ(const Vec3& axis) { return Rotation(UnitVec3(axis), ZAxis); }

}  // namespace

double physicsStep(double period_s, double max_step_s) {
  return period_s / std::max(1, static_cast<int>(std::ceil(period_s / max_step_s - 1e-9)));
}

SimRobot::SimRobot(const Description& d, const SimOptions& opt)
    : desc_(d), opt_(opt), terrain_(makeTerrain(opt.obstacle, d.trunk.length / 2)),
      period_(opt.control_period_s > 0 ? opt.control_period_s : d.simulation.control_period_s), matter_(system_), forces_(system_), rng_(opt.seed) {
  const double maxStep = opt.max_step_s > 0 ? opt.max_step_s : d.simulation.max_step_s;
  h_ = physicsStep(period_, maxStep);
  substeps_ = static_cast<int>(std::lround(period_ / h_));
  if (opt_.noise < 0) opt_.noise = d.sensors.noise_amplitude;
  implicitContact_ = d.simulation.implicit_contact_normal;
  build();
  placeAtStart();
}

SimRobot::~SimRobot() = default;

void SimRobot::build() {
  const auto& T = desc_.trunk;
  const auto& L = desc_.legs;
  const double bjX = T.length / 2 - T.front_length;
  const double rearLen = T.length - T.front_length;
  gravity_ = Force::Gravity(forces_, matter_, -ZAxis, desc_.simulation.gravity);

  // Trunk: the rear segment carries the free joint; the front one hangs on the BJ.
  MassSum rear, front;
  rear.add(T.mass * rearLen / T.length, Vec3(-T.length / 2 + rearLen / 2, 0, 0),
           UnitInertia::brick(rearLen / 2, T.width / 2, T.height / 2));
  front.add(T.mass * T.front_length / T.length, Vec3(T.front_length / 2, 0, 0),
            UnitInertia::brick(T.front_length / 2, T.width / 2, T.height / 2));
  for (int leg = 0; leg < kLegs; ++leg) {  // shoulders are fixed to their segment
    const double s = isLeftLeg(leg) ? 1 : -1;
    const bool onFront = legPair(leg) == 0;
    const Vec3 c(L.mount_x[legPair(leg)] - (onFront ? bjX : 0), s * (T.width / 2 + L.shoulder.length / 2), L.mount_z);
    (onFront ? front : rear).add(L.shoulder.mass, c, UnitInertia::cylinderAlongY(L.shoulder.radius, L.shoulder.length / 2));
  }
  rear_ = MobilizedBody::Free(matter_.Ground(), Transform(), Body::Rigid(rear.props()), Transform());
  const Rotation bjAxis = axisZ(Vec3(0, -1, 0));
  front_ = MobilizedBody::Pin(rear_, Transform(bjAxis, Vec3(bjX, 0, 0)), Body::Rigid(front.props()),
                              Transform(bjAxis, Vec3(0)));
  named_ = {{"rear", rear_.getMobilizedBodyIndex()}, {"front", front_.getMobilizedBodyIndex()}};
  joint_[motorIndex(JointKind::BJ, 0)] = front_;

  std::vector<ContactSphere> spheres;
  for (int leg = 0; leg < kLegs; ++leg) {
    const double s = isLeftLeg(leg) ? 1 : -1;
    const bool onFront = legPair(leg) == 0;
    const Vec3 y(0, s, 0);
    const Vec3 tc(L.mount_x[legPair(leg)] - (onFront ? bjX : 0), s * (T.width / 2 + L.shoulder.length), L.mount_z);
    const Rotation tcAxis = axisZ(Vec3(0, 0, -s)), liftAxis = axisZ(Vec3(s, 0, 0));
    MassSum coxa, femur, tibia;
    coxa.add(L.coxa.mass, y * (L.coxa.length / 2), UnitInertia::cylinderAlongY(L.coxa.radius, L.coxa.length / 2));
    femur.add(L.femur.mass, y * (L.femur.length / 2), UnitInertia::cylinderAlongY(L.femur.radius, L.femur.length / 2));
    tibia.add(L.tibia.mass, y * (L.tibia.length / 2), UnitInertia::cylinderAlongY(L.tibia.radius, L.tibia.length / 2));
    tibia.add(L.foot_mass, y * L.foot_distance, UnitInertia::sphere(L.foot_radius));
    MobilizedBody& parent = onFront ? front_ : rear_;
    MobilizedBody::Pin c(parent, Transform(tcAxis, tc), Body::Rigid(coxa.props()), Transform(tcAxis, Vec3(0)));
    MobilizedBody::Pin f(c, Transform(liftAxis, y * L.coxa.length), Body::Rigid(femur.props()), Transform(liftAxis, Vec3(0)));
    MobilizedBody::Pin t(f, Transform(liftAxis, y * L.femur.length), Body::Rigid(tibia.props()), Transform(liftAxis, Vec3(0)));
    joint_[motorIndex(JointKind::TC, leg)] = c;
    joint_[motorIndex(JointKind::CTr, leg)] = f;
    joint_[motorIndex(JointKind::FTi, leg)] = t;
    tibia_[leg] = t;
    const std::string n = legName(leg);
    named_.push_back({n + "_coxa", c.getMobilizedBodyIndex()});
    named_.push_back({n + "_femur", f.getMobilizedBodyIndex()});
    named_.push_back({n + "_tibia", t.getMobilizedBodyIndex()});

    footSphere_.push_back(static_cast<int>(spheres.size()));
    spheres.push_back({t.getMobilizedBodyIndex(), y * L.foot_distance, L.foot_radius, SphereKind::Foot, leg});
    for (double frac : {1.0 / 3.0, 2.0 / 3.0})
      spheres.push_back({t.getMobilizedBodyIndex(), y * (L.foot_distance * frac), L.tibia.radius, SphereKind::Shin, leg});
    spheres.push_back({f.getMobilizedBodyIndex(), y * L.femur.length, desc_.contact.knee_sphere_radius, SphereKind::Knee, leg});
  }

  // Trunk underside and front face: spheres no farther apart than their radius, so a
  // box edge under the trunk cannot slip between them (at most ~2 mm).
  const double r = desc_.contact.trunk_sphere_radius;
  auto row = [&](const MobilizedBody& b, double x0, double x1) {
    const int n = static_cast<int>(std::ceil((x1 - x0) / r)) + 1;
    for (int i = 0; i < n; ++i)
      for (double side : {-1.0, 1.0})
        spheres.push_back({b.getMobilizedBodyIndex(),
                           Vec3(x0 + (x1 - x0) * i / (n - 1), side * (T.width / 2 - r), -T.height / 2 + r), r,
                           SphereKind::Trunk, -1});
  };
  row(rear_, -T.length / 2 + r, bjX - r);
  row(front_, r, T.front_length - r);
  for (double z : {-T.height / 2 + r, 0.0, T.height / 2 - r})
    for (double yy : {-(T.width / 2 - r), 0.0, T.width / 2 - r})
      if (z != -T.height / 2 + r || yy == 0.0)  // bottom corners are in the rows already
        spheres.push_back({front_.getMobilizedBodyIndex(), Vec3(T.front_length - r, yy, z), r, SphereKind::Trunk, -1});

  const auto& C = desc_.contact;
  auto* contact = new ContactForce(matter_, forces_, std::move(spheres), terrain_,
                                   {C.stiffness, C.dissipation, C.friction, C.tangential_stiffness, C.tangential_damping}, h_);
  contact_ = contact;
  Force::Custom(forces_, contact);

  std::array<ServoJoint, kMotors> sj;
  const auto& S = desc_.servo;
  for (int m = 0; m < kMotors; ++m) {
    const bool bj = motorKind(m) == JointKind::BJ;
    const auto rg = desc_.range(m);
    sj[m] = {joint_[m].getMobilizedBodyIndex(), S.stall_torque_nm * (bj ? S.bj_gear_ratio : 1.0),
             S.no_load_speed_rad_s / (bj ? S.bj_gear_ratio : 1.0), S.position_gain_per_rad, rg[0], rg[1],
             S.stop_stiffness, S.stop_dissipation};
  }
  // The rotor's reflected inertia, and the back-EMF damping c = tau_stall / omega_0 taken by
  // the trapezoid rule: -c (u0 + u1) / 2 = -c u0 - (h c / 2) du. Backward Euler (h c) would
  // under-damp at first order in h: servos answering a target jump in the air then lose
  // 3.6 % of their duty^2 integral at 4 ms, the trapezoid 0.6 % (test_simrobot).
  for (int m = 0; m < kMotors; ++m)
    armature_[m] = S.reflectedInertia(motorKind(m) == JointKind::BJ) + 0.5 * h_ * sj[m].stall_torque / sj[m].no_load_speed;
  auto* servo = new ServoForce(matter_, forces_, sj);
  servo_ = servo;
  Force::Custom(forces_, servo);

  state_ = system_.realizeTopology();
  system_.realizeModel(state_);  // fixes the q and u layout the stepper indexes
  for (int m = 0; m < kMotors; ++m) qIndex_[m] = servo_->qIndex(state_, m);
  quatIndex_ = rear_.getFirstQIndex(state_);
  freeU_ = rear_.getFirstUIndex(state_);
  chain_.assign(matter_.getNumBodies(), {});
  for (MobilizedBodyIndex i(1); i < matter_.getNumBodies(); ++i)  // the pins from body i up to the trunk
    for (const MobilizedBody* b = &matter_.getMobilizedBody(i); b->getMobilizedBodyIndex() != rear_.getMobilizedBodyIndex();
         b = &b->getParentMobilizedBody()) {
      const Transform X_BM = b->getDefaultOutboardFrame();
      chain_[i].push_back({b->getFirstUIndex(state_), b, X_BM.R().getAxisUnitVec(ZAxis).asVec3(), X_BM.p()});
    }
  for (MobilizedBodyIndex i(1); i < matter_.getNumBodies(); ++i) {  // every body but Ground
    const MobilizedBody& b = matter_.getMobilizedBody(i);
    const MassProperties& mp = b.getBody().getDefaultRigidBodyMassProperties();
    weights_.push_back({&b, mp.getMassCenter(), mp.getMass() * desc_.simulation.gravity});
  }
}

void SimRobot::placeAtStart() {
  std::array<double, kMotors> q;
  for (int m = 0; m < kMotors; ++m) q[m] = desc_.commandToAngle(m, desc_.simulation.neutral_command[m]);
  for (int m = 0; m < kMotors; ++m) joint_[m].setOneQ(state_, 0, q[m]);
  servo_->setTargets(state_, q);
  rear_.setQToFitTranslation(state_, Vec3(0));
  system_.realize(state_, Stage::Position);
  double lowest = 1e9;
  for (const auto& sp : contact_->spheres())
    lowest = std::min(lowest, matter_.getMobilizedBody(sp.body).findStationLocationInGround(state_, sp.station)[2] - sp.radius);
  rear_.setQToFitTranslation(state_, Vec3(0, 0, desc_.simulation.start_height - lowest));
  system_.realize(state_, Stage::Position);
  initial_ = state_;
}

void SimRobot::reset(bool reseedNoise) {
  state_ = initial_;
  if (reseedNoise) rng_.seed(opt_.seed);
  sample_ = ServoSample{};
}

void SimRobot::command(const MotorFrame& m) {
  std::array<double, kMotors> q;
  for (int i = 0; i < kMotors; ++i) {
    if (!std::isfinite(m.cmd[i]))
      throw std::invalid_argument("motor command " + motorName(i) + " is not finite");
    q[i] = desc_.commandToAngle(i, m.cmd[i]);
  }
  servo_->setTargets(state_, q);
}

void SimRobot::refactorMassMatrix() {
  system_.realize(state_, Stage::Position);
  Matrix M;
  matter_.calcM(state_, M);
  for (int i = 0; i < M.nrow(); ++i)
    for (int j = 0; j < M.ncol(); ++j)
      if (!std::isfinite(M(i, j))) throw Diverged("mass matrix is not finite at t=" + amos::shortNumber(time()));
  for (int m = 0; m < kMotors; ++m) {
    const int u = joint_[m].getFirstUIndex(state_);
    M(u, u) += armature_[m];
  }
  lu_.factor(M);
  if (implicitContact_) {
    std::vector<double> rowMajor(M.nrow() * M.ncol());
    for (int i = 0; i < M.nrow(); ++i)
      for (int j = 0; j < M.ncol(); ++j) rowMajor[i * M.ncol() + j] = M(i, j);
    implicit_.setBase(rowMajor.data(), M.nrow());
  }
}

int SimRobot::contactRow(MobilizedBodyIndex body, const Vec3& station_b, const Vec3& normal, int* u, double* value) const {
  const Vec3 p = matter_.getMobilizedBody(body).getBodyTransform(state_) * station_b;
  int n = 0;
  for (const ChainPin& c : chain_[body]) {  // a pin turning at rate u moves p by u a x (p - o)
    const Transform& X = c.body->getBodyTransform(state_);
    u[n] = c.u;
    value[n++] = dot(X.R() * c.axis_b, cross(p - X * c.origin_b, normal));
  }
  // The free joint: u = angular velocity, then the velocity of the trunk origin (ground frame).
  const Vec3 ang = cross(p - rear_.getBodyTransform(state_).p(), normal);
  for (int k = 0; k < 3; ++k) u[n] = freeU_ + k, value[n++] = ang[k];
  for (int k = 0; k < 3; ++k) u[n] = freeU_ + 3 + k, value[n++] = normal[k];
  return n;
}

Vector SimRobot::contactJacobianRow(MobilizedBodyIndex body, const Vec3& station_b, const Vec3& normal) const {
  system_.realize(state_, Stage::Position);
  Vector row(state_.getNU(), 0.0);
  int u[kMaxChain];
  double v[kMaxChain];
  const int n = contactRow(body, station_b, normal, u, v);
  for (int k = 0; k < n; ++k) row[u[k]] += v[k];
  return row;
}

Vector SimRobot::stationJacobianRowFromSimbody(MobilizedBodyIndex body, const Vec3& station_b, const Vec3& normal) const {
  system_.realize(state_, Stage::Position);
  Vector row;
  matter_.multiplyByStationJacobianTranspose(state_, body, station_b, normal, row);
  return row;
}

void SimRobot::addImplicitContact() {
  // The pushing contacts' normal spring-damper taken implicitly, linearised about this
  // step: (M + A + hB/2 + sum (h c + h^2 k) J'J) du = f - sum h k vn J', J = n' dp/du.
  // Explicit, the lightest directions (a foot moved along its leg: ~0.15 kg through the
  // rotors) pass their stability limit near 3 ms and distort climbs from ~2 ms on.
  const ContactParams& cp = contact_->params();
  const double w = h_ * cp.dissipation + h_ * h_ * cp.stiffness, kh = h_ * cp.stiffness;
  implicit_.begin(&force_[0]);
  int u[kMaxChain];
  double v[kMaxChain];
  for (const ContactNormalRow& r : contact_->normalRows()) {
    const int n = contactRow(r.body, r.station, r.normal, u, v);
    implicit_.addRow(u, v, n, w, kh * r.vn);
  }
  du_.resize(force_.size());
  if (!implicit_.solve(&du_[0])) throw Diverged("step matrix is not positive definite at t=" + amos::shortNumber(time()));
}

void SimRobot::calcGeneralizedForce(const ServoOutput& o, Vector& f) const {
  auto t = std::chrono::steady_clock::now();
  system_.realize(state_, Stage::Velocity);
  lap(profiling_, t, profile_.kinematics_s);
  // The system's force elements (gravity, contact, servos with their stops), summed by
  // hand at Velocity stage: the same forces Simbody's Dynamics stage would sum, without
  // its per-element bookkeeping.
  bodyForces_.resize(matter_.getNumBodies());
  bodyForces_ = SpatialVec(Vec3(0), Vec3(0));
  mobilityForces_.resize(state_.getNU());
  mobilityForces_ = 0;
  for (const BodyWeight& w : weights_) {  // what gravity_ applies: m g at the mass centre
    const Vec3 f(0, 0, -w.weight_n);
    const Vec3 r = w.body->getBodyRotation(state_) * w.com;
    bodyForces_[w.body->getMobilizedBodyIndex()] += SpatialVec(r % f, f);
  }
  servo_->addForces(state_, o, mobilityForces_);
  lap(profiling_, t, profile_.actuation_s);
  contact_->calcForce(state_, bodyForces_, particleForces_, mobilityForces_);
  lap(profiling_, t, profile_.contact_s);
  // Inverse dynamics with udot = 0 gives C(q,u) - f_applied; so f = M udot = -residual.
  matter_.calcResidualForceIgnoringConstraints(state_, mobilityForces_, bodyForces_, Vector(), f);
  f *= -1;
  lap(profiling_, t, profile_.dynamics_s);
}

Vector SimRobot::referenceGeneralizedForce() const {
  system_.realize(state_, Stage::Acceleration);
  Vector f;
  matter_.multiplyByM(state_, state_.getUDot(), f);
  return f;
}

void SimRobot::step(const ServoOutput& o) {
  calcGeneralizedForce(o, force_);
  auto t = std::chrono::steady_clock::now();
  if (implicitContact_ && !contact_->normalRows().empty()) addImplicitContact();
  else lu_.solve(force_, du_);
  state_.autoUpdateDiscreteVariables();  // commit this step's contact bristles
  {
    Vector& uv = state_.updU();  // contiguous: update in place, no temporaries
    double* u = &uv[0];
    const double* du = &du_[0];
    for (int i = 0, n = uv.size(); i < n; ++i) u[i] += h_ * du[i];
  }
  matter_.multiplyByN(state_, false, state_.getU(), qdot_);
  state_.updTime() += h_;
  Vector& qv = state_.updQ();
  double* q = &qv[0];
  const double* qdot = &qdot_[0];
  for (int i = 0, n = qv.size(); i < n; ++i) q[i] += h_ * qdot[i];
  const int i0 = quatIndex_;
  const double norm = std::sqrt(q[i0] * q[i0] + q[i0 + 1] * q[i0 + 1] + q[i0 + 2] * q[i0 + 2] + q[i0 + 3] * q[i0 + 3]);
  for (int k = 0; k < 4; ++k) q[i0 + k] /= norm;
  lap(profiling_, t, profile_.dynamics_s);
}

void SimRobot::advance() {
  ServoSample acc{};
  try {
    auto t = std::chrono::steady_clock::now();
    refactorMassMatrix();
    lap(profiling_, t, profile_.dynamics_s);
    t = std::chrono::steady_clock::now();
    ServoOutput o0 = servo_->evaluate(state_);
    lap(profiling_, t, profile_.actuation_s);
    for (int i = 0; i < substeps_; ++i) {
      step(o0);
      // Every substep: a blown-up state must not reach the step listener (the energetics
      // integrates the servo outputs) nor the next substep.
      t = std::chrono::steady_clock::now();
      checkFinite();
      lap(profiling_, t, profile_.checks_s);
      const ServoOutput o1 = servo_->evaluate(state_);
      // The step's duty and speed at its midpoint (the mean of both ends): held at the
      // start value instead, the energy would carry an O(h) bias, since within a control
      // period the servos' error decays after every target jump (docs/model.md).
      const ServoOutput mid = midpoint(o0, o1);
      lap(profiling_, t, profile_.actuation_s);
      if (stepListener_) stepListener_(h_, mid);
      lap(profiling_, t, profile_.listener_s);
      for (int m = 0; m < kMotors; ++m) {
        acc.torque_nm[m] += mid.torque[m] / substeps_;
        acc.omega_rad_s[m] += mid.omega[m] / substeps_;
        acc.duty[m] += mid.duty[m] / substeps_;
      }
      o0 = o1;
      if (profiling_) ++profile_.steps;
    }
    if (profiling_) ++profile_.periods;
  } catch (const SimTK::Exception::Base& e) {
    // A state that blows up within a substep can make Simbody throw (e.g. "Inertia matrix
    // contains a NaN") before checkFinite() sees it: that is a divergence too.
    checkFinite();
    std::string what = e.getMessageText();
    what = what.substr(0, what.find('\n'));
    std::ostringstream os;
    os << "Simbody failed at t=" << state_.getTime() << " s: " << what;
    throw Diverged(os.str());
  }
  sample_ = acc;
}

void SimRobot::checkFinite() const {
  const Vector& qv = state_.getQ();
  const Vector& uv = state_.getU();
  const double* q = &qv[0];
  const double* u = &uv[0];
  for (int i = 0, n = qv.size(); i < n; ++i)
    if (!std::isfinite(q[i])) {
      std::ostringstream os;  // only when failing: this runs every substep
      os << "coordinate " << i << " is not finite at t=" << state_.getTime() << " s";
      throw Diverged(os.str());
    }
  for (int i = 0, n = uv.size(); i < n; ++i)
    if (!std::isfinite(u[i]) || std::abs(u[i]) > 200.0) {
      std::ostringstream os;
      os << "speed " << i << " = " << u[i] << " beyond 200 (rad or m)/s at t=" << state_.getTime() << " s";
      throw Diverged(os.str());
    }
  const double over = worstJointOvershoot();
  if (over > 0.5) {
    std::ostringstream os;
    os << "a joint is " << over * 180 / M_PI << " degrees beyond its stop at t=" << state_.getTime() << " s";
    throw Diverged(os.str());
  }
}

double SimRobot::worstJointOvershoot() const {
  double worst = 0;
  for (int m = 0; m < kMotors; ++m) {
    const double q = state_.getQ()[qIndex_[m]];
    const auto rg = desc_.range(m);
    worst = std::max({worst, rg[0] - q, q - rg[1]});
  }
  return worst;
}

std::array<double, kMotors> SimRobot::jointAngles() const {
  std::array<double, kMotors> a;
  const Vector& q = state_.getQ();
  for (int m = 0; m < kMotors; ++m) a[m] = q[qIndex_[m]];
  return a;
}

double SimRobot::deepestPenetration(SphereKind* kind) const {
  system_.realize(state_, Stage::Position);
  double deepest = 0;
  for (const auto& sp : contact_->spheres()) {
    const Vec3 c = matter_.getMobilizedBody(sp.body).findStationLocationInGround(state_, sp.station);
    for (int k = 0; k < terrain_.surfaceCount(); ++k) {
      Penetration p;
      if (terrain_.penetration(k, c, sp.radius, p) && p.depth > deepest) {
        deepest = p.depth;
        if (kind) *kind = sp.kind;
      }
    }
  }
  return deepest;
}

std::vector<SimRobot::Touch> SimRobot::touches() const {
  std::vector<Touch> out;
  for (const auto& p : contact_->committed(state_).pairs) {
    const ContactSphere& sp = contact_->spheres()[p.sphere];
    out.push_back({sp.kind, sp.leg, p.surface, p.normal_force});
  }
  return out;
}

std::array<double, kLegs> SimRobot::footForces() const {
  const ContactState& c = contact_->committed(state_);
  std::array<double, kLegs> f;
  for (int leg = 0; leg < kLegs; ++leg) f[leg] = c.normal_force[footSphere_[leg]];
  return f;
}

double SimRobot::weight() const { return desc_.totalMass() * desc_.simulation.gravity; }

TrunkPose SimRobot::trunkPose() const {
  system_.realize(state_, Stage::Position);
  const Transform& X = rear_.getBodyTransform(state_);
  const Vec3 ypr = X.R().convertThreeAxesRotationToThreeAngles(BodyRotationSequence, ZAxis, YAxis, XAxis);
  return {X.p()[0], X.p()[1], X.p()[2], ypr[2], -ypr[1], ypr[0]};
}

SensorFrame SimRobot::sense() {
  auto t = std::chrono::steady_clock::now();
  SensorFrame f = senseNow();
  lap(profiling_, t, profile_.sensors_s);
  return f;
}

SensorFrame SimRobot::senseNow() {
  system_.realize(state_, Stage::Position);
  SensorFrame f;
  f.time_s = state_.getTime();
  f.joint = jointAngles();
  std::uniform_real_distribution<double> noise(-opt_.noise, opt_.noise);
  auto noisy = [&](double x) { return opt_.noise > 0 ? std::clamp(x + noise(rng_), 0.0, 1.0) : x; };

  const auto& S = desc_.sensors;
  const Transform& X_GF = front_.getBodyTransform(state_);
  const double frontOffset = desc_.trunk.front_length / 2;  // mounts are given from the segment centre
  const int n = S.us_beam_rays;
  const double half = S.us_beam_half_angle_deg * M_PI / 180;
  for (int i = 0; i < 2; ++i) {
    const UsMount& u = S.us[i];
    const Vec3 origin = X_GF * Vec3(u.position[0] + frontOffset, u.position[1], u.position[2]);
    double d = S.us_range;
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) {  // the beam: a grid of rays over the cone's square
        const double yaw = u.yaw_deg * M_PI / 180 + (n > 1 ? half * (2.0 * a / (n - 1) - 1) : 0);
        const double pitch = u.pitch_deg * M_PI / 180 + (n > 1 ? half * (2.0 * b / (n - 1) - 1) : 0);
        const Vec3 dir = X_GF.R() * (Rotation(yaw, ZAxis) * Rotation(-pitch, YAxis) * Vec3(1, 0, 0));
        d = std::min(d, terrain_.rayCast(origin, dir, d, false));  // the floor gives no echo
      }
    f.us[i] = noisy((S.us_range - d) / S.us_range);
  }
  const auto feet = footForces();
  for (int leg = 0; leg < kLegs; ++leg) {
    f.fc[leg] = noisy(std::clamp(feet[leg] / S.fc_full_scale_n, 0.0, 1.0));
    const double s = isLeftLeg(leg) ? 1 : -1;
    const Transform& X_GT = tibia_[leg].getBodyTransform(state_);
    const double a = S.ir_yaw_deg[legPair(leg)] * M_PI / 180;
    const Vec3 origin = X_GT * Vec3(desc_.legs.tibia.radius, s * S.ir_distance, 0);
    const Vec3 dir = X_GT.R() * Vec3(std::cos(a), 0, -s * std::sin(a));
    const double d = terrain_.rayCast(origin, dir, S.ir_range);
    f.ir[leg] = noisy((S.ir_range - d) / S.ir_range);
  }
  const TrunkPose p = trunkPose();
  f.roll = p.roll;
  f.pitch = p.pitch;
  f.yaw = p.yaw;
  return f;
}

std::vector<std::string> SimRobot::bodyNames() const {
  std::vector<std::string> n;
  for (const auto& [name, _] : named_) n.push_back(name);
  return n;
}

std::vector<BodyPose> SimRobot::bodyPoses() const {
  system_.realize(state_, Stage::Position);
  std::vector<BodyPose> out;
  for (const auto& [name, idx] : named_) {
    const Transform& X = matter_.getMobilizedBody(idx).getBodyTransform(state_);
    const Quaternion q = X.R().convertRotationToQuaternion();
    out.push_back({name, X.p()[0], X.p()[1], X.p()[2], q[0], q[1], q[2], q[3]});
  }
  return out;
}

}  // namespace amos::model
