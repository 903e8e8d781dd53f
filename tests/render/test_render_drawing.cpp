// The drawing of amos render and the report's climbing section, in-process (no gnuplot): the
// obstacles' side profiles and footprints and the phases of a climb.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "render/Climb.h"
#include "render/ClimbPhases.h"

using namespace amos::reports;

TEST(ClimbProfile, ArenaTerracesAheadAndBehindAsTheModelBuildsThem) {
  const ObstacleProfile p = obstacleProfile("arena:h=0.05,d=0.75,levels=3", 0.215);
  ASSERT_TRUE(p.known);
  ASSERT_EQ(p.polygons.size(), 6u);
  EXPECT_NEAR(p.face_x, 0.965, 1e-12);
  EXPECT_NEAR(p.height, 0.05, 1e-12);
  double top = 0, far = 0;
  for (const auto& poly : p.polygons)
    for (const auto& [x, z] : poly.pts) top = std::max(top, z), far = std::max(far, x);
  EXPECT_NEAR(top, 0.15, 1e-12);             // three levels of 5 cm
  EXPECT_NEAR(far, 0.965 + 2.0 + 10.0, 1e-9);  // the last level is the 10 m plateau
}

// The phase of a row is the last phase begun at or before it (world/ClimbPhases.h's names).
TEST(ClimbPhase, FollowsTheInstantsOfTheClimb) {
  ClimbInstants c;
  EXPECT_EQ(climbPhase(c, 0), "walking");  // no obstacle
  c.obstacle = true;
  c.start[0] = 0;
  EXPECT_EQ(climbPhase(c, 50), "approach");  // never came near the face
  c.start[1] = 10, c.start[2] = 20, c.start[3] = 30, c.start[4] = 40;
  const std::vector<std::pair<std::size_t, std::string>> expect = {
      {0, "approach"},    {9, "approach"},      {10, "front_legs_on"}, {19, "front_legs_on"}, {20, "trunk_over"},
      {29, "trunk_over"}, {30, "hind_legs_up"}, {39, "hind_legs_up"},  {40, "walking_on"},    {99, "walking_on"}};
  for (const auto& [row, phase] : expect) EXPECT_EQ(climbPhase(c, row), phase) << row;
  c.start[4] = ClimbInstants::kNever;
  EXPECT_EQ(climbPhase(c, 99), "hind_legs_up");
  c.start[2] = c.start[3] = ClimbInstants::kNever;
  EXPECT_EQ(climbPhase(c, 99), "front_legs_on");
}

TEST(ClimbProfile, PlanFootprintsCoverTheLane) {
  const ObstacleProfile step = obstacleProfile("step:h=0.1,d=0.5,length=2", 0.215);
  ASSERT_EQ(step.plan.size(), 1u);
  EXPECT_DOUBLE_EQ(step.plan[0].pts[0].first, 0.715);
  EXPECT_DOUBLE_EQ(step.plan[0].pts[2].first, 2.715);
  EXPECT_DOUBLE_EQ(step.plan[0].pts[0].second, -1.0);
  EXPECT_DOUBLE_EQ(step.plan[0].pts[1].second, 1.0);
  const ObstacleProfile carpet = obstacleProfile("carpet:h=0.11,run=0.06", 0.215);
  ASSERT_EQ(carpet.plan.size(), 2u);
  EXPECT_TRUE(carpet.plan[0].secondary);  // the drape, lighter
  const ObstacleProfile hetero = obstacleProfile("hetero:left=0.05,right=0.1", 0.215);
  ASSERT_EQ(hetero.plan.size(), 2u);
  EXPECT_DOUBLE_EQ(hetero.plan[0].pts[0].second, 0.0);  // left half: y from 0 to 1
  EXPECT_DOUBLE_EQ(hetero.plan[0].pts[1].second, 1.0);
}
