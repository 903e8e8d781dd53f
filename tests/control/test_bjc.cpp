// BJC: reproduces bjc.csv with the original-code network, and checks the paper
// network's hierarchy and its documented differences.
#include <gtest/gtest.h>

#include "Harness.h"
#include "VectorData.h"

using namespace amos::control;
using namespace amos::control::test;

namespace {

// Segments of bjc.csv: warm-up, US triangle, rest, front feet off, normal.
double triangleUs(long row) {
  if (row < 100 || row >= 400) return 0.0;
  const long j = row - 100;
  return 1 - std::abs(j - 150) / 150.0;
}
bool frontFeetOff(long row) { return row >= 500 && row < 550; }

// Runs the full controller; the learner output is injected as in the vectors: the
// learners' delay lines are filled with us/2 before each step, so that the BJC input
// 2*delayed = us exactly.
std::vector<ControllerState> runScenario(BjcVariant variant, long rows = 1000) {
  ControllerConfig cfg = ControllerConfig::original();
  cfg.bjc_variant = variant;
  ControllerState s = makeState(cfg);
  std::vector<ControllerState> trace;
  for (long k = 0; k < rows; ++k) {
    OriginalSensors in = flatGround();
    if (frontFeetOff(k)) in.fs[amos::R0] = in.fs[amos::L0] = 0.0;
    for (auto& l : s.ico) std::fill(l.delay.buffer.begin(), l.delay.buffer.end(), triangleUs(k) / 2);
    stepOriginal(cfg, s, in);
    trace.push_back(s);
  }
  return trace;
}

}  // namespace

TEST(BjcVectors, OriginalCodeNetworkReproducesBjcCsv) {
  const Table t = loadTable("bjc.csv");
  const auto trace = runScenario(BjcVariant::OriginalCode);
  for (const auto& row : t.rows) {
    const long k = static_cast<long>(row[0]);
    const ControllerState& s = trace[k];
    ASSERT_EQ(triangleUs(k), row[t.col("us_learner_in")]) << k;
    ASSERT_EQ(frontFeetOff(k) ? 0.0 : 1.0, row[t.col("raw_R0_fs")]) << k;
    for (int i = 0; i < 4; ++i)
      EXPECT_EQ(s.bjc_net_in[i], row[t.col("bjc_in" + std::to_string(i))]) << "row " << k << " in" << i;
    for (int i = 0; i < 7; ++i)
      EXPECT_EQ(s.bjc.net.out(i), row[t.col("bj_out" + std::to_string(i))]) << "row " << k << " o" << i;
    EXPECT_EQ(s.cmd.cmd[18], row[t.col("BJ")]) << k;
  }
  // Facts quoted by the vectors' README.
  EXPECT_NEAR(trace[549].cmd.cmd[18], -0.699, 1e-3);
  EXPECT_NEAR(trace[556].cmd.cmd[18], -0.7455, 1e-4);
}

TEST(BjcVectors, PaperNetworkDiffersOnlyInNormalizing) {
  // Same scenario with the paper's network: identical up to the flexion (SU is silent,
  // middle feet are on the ground), then the normalizing neuron NU, which the code's
  // wiring can never fire, brings the BJ back faster.
  const auto code = runScenario(BjcVariant::OriginalCode);
  const auto paper = runScenario(BjcVariant::Paper);
  for (long k = 0; k < 500; ++k) ASSERT_EQ(paper[k].cmd.cmd[18], code[k].cmd.cmd[18]) << k;
  bool nuFired = false;
  for (long k = 500; k < 1000; ++k) nuFired = nuFired || paper[k].bjc.net.out(2) == 1.0;
  EXPECT_TRUE(nuFired);
  for (long k = 0; k < 1000; ++k) ASSERT_EQ(code[k].bjc.net.out(2), 0.0) << k;
  // Back within +-0.1 sooner (it overshoots a little, then ND pulls it back), and both
  // settle at the normal position.
  auto settled = [](const std::vector<ControllerState>& t) {
    for (long k = 550; k < 1000; ++k)
      if (std::abs(t[k].cmd.cmd[18]) < 0.1) return k;
    return 1000L;
  };
  EXPECT_LT(settled(paper) + 20, settled(code));
  EXPECT_LT(std::abs(paper[800].cmd.cmd[18]), 1e-3);
  EXPECT_LT(std::abs(code[800].cmd.cmd[18]), 1e-3);
}

TEST(BjcHierarchy, LeaningSuppressesFlexion) {
  Bjc b(BjcVariant::Paper);
  BjcInputs in;
  in.up = 0.5;  // leaning active (one step ahead: inhibition arrives one step later)
  b.step(in);
  in.front_fs = 1.0;  // both front feet in the air
  for (int k = 0; k < 20; ++k) b.step(in);
  EXPECT_EQ(b.net.out(1), 0.0);  // SD inhibited
  EXPECT_EQ(b.net.out(5), 0.0);  // no flexion reached the post-processing
  in.up = 0.0;
  for (int k = 0; k < 20; ++k) b.step(in);
  EXPECT_EQ(b.net.out(1), 1.0);  // SD free once UP is silent
  EXPECT_LT(b.output(), 0.0);    // bends the front segment down
}

TEST(BjcHierarchy, FlexionSuppressesNormalizing) {
  Bjc b(BjcVariant::Paper);
  BjcInputs in;
  in.front_fs = 1.0;
  for (int k = 0; k < 200; ++k) {
    b.step(in);
    EXPECT_EQ(b.net.out(2), 0.0) << k;  // NU silent although the BJ is bent down
  }
  ASSERT_LT(b.output(), -0.1);
  in.front_fs = -1.0;  // contact again: normalizing takes over
  bool fired = false;
  for (int k = 0; k < 50; ++k) {
    b.step(in);
    fired = fired || b.net.out(2) == 1.0;
  }
  EXPECT_TRUE(fired);
}

TEST(BjcHierarchy, MiddleFeetOffBendsUpOnlyInPaperNetwork) {
  BjcInputs in;
  in.middle_fs = 1.0;
  Bjc paper(BjcVariant::Paper), code(BjcVariant::OriginalCode);
  for (int k = 0; k < 60; ++k) {
    paper.step(in);
    code.step(in);
  }
  EXPECT_EQ(paper.net.out(7), 1.0);
  EXPECT_GT(paper.output(), 0.0);
  EXPECT_EQ(code.output(), 0.0);
}
