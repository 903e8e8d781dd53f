// The phases of a climb (world/ClimbPhases.h) on synthetic trajectories: a robot walking at
// constant speed over a step, its feet on the floor or on the top as their x says; every
// boundary is computed here from the geometry, not read from the tracker.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "world/ClimbPhases.h"

using namespace amos::world;

namespace {

// A walker: trunk centre at x0 + v*row, front tip 0.3 m ahead of it, rear end 0.2 m behind,
// feet of pair p at the trunk centre + offset[p] (front, middle, hind), on the top (z = h + r)
// beyond the face and on the floor (z = r) before it.
struct Walker {
  double x0 = 0, v = 0.01, h = 0.1, r = 0.015, face = 1.0;
  double offset[3] = {0.17, 0.02, -0.16};
  ClimbFrame at(int row) const {
    const double x = x0 + v * row;
    ClimbFrame f;
    f.front_tip_x = x + 0.3, f.rear_end_x = x - 0.2;
    for (int leg = 0; leg < 6; ++leg) {
      const double fx = x + offset[leg % 3];
      f.foot[leg] = {fx, leg >= 3 ? 0.1 : -0.1, fx > face ? h + r : r};
    }
    return f;
  }
  ClimbSite site() const { return {true, face, h, r}; }
  // The first row at which x0 + v*row + d exceeds (or reaches, `reach`) a: the boundaries.
  int firstRow(double a, double d, bool reach) const {
    int row = 0;
    while (reach ? x0 + v * row + d < a : x0 + v * row + d <= a) ++row;
    return row;
  }
};

std::vector<ClimbPhase> track(const Walker& w, int rows) {
  ClimbPhaseTracker t(w.site());
  std::vector<ClimbPhase> out;
  for (int r = 0; r < rows; ++r) out.push_back(t.update(w.at(r)));
  return out;
}

int firstOf(const std::vector<ClimbPhase>& ps, ClimbPhase p) {
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps[i] == p) return static_cast<int>(i);
  return -1;
}

}  // namespace

TEST(ClimbPhases, SyntheticClimbPassesEveryPhaseInOrderAtItsBoundary) {
  const Walker w;
  const std::vector<ClimbPhase> ps = track(w, 200);
  // approach ends when the front tip is 12 cm before the face; each pair is up when its
  // feet are 2 cm beyond the face (the top is above 0.6 h there).
  const int front = w.firstRow(w.face - 0.12, 0.3, true);
  const int trunk = w.firstRow(w.face + 0.02, w.offset[0], false);
  const int hind = w.firstRow(w.face + 0.02, w.offset[1], false);
  const int on = w.firstRow(w.face + 0.02, w.offset[2], false);
  ASSERT_LT(front, trunk);
  ASSERT_LT(hind, on);
  ASSERT_LT(on, 200);
  EXPECT_EQ(firstOf(ps, ClimbPhase::Approach), 0);
  EXPECT_EQ(firstOf(ps, ClimbPhase::FrontLegsOn), front);
  EXPECT_EQ(firstOf(ps, ClimbPhase::TrunkOver), trunk);
  EXPECT_EQ(firstOf(ps, ClimbPhase::HindLegsUp), hind);
  EXPECT_EQ(firstOf(ps, ClimbPhase::WalkingOn), on);
  EXPECT_EQ(firstOf(ps, ClimbPhase::Walking), -1);
  for (std::size_t i = 1; i < ps.size(); ++i) EXPECT_GE(static_cast<int>(ps[i]), static_cast<int>(ps[i - 1])) << i;
}

TEST(ClimbPhases, PhasesNeverGoBackAndAStopMeansTheRestIsNotReached) {
  Walker w;
  ClimbPhaseTracker t(w.site());
  for (int r = 0; r < 100; ++r) t.update(w.at(r));  // front feet up, the middle ones 1 cm beyond the face
  ASSERT_EQ(t.phase(), ClimbPhase::TrunkOver);
  // Pushed back from the face (a slip): the phase stays, the middle legs never get up.
  for (int r = 100; r > 0; --r) EXPECT_EQ(t.update(w.at(r)), ClimbPhase::TrunkOver);
}

TEST(ClimbPhases, FeetHighButShortOfTheFaceOrBeyondItOnTheFloorAreNotUp) {
  const ClimbSite s{true, 1.0, 0.1, 0.015};
  ClimbFrame f;
  for (int leg = 0; leg < 6; ++leg) f.foot[leg] = {1.05, 0, 0.1 + 0.015};
  EXPECT_TRUE(pairOnTop(f, s, 0));
  f.foot[3] = {1.01, 0, 0.2};  // the left front foot lifted, but only 1 cm beyond the face
  EXPECT_FALSE(pairOnTop(f, s, 0));
  f.foot[3] = {1.05, 0, 0.06 + 0.015};  // beyond, at 0.6 h exactly: not above it
  EXPECT_FALSE(pairOnTop(f, s, 0));
  EXPECT_TRUE(pairOnTop(f, s, 1));  // the other pairs are up
}

TEST(ClimbPhases, ABigStepPassesSeveralBoundariesInOneFrame) {
  Walker w;
  w.x0 = 0.5, w.v = 0.7;  // row 0: the front tip 8 cm short of the approach's end; row 1: every foot up
  const std::vector<ClimbPhase> ps = track(w, 3);
  EXPECT_EQ(ps[0], ClimbPhase::Approach);
  EXPECT_EQ(ps[1], ClimbPhase::WalkingOn);
}

TEST(ClimbPhases, NoObstacleIsWalkingThroughout) {
  Walker w;
  ClimbSite s = w.site();
  s.obstacle = false;
  ClimbPhaseTracker t(s);
  for (int r = 0; r < 200; ++r) EXPECT_EQ(t.update(w.at(r)), ClimbPhase::Walking);
  s.obstacle = true, s.face_x = std::nan("");  // a profile without a face
  EXPECT_EQ(ClimbPhaseTracker(s).phase(), ClimbPhase::Walking);
}

TEST(ClimbPhases, NamesRoundTripAndAnUnknownOneListsTheValidNames) {
  for (int i = 0; i < kClimbPhases; ++i)
    EXPECT_EQ(static_cast<int>(climbPhaseFromName(climbPhaseName(static_cast<ClimbPhase>(i)))), i);
  try {
    climbPhaseFromName("lean");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'lean'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("approach, front_legs_on, trunk_over, hind_legs_up, walking_on, walking"),
              std::string::npos);
  }
}

TEST(ClimbPhases, LandmarksFollowTheBodiesPoses) {
  // The front segment yawed by 90 degrees: its tip lies along +y, not +x.
  const double s = std::sqrt(0.5);
  std::map<std::string, BodyFrame> poses;
  BodyFrame yawed;
  yawed.p = {1, 2, 0.1}, yawed.qw = s, yawed.qz = s;
  poses["front"] = yawed;
  BodyFrame level;
  level.p = {0.5, 0, 0.1};
  poses["rear"] = level;
  for (const char* leg : {"R0", "R1", "R2", "L0", "L1", "L2"}) poses[std::string(leg) + "_tibia"] = level;
  const ClimbGeometry g{0.4, 0.12, 0.13, 0.015};
  const ClimbFrame f = climbFrame([&](const std::string& b) { return poses.at(b); }, g);
  EXPECT_NEAR(f.front_tip_x, 1.0, 1e-12);  // (0.12, 0, 0) turned onto +y
  EXPECT_NEAR(f.rear_end_x, 0.3, 1e-12);
  EXPECT_NEAR(f.foot[0][1], -0.13, 1e-12);  // right feet along the tibia's -y, left along +y
  EXPECT_NEAR(f.foot[3][1], 0.13, 1e-12);
  EXPECT_THROW(climbFrame([&](const std::string& b) { return poses.at(b + "x"); }, g), std::out_of_range);
}
