// Reproduces loco_c*.csv: the original locomotion network (CPG, PCPG, PSN, VRN, motor
// neurons, delay lines, mapping, reflexes) on flat ground, all feet in contact.
#include <gtest/gtest.h>

#include <map>

#include "Harness.h"
#include "VectorData.h"

using namespace amos::control;
using namespace amos::control::test;

namespace {

constexpr double kTol = 1e-9;

// Value of a reference column in the controller state after a step.
double signal(const ControllerState& s, const std::string& col) {
  if (col == "cpg0") return s.cpg.net.out(0);
  if (col == "cpg1") return s.cpg.net.out(1);
  if (col == "pcpg0") return s.pcpg.ch[0].out;
  if (col == "pcpg1") return s.pcpg.ch[1].out;
  if (col == "psn10") return s.psn.n10();
  if (col == "psn11") return s.psn.n11();
  if (col == "vrnL") return s.vrn_left.output();
  if (col == "vrnR") return s.vrn_right.output();
  for (int m = 0; m < amos::kMotors; ++m) {
    const std::string n = amos::motorName(m);
    if (col == "mn_" + n) return s.mn.out(m);
    if (col == "pre_" + n) return s.pre[m];
    if (col == n) return s.cmd.cmd[m];
  }
  for (int leg = 0; leg < amos::kLegs; ++leg) {
    const std::string side = amos::isLeftLeg(leg) ? "L" : "R";
    const std::string pair = std::to_string(amos::legPair(leg));
    if (col == "acc_C" + side + pair) return s.acc_error[leg];
    if (col == "tcerr_T" + side + pair) return s.tc_error[leg];
  }
  throw std::runtime_error("unknown column " + col);
}

std::map<std::string, Deviation> compare(const std::string& c) {
  const Table t = loadTable("loco_c" + c + ".csv");
  const ControllerConfig cfg = ControllerConfig::original(std::stod(c));
  ControllerState s = makeState(cfg);
  std::map<std::string, Deviation> dev;
  size_t next = 0;
  for (long k = 0; k < 1000 && next < t.rows.size(); ++k) {
    stepOriginal(cfg, s, flatGround());
    if (t.rows[next][0] != k) continue;
    for (size_t j = 1; j < t.header.size(); ++j)
      dev[t.header[j]].add(signal(s, t.header[j]), t.rows[next][j], k, kTol);
    ++next;
  }
  EXPECT_EQ(next, t.rows.size()) << "not all reference rows were reached";
  return dev;
}

}  // namespace

class LocoVectors : public ::testing::TestWithParam<const char*> {};

TEST_P(LocoVectors, MatchesOriginalStepByStep) {
  const auto dev = compare(GetParam());
  EXPECT_GE(dev.size(), 27u);
  for (const auto& [col, d] : dev)
    EXPECT_LT(d.first_bad, 0) << col << " deviates (max " << d.max << ") from row " << d.first_bad;
}

INSTANTIATE_TEST_SUITE_P(Gaits, LocoVectors,
                         ::testing::Values("0.03", "0.06", "0.09", "0.12", "0.15", "0.18"));

// Stronger than the 1e-9 requirement: with the original's summation order every value
// (all 77 columns for c = 0.03) is reproduced bit for bit.
TEST(LocoVectorsBitExact, WaveGaitAllColumns) {
  const auto dev = compare("0.03");
  EXPECT_EQ(dev.size(), 77u);
  for (const auto& [col, d] : dev) EXPECT_EQ(d.max, 0.0) << col;
}
