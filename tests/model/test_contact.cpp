// A small sled (three foot-sized balls on one body, so it cannot roll) dropped onto every
// obstacle kind: it must come to rest on the surface (not sink, not pass through) and,
// on a slope within the friction cone, stick.
#include <gtest/gtest.h>

#include <Simbody.h>

#include "model/ContactForce.h"
#include "model/Obstacles.h"

using namespace SimTK;
using namespace amos::model;

namespace {

struct Drop {
  double restZ;     // height of the ball centre at the end
  double drift;     // horizontal travel during the last second
  double deepest;   // worst penetration seen after the first contact [m]
};

Drop dropBall(const Terrain& terrain, const Vec3& start, double seconds = 2.0) {
  MultibodySystem system;
  SimbodyMatterSubsystem matter(system);
  GeneralForceSubsystem forces(system);
  Force::Gravity(forces, matter, -ZAxis, 9.81);
  const double r = 0.015, m = 0.5, h = 1e-3;
  MobilizedBody::Free ball(matter.Ground(), Transform(), Body::Rigid(MassProperties(m, Vec3(0), UnitInertia::sphere(0.03))),
                           Transform());
  std::vector<ContactSphere> feet;
  for (const Vec3& at : {Vec3(0.03, 0, 0), Vec3(-0.03, 0.02, 0), Vec3(-0.03, -0.02, 0)})
    feet.push_back({ball.getMobilizedBodyIndex(), at, r, SphereKind::Foot, 0});
  auto* contact = new amos::model::ContactForce(matter, forces, feet, terrain, {20000, 60, 0.9, 8000, 20}, h);
  Force::Custom(forces, contact);
  State s = system.realizeTopology();
  ball.setQToFitTranslation(s, start);
  Drop d{0, 0, 0};
  Vec3 mark(0);
  const int steps = static_cast<int>(seconds / h);
  for (int i = 0; i < steps; ++i) {  // semi-implicit Euler, as SimRobot steps
    system.realize(s, Stage::Acceleration);
    const Vector udot = s.getUDot();
    s.autoUpdateDiscreteVariables();
    s.updU() += h * udot;
    Vector qdot;
    matter.multiplyByN(s, false, s.getU(), qdot);
    s.updQ() += h * qdot;
    s.updTime() += h;
    system.realize(s, Stage::Position);
    const Vec3 p = ball.getBodyOriginLocation(s);
    for (int k = 0; k < terrain.surfaceCount(); ++k) {
      Penetration pen;
      for (const auto& f : feet)
        if (terrain.penetration(k, ball.findStationLocationInGround(s, f.station), r, pen))
          d.deepest = std::max(d.deepest, pen.depth);
    }
    if (i == steps - 1000) mark = p;
    if (i == steps - 1) {
      d.restZ = p[2];
      d.drift = std::hypot(p[0] - mark[0], p[1] - mark[1]);
    }
  }
  return d;
}

}  // namespace

TEST(Contact, SledRestsOnTopOfEveryObstacleKind) {
  const double f = 0.215, r = 0.015;
  struct Case {
    std::string spec;
    Vec3 where;
    double top;
  };
  const std::vector<Case> cases = {
      {"none", {0.3, 0, 0}, 0.0},
      {"step:h=0.08", {f + 0.8, 0.1, 0}, 0.08},
      {"pen:h=0.08,d=0.75", {f + 0.75 + 0.3, 0, 0}, 0.08},
      {"arena:h=0.06,d=0.75", {0, f + 0.75 + 1.5, 0}, 0.12},
      {"hetero:left=0.05,right=0.08", {f + 0.8, 0.3, 0}, 0.05},
      {"hetero:left=0.05,right=0.08", {f + 0.8, -0.3, 0}, 0.08},
      {"slanted:h=0.08,angle=30", {f + 0.9, 0, 0}, 0.08},
      {"valley:h=0.08,centre=0.05", {f + 0.8, 0, 0}, 0.05},
      {"valley:h=0.08,centre=0.05", {f + 0.8, 0.7, 0}, 0.08},
      {"stairs:h=0.06,lengths=0.4/0.2/0.1", {f + 0.6, 0, 0}, 0.06},
      {"stairs:h=0.06,lengths=0.4/0.2/0.1", {f + 1.0, 0, 0}, 0.12},
      {"stairs:h=0.06,lengths=0.4/0.2/0.1", {f + 1.3, 0, 0}, 0.18},
      {"ramp:h=0.11,length=0.3", {f + 0.8, 0, 0}, 0.11},
      {"carpet:h=0.11,run=0.06", {f + 0.8, 0, 0}, 0.11},
  };
  for (const Case& c : cases) {
    const Terrain t = makeTerrain(c.spec, f);
    const Drop d = dropBall(t, Vec3(c.where[0], c.where[1], c.top + r + 0.03));
    EXPECT_NEAR(d.restZ, c.top + r, 0.002) << c.spec << " at " << c.where;
    EXPECT_LT(d.deepest, 0.004) << c.spec;
    EXPECT_LT(d.drift, 1e-4) << c.spec;
  }
}

TEST(Contact, SledSticksOnTheRampAndSlidesWhereFrictionCannotHold) {
  const double f = 0.215, r = 0.015;
  // 20 degree carpet slope: tan 20 = 0.36 < friction 0.9, so the sled stays put.
  const Terrain ramp = makeTerrain("ramp:h=0.11,length=0.3", f);
  const double x = f + 0.5 - 0.15, zTop = 0.11 / 2;
  const double slope = std::atan2(0.11, 0.3);
  const Drop d = dropBall(ramp, Vec3(x, 0, zTop + r / std::cos(slope) + 0.03 * std::tan(slope) + 0.002));
  EXPECT_LT(d.drift, 2e-4);
  EXPECT_GT(d.restZ, zTop);
  // 60 degree wall-like slope (a valley side with a steep flank): tan 60 > 0.9, it slides down.
  const Terrain steep = makeTerrain("valley:h=0.20,centre=0.0,slope_width=0.1", f);
  const Drop s = dropBall(steep, Vec3(f + 0.8, 0.15 + 0.05, 0.1 + 0.04), 1.0);
  EXPECT_LT(s.restZ, 0.1);
}

TEST(Contact, SledOnABoxEdgeIsHeldByTheEdge) {
  // Dropped exactly over the front edge of a step: it must not sink into the box.
  const Terrain t = makeTerrain("step:h=0.08,d=0", 0.0);
  const Drop d = dropBall(t, Vec3(0.0, 0, 0.08 + 0.015 + 0.01), 0.5);
  EXPECT_LT(d.deepest, 0.004);
  EXPECT_GT(d.restZ, 0.0);
}
