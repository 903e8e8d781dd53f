// The frames of amos render (render/Animation.h, planFrames): a trial too long for the cap at
// the default speed plays at the smallest whole speed that fits; a given speed is kept and a
// plan over the cap refused.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "render/Animation.h"

using namespace amos::reports;

namespace {

// A time series with only time_s, one row per 0.1 s control period from 0 to last_s.
CsvTable series(double last_s) {
  CsvTable t;
  t.path = "timeseries.csv";
  t.header = {"time_s"};
  t.col["time_s"] = 0;
  for (int k = 0; k * 0.1 <= last_s + 1e-9; ++k) t.rows.push_back({k * 0.1});
  return t;
}

}  // namespace

TEST(FramePlan, TheDefaultSpeedRisesToFitTheCap) {
  AnimationOptions o;  // 10 fps, speed 1
  o.fit_cap = true;
  const FramePlan p = planFrames(series(179.9), o);  // the README's 180 s trial: 1799 frames at x1
  EXPECT_DOUBLE_EQ(p.speed, 2);
  EXPECT_EQ(p.times.size(), 900u);
  ASSERT_EQ(p.notices.size(), 1u);
  EXPECT_NE(p.notices[0].find("speed x2"), std::string::npos) << p.notices[0];
  EXPECT_NE(p.notices[0].find("1799 at speed x1"), std::string::npos) << p.notices[0];
  EXPECT_DOUBLE_EQ(p.times[1] - p.times[0], 0.2);
}

TEST(FramePlan, WhatFitsKeepsItsSpeed) {
  AnimationOptions o;
  o.fit_cap = true;
  const FramePlan p = planFrames(series(60), o);
  EXPECT_DOUBLE_EQ(p.speed, 1);
  EXPECT_EQ(p.times.size(), 600u);
  EXPECT_TRUE(p.notices.empty());
}

TEST(FramePlan, AGivenSpeedOverTheCapIsRefused) {
  AnimationOptions o;  // fit_cap false: the user's --speed
  EXPECT_THROW(planFrames(series(179.9), o), std::invalid_argument);
  o.speed = 1.5;  // 1199 frames
  EXPECT_EQ(planFrames(series(179.9), o).times.size(), 1199u);
}
