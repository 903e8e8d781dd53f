// Table 1 leaves failed trials out of its means and tests and says so (issue #34), in-process.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "reports/sections/EnergyTable.h"

using namespace amos::reports;

namespace {

Record trial(const std::string& outcome, double omega, double energy) {
  Record r;
  r.experiment = "energy", r.kind = "trial", r.outcome = outcome;
  r.key = "omega=" + std::to_string(omega) + "/" + std::to_string(energy);
  r.j = {{"experiment", "energy"}, {"kind", "trial"}, {"outcome", outcome}, {"energy_ws", energy},
         {"specific_resistance", energy / 56.9},
         {"params", {{"h_m", 0.11}, {"gait", "wave"}, {"config", "omega"}, {"omega", omega}, {"obstacle", "carpet:h=0.11"}}}};
  return r;
}

}  // namespace

// Issue #34: a trial that did not walk the 1 m (a quick run's lane exit gave ε = 368) is left
// out of Table 1's means and tests and said so; n still counts it.
TEST(EnergyTable, FailedTrialsLeftOutAndCounted) {
  Inputs in;
  in.results.emplace_back();
  in.results[0].records.push_back(trial("success", 0.1, 2400));
  in.results[0].records.push_back(trial("success", 0.1, 2500));
  Record lane = trial("left-lane", 0.1, 300);
  lane.j["specific_resistance"] = 368.0;
  in.results[0].records.push_back(lane);
  const EnergyTable e = energyTable(in);
  ASSERT_EQ(e.md.rows.size(), 1u);
  EXPECT_EQ(e.md.rows[0][1], "3");  // n: every trial
  EXPECT_EQ(e.md.rows[0][2], "2");  // the successes, behind the means
  EXPECT_EQ(e.md.rows[0][3], "2450.0 ± 70.7");
  EXPECT_EQ(e.md.rows[0][4].find("368"), std::string::npos);
  EXPECT_NE(e.failed.find("1 of 3 at ω = 0.1 (left-lane)"), std::string::npos) << e.failed;
  ASSERT_EQ(e.samples.size(), 1u);
  EXPECT_EQ(e.samples[0].second[0].size(), 2u);
  EXPECT_NE(e.failedRemark().find("Left out"), std::string::npos);
}
