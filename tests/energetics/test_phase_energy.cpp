// A trial's energy split by phase (energetics/PhaseEnergy.h): random periods of random
// per-motor currents, the phases' energies against the accumulator's totals and against
// sums made here over the motors of each leg pair and joint group.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "energetics/PhaseEnergy.h"

using namespace amos;
using namespace amos::energetics;

namespace {

StepRecord randomStep(std::mt19937& rng, double dt) {
  std::uniform_real_distribution<double> I(0.0, 2.0);
  StepRecord r;
  r.dt_s = dt;
  for (int m = 0; m < kMotors; ++m) r.bus_current_a += r.supply_current_a[m] = I(rng);
  return r;
}

}  // namespace

TEST(PhaseEnergy, PhasesAddUpToTheTrialsEnergyPerMotorPairAndGroup) {
  std::mt19937 rng(5);
  EnergyAccumulator acc(5.0);
  PhaseEnergySplit split;
  split.start(0.0, acc);
  const std::vector<std::pair<std::string, int>> plan = {{"approach", 40}, {"front_legs_on", 13}, {"trunk_over", 7},
                                                         {"hind_legs_up", 21}, {"walking_on", 9}};
  const double period = 1.0 / 27;
  std::vector<std::array<double, kMotors>> expected;  // per phase, per motor, summed here
  double t = 0;
  for (const auto& [name, periods] : plan) {
    expected.push_back({});
    for (int k = 0; k < periods; ++k) {
      for (int step = 0; step < 25; ++step) {  // physics steps of uneven length
        const StepRecord r = randomStep(rng, period / 25 * (step % 2 ? 1.2 : 0.8));
        acc.addModelStep(r);
        for (int m = 0; m < kMotors; ++m) expected.back()[m] += 5.0 * r.supply_current_a[m] * r.dt_s;
      }
      t += period;
      split.addPeriod(name, t, acc);
    }
  }
  const std::vector<PhaseEnergy>& ps = split.phases();
  ASSERT_EQ(ps.size(), plan.size());
  double sum = 0, tPrev = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const PhaseEnergy& p = ps[i];
    EXPECT_EQ(p.name, plan[i].first);
    EXPECT_EQ(p.periods, plan[i].second);
    EXPECT_DOUBLE_EQ(p.t_start_s, tPrev);  // contiguous
    EXPECT_NEAR(p.duration_s(), plan[i].second * period, 1e-12);
    tPrev = p.t_end_s;
    sum += p.energy_ws;
    double motors = 0;
    for (int m = 0; m < kMotors; ++m) {
      EXPECT_NEAR(p.energy_by_motor_ws[m], expected[i][m], 1e-9 * p.energy_ws) << p.name << " motor " << m;
      motors += expected[i][m];
    }
    EXPECT_NEAR(p.energy_ws, motors, 1e-9 * p.energy_ws);
    EXPECT_NEAR(p.meanPower_w(), p.energy_ws / p.duration_s(), 1e-9);
    // Pairs: the legs' TC, CTr, FTi (motors m with m % 6 = leg, leg % 3 = pair); groups by m / 6.
    const auto pairs = p.energyByPair();
    const auto groups = p.energyByGroup();
    for (int pair = 0; pair < kLegPairs; ++pair) {
      double e = 0;
      for (int m = 0; m < 18; ++m)
        if (m % 6 % 3 == pair) e += expected[i][m];
      EXPECT_NEAR(pairs[pair], e, 1e-9 * p.energy_ws) << legPairName(pair);
    }
    for (int g = 0; g < kJointGroups; ++g) {
      double e = 0;
      for (int m = 0; m < kMotors; ++m)
        if (std::min(m / 6, 3) == g) e += expected[i][m];
      EXPECT_NEAR(groups[g], e, 1e-9 * p.energy_ws) << jointGroupName(g);
    }
    EXPECT_NEAR(pairs[0] + pairs[1] + pairs[2] + groups[3], p.energy_ws, 1e-9 * p.energy_ws);  // + the BJ: all
  }
  EXPECT_NEAR(sum, acc.energy(), 1e-12 * acc.energy());  // the phases are the trial, to rounding
  EXPECT_NEAR(tPrev, t, 1e-12);
  const nlohmann::json j = toJson(ps);
  ASSERT_EQ(j.size(), ps.size());
  EXPECT_EQ(j[2]["name"], "trunk_over");
  EXPECT_EQ(j[2]["control_periods"], 7);
  EXPECT_DOUBLE_EQ(j[2]["energy_by_pair_ws"]["middle"].get<double>(), ps[2].energyByPair()[1]);
  EXPECT_DOUBLE_EQ(j[2]["energy_by_group_ws"]["BJ"].get<double>(), ps[2].energyByGroup()[3]);
}

TEST(PhaseEnergy, APhasePassedWithinAPeriodHasNoTimeAndNoPower) {
  EnergyAccumulator acc(5.0);
  PhaseEnergySplit split;
  split.start(2.0, acc);
  std::mt19937 rng(1);
  acc.addModelStep(randomStep(rng, 0.1));
  split.addPeriod("approach", 2.1, acc);
  split.enter("front_legs_on");  // the next period shows the trunk already over
  acc.addModelStep(randomStep(rng, 0.1));
  split.addPeriod("trunk_over", 2.2, acc);
  const auto& ps = split.phases();
  ASSERT_EQ(ps.size(), 3u);
  EXPECT_EQ(ps[1].name, "front_legs_on");
  EXPECT_EQ(ps[1].periods, 0);
  EXPECT_DOUBLE_EQ(ps[1].t_start_s, 2.1);
  EXPECT_DOUBLE_EQ(ps[1].duration_s(), 0.0);
  EXPECT_DOUBLE_EQ(ps[1].energy_ws, 0.0);
  EXPECT_TRUE(std::isnan(ps[1].meanPower_w()));
  EXPECT_TRUE(toJson(ps)[1]["mean_power_w"].is_null());
  EXPECT_NEAR(ps[0].energy_ws + ps[2].energy_ws, acc.energy(), 1e-12);
}

TEST(PhaseEnergy, PhasesOnlyAdvanceAndTimeMustIncrease) {
  EnergyAccumulator acc(5.0);
  PhaseEnergySplit split;
  split.start(0.0, acc);
  split.addPeriod("approach", 0.1, acc);
  split.addPeriod("front_legs_on", 0.2, acc);
  try {
    split.addPeriod("approach", 0.3, acc);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("phase 'approach' again after 'front_legs_on'"), std::string::npos) << e.what();
  }
  try {
    split.addPeriod("front_legs_on", 0.2, acc);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not after"), std::string::npos) << e.what();
  }
}
