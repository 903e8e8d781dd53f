#include <gtest/gtest.h>

#include <cmath>

#include "model/Obstacles.h"

using amos::model::makeTerrain;
using amos::model::Penetration;
using amos::model::Terrain;
using SimTK::Vec3;

namespace {
const double kFront = 0.215;  // the robot's front face at the start

std::string errorOf(const std::string& spec) {
  try {
    makeTerrain(spec, kFront);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Obstacles, EveryKindBuildsWithTheHeightsOfItsSpec) {
  EXPECT_TRUE(makeTerrain("none", kFront).boxes().empty());

  const Terrain step = makeTerrain("step:h=0.08,d=0.5", kFront);
  EXPECT_NEAR(step.heightAt(kFront + 0.49, 0), 0.0, 1e-12);
  EXPECT_NEAR(step.heightAt(kFront + 0.51, 0.3), 0.08, 1e-12);
  EXPECT_NEAR(step.faceX, kFront + 0.5, 1e-12);

  const Terrain pen = makeTerrain("pen:h=0.06,d=0.75", kFront);
  EXPECT_EQ(pen.boxes().size(), 4u);
  EXPECT_NEAR(pen.heightAt(0, 0), 0.0, 1e-12);
  for (const auto& [x, y] : {std::pair{1.2, 0.0}, {-1.2, 0.0}, {0.0, 1.2}, {0.0, -1.2}})
    EXPECT_NEAR(pen.heightAt(x, y), 0.06, 1e-12) << x << "," << y;

  // Arena: square terraces, level k (from the inside) k*h high, 'width' wide; the last a plateau.
  const Terrain arena = makeTerrain("arena:h=0.05,d=0.75,width=1.0,levels=3", kFront);
  EXPECT_EQ(arena.boxes().size(), 12u);
  const double a = kFront + 0.75;
  EXPECT_NEAR(arena.heightAt(0, 0), 0.0, 1e-12);
  for (const auto& [x, y] : {std::pair{1.0, 0.0}, {-1.0, 0.0}, {0.0, 1.0}, {0.0, -1.0}})
    EXPECT_NEAR(arena.heightAt(a * x - 0.01 * x, a * y - 0.01 * y), 0.0, 1e-12) << x << "," << y;
  for (int k = 1; k <= 3; ++k)
    for (const auto& [x, y] : {std::pair{1.0, 0.0}, {-1.0, 0.0}, {0.0, 1.0}, {0.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
      const double r = a + (k - 1) * 1.0 + 0.5;
      EXPECT_NEAR(arena.heightAt(r * x, r * y), 0.05 * k, 1e-12) << "level " << k << " at " << x << "," << y;
    }
  EXPECT_NEAR(arena.heightAt(a + 8.0, 0.0), 0.15, 1e-12);  // the outermost level runs on
  EXPECT_NEAR(arena.faceX, a, 1e-12);
  EXPECT_THROW(makeTerrain("arena:h=0.05,levels=2.5", kFront), std::invalid_argument);
  EXPECT_THROW(makeTerrain("arena:h=0.05,width=0.1", kFront), std::invalid_argument);
  EXPECT_THROW(makeTerrain("arena:h=0.005", kFront), std::invalid_argument);  // a climb counts from 5 mm

  const Terrain het = makeTerrain("hetero:left=0.05,right=0.08", kFront);
  EXPECT_NEAR(het.heightAt(kFront + 0.7, 0.2), 0.05, 1e-12);
  EXPECT_NEAR(het.heightAt(kFront + 0.7, -0.2), 0.08, 1e-12);

  const Terrain sl = makeTerrain("slanted:h=0.08,angle=45,d=0.5", kFront);
  EXPECT_NEAR(sl.heightAt(kFront + 0.55, 0), 0.08, 1e-12);
  EXPECT_NEAR(sl.heightAt(kFront + 0.45, 0), 0.0, 1e-12);
  EXPECT_NEAR(sl.heightAt(kFront + 0.55, -0.2), 0.0, 1e-12);  // the face runs obliquely
  EXPECT_NEAR(sl.heightAt(kFront + 0.55, 0.2), 0.08, 1e-12);

  const Terrain va = makeTerrain("valley:h=0.08,centre=0.05", kFront);
  const double x = kFront + 0.8;
  EXPECT_NEAR(va.heightAt(x, 0), 0.05, 1e-12);
  EXPECT_NEAR(va.heightAt(x, 0.15 + 0.15), 0.065, 1e-9);  // halfway up the slope
  EXPECT_NEAR(va.heightAt(x, -0.3), 0.065, 1e-9);
  EXPECT_NEAR(va.heightAt(x, 0.6), 0.08, 1e-12);

  const Terrain st = makeTerrain("stairs:h=0.06,lengths=0.4/0.2/0.1", kFront);
  EXPECT_NEAR(st.heightAt(kFront + 0.7, 0), 0.06, 1e-12);
  EXPECT_NEAR(st.heightAt(kFront + 1.0, 0), 0.12, 1e-12);
  EXPECT_NEAR(st.heightAt(kFront + 1.15, 0), 0.18, 1e-12);
  EXPECT_NEAR(st.heightAt(kFront + 2.0, 0), 0.18, 1e-12);

  const Terrain ramp = makeTerrain("ramp:h=0.11,length=0.3,d=0.5", kFront);
  EXPECT_NEAR(ramp.heightAt(kFront + 0.35, 0), 0.11 / 2, 1e-9);
  EXPECT_NEAR(ramp.heightAt(kFront + 0.19, 0), 0.0, 1e-12);
  EXPECT_NEAR(ramp.heightAt(kFront + 0.6, 0), 0.11, 1e-12);
  EXPECT_NEAR(ramp.faceX, kFront + 0.2, 1e-12);

  // The carpet: the drape rises from the floor `run` ahead of the box face to its top
  // edge; box and drape carry the carpet's friction, the ground keeps the model's.
  const Terrain carpet = makeTerrain("carpet:h=0.11,run=0.06,d=0.5,friction=1.2", kFront);
  EXPECT_NEAR(carpet.heightAt(kFront + 0.47, 0), 0.11 / 2, 1e-9);
  EXPECT_NEAR(carpet.heightAt(kFront + 0.43, 0), 0.0, 1e-12);
  EXPECT_NEAR(carpet.heightAt(kFront + 0.6, 0), 0.11, 1e-12);
  EXPECT_NEAR(carpet.faceX, kFront + 0.44, 1e-12);
  ASSERT_EQ(carpet.surfaceCount(), 3);
  EXPECT_EQ(carpet.friction(0, 0.9), 0.9);
  EXPECT_EQ(carpet.friction(1, 0.9), 1.2);
  EXPECT_EQ(carpet.friction(2, 0.9), 1.2);
  const Terrain bare = makeTerrain("carpet:h=0.11,run=0", kFront);  // a carpet-covered step
  EXPECT_EQ(bare.surfaceCount(), 2);
  EXPECT_NEAR(bare.faceX, kFront + 0.5, 1e-12);
  EXPECT_EQ(bare.friction(1, 0.9), 1.0);  // the default carpet friction
  EXPECT_EQ(makeTerrain("step:h=0.08", kFront).friction(1, 0.9), 0.9);
}

TEST(Obstacles, BadCarpetSpecsAreRefused) {
  EXPECT_NE(errorOf("carpet:h=0.11,run=0.6,d=0.5").find("d must be at least run"), std::string::npos);
  EXPECT_NE(errorOf("carpet:h=0.11,run=-0.01").find("run=-0.01 out of range"), std::string::npos);
  EXPECT_NE(errorOf("carpet:h=0.11,friction=0").find("friction=0 out of range"), std::string::npos);
  EXPECT_NE(errorOf("carpet:run=0.06").find("missing key 'h'"), std::string::npos);
  EXPECT_NE(errorOf("carpet:h=0.11,slope=3").find("unknown key 'slope'"), std::string::npos);
}

TEST(Obstacles, BadSpecsAreRefusedWithTheirReason) {
  EXPECT_NE(errorOf("cliff:h=0.1").find("unknown obstacle 'cliff'"), std::string::npos);
  EXPECT_NE(errorOf("step:h=0.08,x=1").find("unknown key 'x'"), std::string::npos);
  EXPECT_NE(errorOf("step:d=0.5").find("missing key 'h'"), std::string::npos);
  EXPECT_NE(errorOf("step:h=-0.08").find("out of range"), std::string::npos);
  EXPECT_NE(errorOf("step:h=2").find("out of range"), std::string::npos);
  EXPECT_NE(errorOf("step:h=abc").find("not a number"), std::string::npos);
  EXPECT_NE(errorOf("step:h=0.08,h=0.1").find("given twice"), std::string::npos);
  EXPECT_NE(errorOf("step:h").find("key=value"), std::string::npos);
  EXPECT_NE(errorOf("valley:h=0.05,centre=0.08").find("lower"), std::string::npos);
  EXPECT_NE(errorOf("stairs:h=0.06,lengths=0.4/x").find("not a number"), std::string::npos);
  EXPECT_NE(errorOf("hetero:left=0,right=0").find("> 0"), std::string::npos);
  EXPECT_NE(errorOf("none:h=1").find("unknown key"), std::string::npos);
}

TEST(Obstacles, SphereBoxGeometry) {
  const Terrain t = makeTerrain("step:h=0.1,d=0", 0.0);
  Penetration p;
  // On top, 2 mm deep: normal up.
  ASSERT_TRUE(t.penetration(1, Vec3(0.5, 0, 0.1 + 0.008), 0.01, p));
  EXPECT_NEAR(p.depth, 0.002, 1e-12);
  EXPECT_NEAR(p.normal[2], 1.0, 1e-12);
  // Against the front face: normal backwards.
  ASSERT_TRUE(t.penetration(1, Vec3(-0.009, 0, 0.05), 0.01, p));
  EXPECT_NEAR(p.normal[0], -1.0, 1e-12);
  EXPECT_NEAR(p.depth, 0.001, 1e-12);
  // Over the edge: normal along the diagonal.
  ASSERT_TRUE(t.penetration(1, Vec3(-0.005, 0, 0.105), 0.01, p));
  EXPECT_NEAR(p.normal[0], -std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(p.normal[2], std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(p.depth, 0.01 - std::sqrt(2) * 0.005, 1e-12);
  // Centre inside the box: pushed out of the nearest face with depth beyond the radius.
  ASSERT_TRUE(t.penetration(1, Vec3(0.5, 0, 0.095), 0.01, p));
  EXPECT_NEAR(p.normal[2], 1.0, 1e-12);
  EXPECT_NEAR(p.depth, 0.015, 1e-12);
  EXPECT_FALSE(t.penetration(1, Vec3(-0.02, 0, 0.05), 0.01, p));
  // Ground.
  ASSERT_TRUE(t.penetration(0, Vec3(-1, 0, 0.009), 0.01, p));
  EXPECT_NEAR(p.depth, 0.001, 1e-12);
}

TEST(Obstacles, RayCasts) {
  const Terrain t = makeTerrain("step:h=0.1,d=0.3", 0.0);
  EXPECT_NEAR(t.rayCast(Vec3(0, 0, 0.05), Vec3(1, 0, 0), 0.4), 0.3, 1e-12);
  EXPECT_NEAR(t.rayCast(Vec3(0, 0, 0.15), Vec3(1, 0, 0), 0.4), 0.4, 1e-12);  // passes over
  EXPECT_NEAR(t.rayCast(Vec3(0, 0, 0.05), Vec3(0, 0, -1), 0.4), 0.05, 1e-12);  // ground
  const Vec3 d = Vec3(std::cos(0.3), std::sin(0.3), 0);
  EXPECT_NEAR(t.rayCast(Vec3(0, 0, 0.05), d, 0.4), 0.3 / std::cos(0.3), 1e-12);
}
