#include <gtest/gtest.h>

#include <cmath>

#include "model/SimRobot.h"

using namespace amos;
using namespace amos::model;

namespace {

const Description& desc() {
  static const Description d = loadDescription(defaultDescriptionPath());
  return d;
}

MotorFrame neutral() {
  MotorFrame m;
  m.cmd = desc().simulation.neutral_command;
  return m;
}

// The same sinusoidal tripod as `amos trial --controller open-loop`.
MotorFrame tripod(double t) {
  MotorFrame m = neutral();
  for (int leg = 0; leg < kLegs; ++leg) {
    const bool a = leg == R0 || leg == L1 || leg == R2;
    const double ph = 2 * M_PI * t / 1.5 + (a ? 0 : M_PI);
    m.cmd[motorIndex(JointKind::TC, leg)] += 0.25 * std::sin(ph);
    m.cmd[motorIndex(JointKind::CTr, leg)] = std::min(1.0, m.cmd[motorIndex(JointKind::CTr, leg)] + 0.25 * std::max(0.0, std::cos(ph)));
  }
  return m;
}

void runFor(SimRobot& r, double seconds, const std::function<MotorFrame(double)>& ctl) {
  const double end = r.time() + seconds;
  while (r.time() < end - 1e-9) {
    r.command(ctl(r.sense().time_s));
    r.advance();
  }
}

}  // namespace

TEST(SimRobot, StandsStillAfterADrop) {
  SimRobot r(desc(), SimOptions{});
  const double z0 = r.trunkPose().z;
  runFor(r, 1.0, [](double) { return neutral(); });
  const TrunkPose settled = r.trunkPose();
  EXPECT_LT(settled.z, z0);  // it dropped onto its feet
  double worst = 0;
  for (int i = 0; i < 270; ++i) {
    runFor(r, r.controlPeriod(), [](double) { return neutral(); });
    worst = std::max(worst, r.worstJointOvershoot());
  }
  const TrunkPose end = r.trunkPose();
  EXPECT_LT(std::hypot(end.x - settled.x, end.y - settled.y, end.z - settled.z), 0.005);
  EXPECT_LT(worst, 0.01);  // no joint beyond its stop (1e-2 rad of stop compliance)
  double weight = 0;
  for (double f : r.footForces()) weight += f;
  EXPECT_NEAR(weight, r.weight(), 0.02 * r.weight());  // all weight on the six feet
  EXPECT_GT(end.z - desc().trunk.height / 2, 0.005);   // trunk underside clear of the ground
}

TEST(SimRobot, OpenLoopTripodWalksForwardAndStraight) {
  SimRobot r(desc(), SimOptions{});
  const TrunkPose start = r.trunkPose();
  runFor(r, 30.0, tripod);
  const TrunkPose end = r.trunkPose();
  const double forward = end.x - start.x;
  EXPECT_GT(forward, 0.20);
  EXPECT_LT(std::abs(end.y - start.y), 0.1 * forward);
  EXPECT_LT(std::abs(end.roll), 0.2);
}

TEST(SimRobot, StepStopsFeetAndBodyAndTheUltrasoundSeesIt) {
  SimOptions o;
  o.obstacle = "step:h=0.08,d=0.5";
  SimRobot r(desc(), o);
  const double face = r.terrain().faceX;
  double firstUs = -1, maxUs = 0, deepest = 0, frontMost = -1;
  for (int i = 0; i < static_cast<int>(25.0 / r.controlPeriod()); ++i) {
    const SensorFrame s = r.sense();
    if (firstUs < 0) firstUs = std::max(s.us[0], s.us[1]);
    maxUs = std::max({maxUs, s.us[0], s.us[1]});
    r.command(tripod(s.time_s));
    r.advance();
    deepest = std::max(deepest, r.deepestPenetration());
    frontMost = std::max(frontMost, r.trunkPose().x + desc().trunk.length / 2);
  }
  EXPECT_EQ(firstUs, 0.0);   // 0.5 m away: beyond the 0.40 m range
  EXPECT_GT(maxUs, 0.5);     // close to the face
  EXPECT_LT(deepest, 0.01);  // no sphere sinks into the step or the ground
  // The low open-loop gait cannot climb 8 cm: the trunk's front stays behind the face.
  EXPECT_LT(frontMost, face + 0.01);
}

TEST(SimRobot, SameSeedSameTrajectoryOtherSeedOtherNoise) {
  auto run = [](std::uint64_t seed) {
    SimOptions o;
    o.seed = seed;
    o.noise = 0.02;
    SimRobot r(desc(), o);
    std::vector<double> trace;
    for (int i = 0; i < 100; ++i) {
      const SensorFrame s = r.sense();
      trace.push_back(s.fc[0]);
      MotorFrame m = tripod(s.time_s);
      m.cmd[0] += 0.05 * (s.fc[0] - 0.5);  // let noise reach the dynamics
      r.command(m);
      r.advance();
      const TrunkPose p = r.trunkPose();
      trace.insert(trace.end(), {p.x, p.y, p.z, p.yaw});
    }
    return trace;
  };
  const auto a = run(7), b = run(7), c = run(8);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << i;
  EXPECT_NE(a, c);
}

TEST(SimRobot, ResetRestoresTheStart) {
  SimRobot r(desc(), SimOptions{});
  const TrunkPose start = r.trunkPose();
  runFor(r, 2.0, tripod);
  r.reset();
  EXPECT_EQ(r.time(), 0.0);
  EXPECT_EQ(r.trunkPose().x, start.x);
  EXPECT_EQ(r.trunkPose().z, start.z);
}

TEST(SimRobot, RejectsNonFiniteCommands) {
  SimRobot r(desc(), SimOptions{});
  MotorFrame m = neutral();
  m.cmd[3] = std::nan("");
  EXPECT_THROW(r.command(m), std::invalid_argument);
}

// The stepper sums the force elements by hand at Velocity stage and gets M udot from
// inverse dynamics; Simbody's own Dynamics and Acceleration stages (forward dynamics,
// then M times udot) must give the same generalized force: dropping, walking with feet in
// stance and swing, and with every target at the end of its range.
TEST(SimRobot, StepperForceEqualsSimbodysForwardDynamics) {
  SimOptions o;
  o.obstacle = "step:h=0.08,d=0.3";
  SimRobot r(desc(), o);
  auto check = [&](const char* when) {
    SimTK::Vector fast;
    r.calcGeneralizedForce(r.servo().evaluate(r.state()), fast);
    const SimTK::Vector ref = r.referenceGeneralizedForce();
    ASSERT_EQ(fast.size(), ref.size());
    double scale = 1;
    for (int i = 0; i < ref.size(); ++i) scale = std::max(scale, std::abs(ref[i]));
    for (int i = 0; i < ref.size(); ++i) EXPECT_NEAR(fast[i], ref[i], 1e-9 * scale) << when << " u " << i;
  };
  check("dropping");
  runFor(r, 3.0, tripod);
  check("walking");
  MotorFrame m = neutral();
  for (double& c : m.cmd) c = 1.0;  // every target at the top of its range
  r.command(m);
  for (int k = 0; k < 5; ++k) r.advance();
  check("targets at the range ends");
  EXPECT_FALSE(r.touches().empty());
}

// The implicit contact step's Jacobian rows (n . dp/du, from the pins' axes and the free
// joint) against Simbody's own station Jacobian, for every sphere and three normals,
// while walking over a step.
TEST(SimRobot, ContactJacobianRowsEqualSimbodysStationJacobian) {
  SimOptions o;
  o.obstacle = "step:h=0.08,d=0.3";
  SimRobot r(desc(), o);
  runFor(r, 2.0, tripod);
  const SimTK::Vec3 normals[] = {{0, 0, 1}, {1, 0, 0}, SimTK::Vec3(0.3, -0.5, 0.8).normalize()};
  int checked = 0;
  for (const ContactSphere& sp : r.contact().spheres())
    for (const SimTK::Vec3& n : normals) {
      const SimTK::Vec3 station = sp.station + SimTK::Vec3(0, 0, -sp.radius);
      const SimTK::Vector mine = r.contactJacobianRow(sp.body, station, n);
      const SimTK::Vector ref = r.stationJacobianRowFromSimbody(sp.body, station, n);
      ASSERT_EQ(mine.size(), ref.size());
      for (int i = 0; i < ref.size(); ++i) EXPECT_NEAR(mine[i], ref[i], 1e-12) << "u " << i;
      ++checked;
    }
  EXPECT_GT(checked, 100);
}

// What the implicit contact normal is for: at a 9.3 ms step (4 per 27 Hz period) the explicit
// spring-damper of a foot (about 0.15 kg along its leg through the rotors: h^2 k/m + 2 h c/m
// > 4) blows up within a second of walking; the implicit one walks on.
TEST(SimRobot, ImplicitContactWalksAtAStepWhereTheExplicitOneDiverges) {
  auto walk = [](bool implicit) {
    Description d = desc();
    d.simulation.implicit_contact_normal = implicit;
    SimOptions o;
    o.max_step_s = 0.01;
    SimRobot r(d, o);
    try {
      runFor(r, 3.0, tripod);
    } catch (const Diverged&) {
      return std::nan("");
    }
    return r.trunkPose().x;
  };
  EXPECT_TRUE(std::isnan(walk(false)));
  EXPECT_GT(walk(true), 0.05);
}

// The implicit step against a fine explicit reference: the robot dropped onto its feet
// (impact, then rest). At 3 ms the implicit normal follows the 0.1 ms explicit trunk height
// through the impact and to rest within 1.0 mm; with the sign of the stiffness correction
// (h k vn J') flipped it is 4.0 mm off, hence the 2 mm bound.
TEST(SimRobot, ImplicitContactDropFollowsAFineExplicitReference) {
  auto drop = [](bool implicit, double maxStep) {
    Description d = desc();
    d.simulation.implicit_contact_normal = implicit;
    d.simulation.start_height = 0.03;
    SimOptions o;
    o.max_step_s = maxStep;
    SimRobot r(d, o);
    std::vector<double> z;
    for (int k = 0; k < 20; ++k) {  // 20 control periods: the fall, the impact, at rest
      r.command(neutral());
      r.advance();
      z.push_back(r.trunkPose().z);
    }
    return z;
  };
  const std::vector<double> ref = drop(false, 0.0001), imp = drop(true, 0.003);
  double worst = 0;
  for (size_t k = 0; k < ref.size(); ++k) worst = std::max(worst, std::abs(imp[k] - ref[k]));
  EXPECT_LT(worst, 0.002) << "trunk height off the 0.1 ms reference by " << worst << " m";
}

TEST(SimRobot, PhysicsStepSplitsTheControlPeriodEvenly) {
  EXPECT_DOUBLE_EQ(physicsStep(0.1, 0.0015), 0.1 / 67);
  EXPECT_DOUBLE_EQ(physicsStep(1.0 / 27, 0.0015), 1.0 / 27 / 25);
  EXPECT_DOUBLE_EQ(physicsStep(0.1, 0.1), 0.1);
  EXPECT_DOUBLE_EQ(physicsStep(0.1, 0.0034), 0.1 / 30);
  SimOptions o;
  o.max_step_s = 0.0034;
  o.control_period_s = 0.1;
  EXPECT_DOUBLE_EQ(SimRobot(desc(), o).stepSize(), 0.1 / 30);
}

// The servos' own dynamics at a large step: servos in the air (no contact, a smooth
// problem) answering a jump of every target, and the integral of duty^2 + (omega/omega_0)^2
// that their copper loss grows with, against a 0.1 ms reference. The back-EMF damping by
// the trapezoid rule keeps it within 1 % at 4 ms (0.6 %); by backward Euler it was 3.6 %
// off.
TEST(SimRobot, ServoTransientAtALargeStepFollowsAFineReference) {
  auto integral = [](double maxStep) {
    Description d = desc();
    d.simulation.start_height = 0.5;  // 0.2 s of free fall: no contact
    SimOptions o;
    o.max_step_s = maxStep;
    SimRobot r(d, o);
    double sum = 0;
    r.setStepListener([&](double h, const ServoOutput& s) {
      for (int m = 0; m < kMotors; ++m) sum += h * (s.duty[m] * s.duty[m] + std::pow(s.omega[m] / 6.16, 2));
    });
    MotorFrame jump = neutral();
    for (double& c : jump.cmd) c = std::clamp(c + 0.3, -1.0, 1.0);
    for (int k = 0; k < 2; ++k) {
      r.command(k == 0 ? jump : neutral());
      r.advance();
    }
    return sum;
  };
  const double ref = integral(0.0001), coarse = integral(0.004);
  EXPECT_GT(ref, 1.0);  // the jump saturates the servos for a while
  EXPECT_LT(std::abs(coarse - ref), 0.01 * ref) << "at 4 ms " << coarse << ", at 0.1 ms " << ref;
}
