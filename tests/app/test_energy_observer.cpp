// EnergyObserver on synthetic physics steps (no Simbody run): a known constant situation
// integrates exactly, and a chattering duty is not averaged away at the physics step.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/EnergyObserver.h"
#include "energetics/ServoElectrical.h"

using namespace amos;
using namespace amos::sim;  // the trial loop and trials (sim/)

namespace {

energetics::ElectricalParams params() { return energetics::loadElectricalParams(energetics::defaultParameterFile()); }

model::ServoOutput constantOutput(double duty, double omega) {
  model::ServoOutput o;
  for (int m = 0; m < kMotors; ++m) {
    o.duty[m] = duty;
    o.omega[m] = omega;
  }
  return o;
}

}  // namespace

TEST(EnergyObserver, ConstantStallIntegratesExactly) {
  // 19 servos held at duty d against a locked load (omega = 0), from zero current: every
  // winding follows i(t) = i_ss (1 - exp(-t/tau)), i_ss = d U / R, the same for the BJ
  // (same R and L), and the bus draws 19 (I_q + d i(t)).
  const energetics::ElectricalParams p = params();
  const energetics::ServoConstants c = p.legServo();
  ASSERT_DOUBLE_EQ(c.resistance_ohm, p.backboneServo().resistance_ohm);
  const double U = p.supply_voltage_v, R = c.resistance_ohm, tau = c.time_constant_s, d = 0.4;
  const double iss = d * U / R;
  EnergyObserver obs(p);
  obs.reset();
  const double h = 1.0 / 27 / 25;
  const int substeps = 25, periods = 8;
  const model::ServoOutput o = constantOutput(d, 0.0);
  double T = 0;
  for (int k = 0; k < periods; ++k) {
    for (int i = 0; i < substeps; ++i) {
      obs.addPhysicsStep(h, o);
      T += h;
    }
    obs.endPeriod(substeps * h, ServoSample{});
  }
  const double charge = kMotors * (p.quiescent_current_a * T + d * iss * (T - tau * (1 - std::exp(-T / tau))));
  const energetics::TrialSummary s = obs.summary(56.9, 0.5);
  EXPECT_NEAR(s.duration_s, T, 1e-12);
  EXPECT_NEAR(s.energy_ws, U * charge, 1e-6 * U * charge);
  EXPECT_NEAR(s.mean_current_a, charge / T, 1e-6 * charge / T);
  EXPECT_NEAR(s.specific_resistance, s.energy_ws / (56.9 * 0.5), 1e-12);
  EXPECT_NEAR(s.quiescent_energy_ws, U * kMotors * p.quiescent_current_a * T, 1e-9);
  // Breakdown: 6 TC, 6 CTr, 6 FTi and the BJ draw the same; the groups add up.
  EXPECT_NEAR(s.energy_by_group_ws[0], 6 * s.energy_by_group_ws[3], 1e-6 * s.energy_ws);
  double groups = 0, legs = 0;
  for (double e : s.energy_by_group_ws) groups += e;
  for (double e : s.energy_by_leg_ws) legs += e;
  EXPECT_NEAR(groups, s.energy_ws, 1e-9 * s.energy_ws);
  EXPECT_NEAR(legs, s.energy_ws, 1e-9 * s.energy_ws);
  // The last period, as the time series shows it: steady by now.
  const EnergyPeriod& last = obs.lastPeriod();
  const double busSteady = kMotors * (p.quiescent_current_a + d * iss);
  EXPECT_NEAR(last.bus_current_a, busSteady, 1e-6 * busSteady);
  EXPECT_NEAR(last.power_w, U * last.bus_current_a, 1e-12);
  EXPECT_NEAR(last.energy_ws, s.energy_ws, 1e-9);
  EXPECT_EQ(last.bus_steps, substeps);
  const energetics::CurrentSensor sensor(p.sensor);
  EXPECT_EQ(last.adc_count, sensor.encode(busSteady));
  EXPECT_NEAR(last.sensor_current_a, sensor.decode(last.adc_count), 1e-12);
  EXPECT_LE(std::abs(last.sensor_current_a - busSteady), 0.5 * sensor.ampsPerCount() + 1e-9);
  const std::vector<double> row = obs.logValues();
  ASSERT_EQ(row.size(), obs.logNames().size());
  EXPECT_DOUBLE_EQ(row[0], last.bus_current_a);
  EXPECT_DOUBLE_EQ(row[1], last.adc_count);
  EXPECT_DOUBLE_EQ(row[4], last.energy_ws);
}

TEST(EnergyObserver, ChatteringDutyIsNotAveragedAway) {
  // A duty flipping between +1 and -1 every physics step (a position loop buzzing about its
  // target, locked joint): its period mean is 0. At the physics step the windings carry
  // current and the bus pays d*i > 0 in every step; on the period mean it would see only I_q.
  const energetics::ElectricalParams p = params();
  const double h = 1.0 / 27 / 25;
  EnergyObserver fine(p, {}, EnergyResolution::PhysicsStep), coarse(p, {}, EnergyResolution::ControlPeriod);
  fine.reset();
  coarse.reset();
  for (int k = 0; k < 10; ++k) {
    for (int i = 0; i < 25; ++i) fine.addPhysicsStep(h, constantOutput(i % 2 ? -1.0 : 1.0, 0.0));
    fine.endPeriod(25 * h, ServoSample{});
    coarse.endPeriod(25 * h, ServoSample{});  // the period means: duty 0, speed 0
  }
  const double iqOnly = p.supply_voltage_v * kMotors * p.quiescent_current_a * 250 * h;
  const energetics::TrialSummary sf = fine.summary(56.9, 1.0), sc = coarse.summary(56.9, 1.0);
  EXPECT_NEAR(sc.energy_ws, iqOnly, 1e-9);
  // h = 1.48 ms is 4 time constants: each step nearly reaches +-U/R = 6 A, so the bus
  // draws several amperes per servo, not the quiescent 0.07 A.
  EXPECT_GT(sf.mean_current_a / kMotors, 2.0);
  EXPECT_GT(sf.energy_ws, 20 * sc.energy_ws);
}

TEST(EnergyObserver, NeedsAttachingForPhysicsStepsAndNamesResolutions) {
  EXPECT_EQ(energyResolutionFromName("step"), EnergyResolution::PhysicsStep);
  EXPECT_EQ(energyResolutionFromName("period"), EnergyResolution::ControlPeriod);
  EXPECT_THROW(energyResolutionFromName("substep"), std::invalid_argument);
  EnergyObserver obs(params());
  obs.reset();
  EXPECT_THROW(obs.endPeriod(0.037, ServoSample{}), std::logic_error);  // no physics steps fed
}
