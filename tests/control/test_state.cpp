// ControllerState as a checkpoint (copy / restore, JSON), and rho1 files.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>

#include "Harness.h"
#include "control/StateIO.h"

using namespace amos::control;
using namespace amos::control::test;

namespace {

// Varied inputs: random foot contacts, an obstacle ramp on the US, some IR.
OriginalSensors input(long k) {
  std::mt19937 rng(static_cast<unsigned>(k));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  OriginalSensors s;
  for (int l = 0; l < amos::kLegs; ++l) {
    s.fs[l] = u(rng) < 0.7 ? 1.0 : 0.0;
    s.ir[l] = u(rng) < 0.05 ? 1.0 : 0.0;
    s.angle[l] = u(rng);
  }
  const double us = std::min(1.0, (k % 700) / 600.0);
  s.us = {us, 0.9 * us};
  s.by_ori = 0.05 * std::sin(k * 0.01);
  return s;
}

std::string tmp(const std::string& name) { return ::testing::TempDir() + name; }

ControllerConfig learningConfig() {
  ControllerConfig cfg;
  cfg.ico.mu = 0.1;
  cfg.avoidance.enabled = true;
  return cfg;
}

}  // namespace

TEST(State, CopyIsACheckpoint) {
  const ControllerConfig cfg = learningConfig();
  ControllerState s = makeState(cfg);
  for (long k = 0; k < 900; ++k) stepOriginal(cfg, s, input(k));
  const ControllerState checkpoint = s;
  std::vector<amos::MotorFrame> first;
  for (long k = 900; k < 1600; ++k) first.push_back(stepOriginal(cfg, s, input(k)));
  ASSERT_GT(s.ico[0].rho1, 0.0);  // the run learned: the state really evolved
  s = checkpoint;                 // restore
  for (long k = 900; k < 1600; ++k)
    ASSERT_EQ(stepOriginal(cfg, s, input(k)).cmd, first[k - 900].cmd) << k;

  // The same through the Controller wrapper.
  Controller ctl(cfg);
  ctl.setState(checkpoint);
  EXPECT_EQ(ctl.stepOriginal(input(900)).cmd, first[0].cmd);
  ctl.reset();
  EXPECT_EQ(ctl.state().step, 0);
}

TEST(State, JsonRoundTripResumesBitExactly) {
  const ControllerConfig cfg = learningConfig();
  ControllerState s = makeState(cfg);
  for (long k = 0; k < 1100; ++k) stepOriginal(cfg, s, input(k));
  saveState(tmp("state.json"), s);
  ControllerState r = loadState(tmp("state.json"), cfg);
  for (long k = 1100; k < 1800; ++k)
    ASSERT_EQ(stepOriginal(cfg, r, input(k)).cmd, stepOriginal(cfg, s, input(k)).cmd) << k;
  EXPECT_EQ(r.ico[1].rho1, s.ico[1].rho1);
}

TEST(State, Rho1FileRoundTripAndErrors) {
  saveRho1(tmp("rho1.json"), {0.0123456789012345678, 0.5});
  const Rho1 r = loadRho1(tmp("rho1.json"));
  EXPECT_EQ(r.right, 0.0123456789012345678);
  EXPECT_EQ(r.left, 0.5);

  {
    std::ofstream(tmp("bad1.json")) << R"({"rho1_right": 0.1})";
  }
  try {
    loadRho1(tmp("bad1.json"));
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad1.json"), std::string::npos) << m;
    EXPECT_NE(m.find("rho1_left"), std::string::npos) << m;
  }
  {
    std::ofstream(tmp("bad2.json")) << R"({"rho1_right": "x", "rho1_left": 1})";
  }
  EXPECT_THROW(loadRho1(tmp("bad2.json")), std::runtime_error);
  {
    std::ofstream(tmp("bad3.json")) << "{ not json";
  }
  EXPECT_THROW(loadRho1(tmp("bad3.json")), std::runtime_error);
  EXPECT_THROW(loadRho1(tmp("does_not_exist.json")), std::runtime_error);
}

TEST(State, MalformedStateNamesFileAndField) {
  const ControllerConfig cfg;
  ControllerState s = makeState(cfg);
  saveState(tmp("st.json"), s);
  std::ifstream in(tmp("st.json"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto pos = text.find("\"x1\"");
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, 4, "\"xx\"");  // drop one nested field
  std::ofstream(tmp("st_bad.json")) << text;
  try {
    loadState(tmp("st_bad.json"), cfg);
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("st_bad.json"), std::string::npos) << m;
    EXPECT_NE(m.find(".x1"), std::string::npos) << m;  // e.g. ico_right.x1
  }
  // A state file made for other delay lengths does not fit.
  ControllerConfig other;
  other.us_delay_steps = 50;
  EXPECT_THROW(loadState(tmp("st.json"), other), std::runtime_error);
}
