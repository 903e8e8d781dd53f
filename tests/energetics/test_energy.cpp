#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "energetics/EnergyAccumulator.h"

using namespace amos;
using namespace amos::energetics;

TEST(Energy, ConstantCurrentTraceIntegratesExactly) {
  EnergyAccumulator acc(5.0);
  // Uneven steps: 1000 x 1/27 s plus a few odd ones.
  double T = 0;
  for (int k = 0; k < 1000; ++k) {
    acc.addCurrent(1.0 / 27.0, 2.5);
    T += 1.0 / 27.0;
  }
  for (double dt : {0.013, 0.2, 0.0371}) {
    acc.addCurrent(dt, 2.5);
    T += dt;
  }
  const TrialSummary s = acc.summary(56.9, 1.0);
  EXPECT_NEAR(s.duration_s, T, 1e-12);
  EXPECT_NEAR(s.energy_ws, 5.0 * 2.5 * T, 1e-9);
  EXPECT_NEAR(s.mean_current_a, 2.5, 1e-12);
  EXPECT_NEAR(s.mean_power_w, 12.5, 1e-12);
}

TEST(Energy, SpecificResistanceFormula) {
  // epsilon = U*I/(m g v), v = d/T  ==  P_t/(m g d).
  const double U = 5.0, I = 2.0, T = 80.0, mg = 56.9, d = 1.0;
  EnergyAccumulator acc(U);
  for (int k = 0; k < 80; ++k) acc.addCurrent(1.0, I);
  const TrialSummary s = acc.summary(mg, d);
  const double v = d / T;
  EXPECT_NEAR(s.speed_m_s, v, 1e-15);
  EXPECT_NEAR(s.specific_resistance, U * I / (mg * v), 1e-12);
  EXPECT_NEAR(s.specific_resistance, 800.0 / 56.9, 1e-12);
  EXPECT_NEAR(specificResistance(1342.84, 56.9, 1.0), 23.6, 1e-12);
  EXPECT_NEAR(specificResistance(100.0, 50.0, 0.5), 4.0, 1e-12);
  EXPECT_TRUE(std::isnan(specificResistance(100.0, 56.9, 0.0)));
  EXPECT_THROW(specificResistance(100.0, 0.0, 1.0), std::invalid_argument);
}

TEST(Energy, BreakdownByGroupAndLegAddsUp) {
  StepRecord r;
  r.dt_s = 0.5;
  for (int m = 0; m < kMotors; ++m) r.supply_current_a[m] = 0.1 * (m + 1);
  for (double a : r.supply_current_a) r.bus_current_a += a;
  r.sensor_current_a = r.bus_current_a;
  EnergyAccumulator acc(5.0);
  acc.add(r);
  acc.add(r);
  const TrialSummary s = acc.summary(56.9, 0.1);
  // TC = motors 0..5: 0.1*(1+..+6) = 2.1 A, for 1 s at 5 V.
  EXPECT_NEAR(s.energy_by_group_ws[0], 5.0 * 2.1, 1e-12);
  EXPECT_NEAR(s.energy_by_group_ws[3], 5.0 * 1.9, 1e-12);  // BJ
  // Leg R0 = TR0 + CR0 + FR0 = motors 0, 6, 12.
  EXPECT_NEAR(s.energy_by_leg_ws[0], 5.0 * 0.1 * (1 + 7 + 13), 1e-12);
  EXPECT_NEAR(s.energy_by_leg_ws[6], 5.0 * 1.9, 1e-12);
  double g = 0, l = 0;
  for (double e : s.energy_by_group_ws) g += e;
  for (double e : s.energy_by_leg_ws) l += e;
  EXPECT_NEAR(g, s.energy_ws, 1e-9);
  EXPECT_NEAR(l, s.energy_ws, 1e-9);
  EXPECT_NEAR(s.bus_clamp_ws, 0.0, 1e-9);
  EXPECT_NEAR(s.sensor_energy_ws, s.energy_ws, 1e-9);
}

TEST(Energy, BusClampIsNeverNegativeRoundOff) {
  // The total and the per-motor parts are summed in different orders; their round-off (here
  // +3e-13 W s, in issue #17 -2.3e-11) used to be reported as bus_clamp_ws. Now it is 0.
  EnergyAccumulator acc(5.0);
  for (int k = 0; k < 20000; ++k) {
    StepRecord r;
    r.dt_s = 1e-3 * (1 + 0.37 * std::sin(k));
    for (int m = 0; m < kMotors; ++m) r.supply_current_a[m] = 0.1 + 0.07 * std::cos(k * (m + 1) * 0.13);
    for (double a : r.supply_current_a) r.bus_current_a += a;
    acc.add(r);
  }
  const TrialSummary s = acc.summary(56.9, 0.1);
  EXPECT_EQ(s.bus_clamp_ws, 0.0);
  // A real clamp (the bus total above the parts) is kept.
  StepRecord r;
  r.dt_s = 1;
  r.supply_current_a[0] = 1;
  r.bus_current_a = 1.5;
  EnergyAccumulator clamped(5.0);
  clamped.add(r);
  EXPECT_NEAR(clamped.summary(56.9, 0.1).bus_clamp_ws, 2.5, 1e-12);
}

TEST(Energy, ModelTrialThroughBus) {
  // A whole trial: energy equals the sum of the step energies and the sensor path agrees
  // within quantisation.
  const ElectricalParams p = loadElectricalParams(AMOS_ENERGETICS_PARAMS_FILE);
  ServoBus bus(p);
  EnergyAccumulator acc(p.supply_voltage_v);
  double e = 0;
  for (int k = 0; k < 270; ++k) {
    PeriodInput in;
    for (int m = 0; m < kMotors; ++m) {
      in.duty[m] = 0.3 * std::sin(0.05 * k + m);
      in.omega_rad_s[m] = 0.5 * std::cos(0.05 * k + m);
    }
    const StepRecord r = bus.step(in, 1.0 / 27.0);
    e += r.energy_ws;
    acc.add(r);
  }
  const TrialSummary s = acc.summary(56.9, 0.1);
  EXPECT_NEAR(s.energy_ws, e, 1e-9);
  EXPECT_GT(s.energy_ws, s.quiescent_energy_ws);
  EXPECT_GE(s.regen_discarded_ws, 0.0);
  EXPECT_NEAR(s.sensor_mean_current_a, s.mean_current_a, bus.sensor().ampsPerCount());
  const nlohmann::json j = toJson(s);
  EXPECT_NEAR(j["energy_ws"].get<double>(), s.energy_ws, 1e-12);
  EXPECT_TRUE(j["energy_by_group_ws"].contains("FTi"));
  EXPECT_TRUE(j["energy_by_leg_ws"].contains("BJ"));
  EXPECT_TRUE(j["energy_by_motor_ws"].contains("CL2"));
}

TEST(Energy, FitQuiescentCurrentHitsTarget) {
  ElectricalParams p = loadElectricalParams(AMOS_ENERGETICS_PARAMS_FILE);
  auto run = [](const ElectricalParams& q) {
    ServoBus bus(q);
    EnergyAccumulator acc(q.supply_voltage_v);
    for (int k = 0; k < 540; ++k) {
      PeriodInput in;
      for (int m = 0; m < kMotors; ++m) {
        in.duty[m] = 0.2 * std::sin(0.1 * k + m);
        in.omega_rad_s[m] = 0.3 * std::sin(0.1 * k + m);
      }
      acc.add(bus.step(in, 1.0 / 27.0));
    }
    return acc.summary(56.9, 0.2);
  };
  const TrialSummary before = run(p);
  const double target = before.specific_resistance * 1.5;
  const double iq = fitQuiescentCurrent(before, p.quiescent_current_a, target);
  EXPECT_GT(iq, p.quiescent_current_a);
  p.quiescent_current_a = iq;
  EXPECT_NEAR(run(p).specific_resistance, target, 1e-6 * target);
  EXPECT_THROW(fitQuiescentCurrent(before, 0.015, 0.001), std::runtime_error);
}
