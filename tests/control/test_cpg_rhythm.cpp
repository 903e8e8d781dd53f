// Fig. 6B's rhythm: measured on our CPG, checked against the period in the original
// controller's reference vectors (tests/data/control/cpg_crossings.csv, from make_data.py).
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "VectorData.h"
#include "control/CpgRhythm.h"

namespace amos::control {
namespace {

// Mean period of cpg0's upward zero crossings of one c in the original controller's
// vectors: cpg_crossings.csv holds the two rows around each crossing after row 300.
double referencePeriod(double c) {
  const test::Table t = test::loadTable("cpg_crossings.csv");
  std::vector<double> x;
  for (size_t i = 0; i + 1 < t.rows.size(); i += 2) {
    if (t.at(i, "c") != c) continue;
    const double a = t.at(i, "cpg0"), b = t.at(i + 1, "cpg0");
    x.push_back(t.at(i, "step") + a / (a - b));
  }
  if (x.size() < 3) throw std::runtime_error("cpg_crossings.csv: fewer than 3 crossings");
  return (x.back() - x.front()) / static_cast<double>(x.size() - 1);
}

TEST(CpgRhythm, PeriodMatchesTheOriginalControllersVectors) {
  for (const char* c : {"0.03", "0.06", "0.09", "0.12", "0.15", "0.18"}) {
    const double ref = referencePeriod(std::stod(c));
    const CpgRhythm r = measureCpgRhythm(std::stod(c));
    EXPECT_NEAR(r.period_steps, ref, 0.002 * ref) << "c = " << c;
    EXPECT_LT(r.period_sd_steps, 0.05) << "c = " << c;  // a limit cycle: every period alike
    EXPECT_GT(r.amplitude, 0.1) << "c = " << c;
  }
}

TEST(CpgRhythm, FrequencyGrowsWithCAndScalesWithTheControlRate) {
  double last = 0;
  for (int k = 1; k <= 19; ++k) {
    const CpgRhythm r = measureCpgRhythm(0.01 * k);
    EXPECT_GT(r.frequencyHz(10), last) << "c = " << 0.01 * k;
    EXPECT_DOUBLE_EQ(r.frequencyHz(27), 2.7 * r.frequencyHz(10));
    last = r.frequencyHz(10);
  }
}

// The step budget grows with the cycles asked for: the slowest c of amos cpg's grid, many cycles.
TEST(CpgRhythm, ManyCyclesOfTheSlowestRhythmFit) {
  const CpgRhythm r = measureCpgRhythm(0.001, 0, 1000);
  EXPECT_EQ(r.cycles, 1000);
  EXPECT_GT(r.period_steps, measureCpgRhythm(0.005).period_steps);
}

TEST(CpgRhythm, RefusesWhatItCannotMeasure) {
  EXPECT_THROW(measureCpgRhythm(0.0), std::invalid_argument);
  EXPECT_THROW(measureCpgRhythm(0.2), std::invalid_argument);
  EXPECT_THROW(measureCpgRhythm(0.03, -1), std::invalid_argument);
  EXPECT_THROW(measureCpgRhythm(0.03, 100, 1), std::invalid_argument);
}

}  // namespace
}  // namespace amos::control
