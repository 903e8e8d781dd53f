#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "energetics/ServoBus.h"

using namespace amos;
using namespace amos::energetics;

namespace {

ElectricalParams params() { return loadElectricalParams(AMOS_ENERGETICS_PARAMS_FILE); }

PeriodInput uniform(double duty, double omega_leg, double omega_bj) {
  PeriodInput in;
  in.duty.fill(duty);
  in.omega_rad_s.fill(omega_leg);
  in.omega_rad_s[18] = omega_bj;
  return in;
}

}  // namespace

TEST(ServoBus, RLStepResponseMatchesAnalyticExponential) {
  const ElectricalParams p = params();
  ServoBus bus(p);
  const ServoConstants c = p.legServo();
  const double tau = c.inductance_h / c.resistance_ohm;
  const double i_inf = c.stall_current_a;  // d = 1, omega = 0
  const PeriodInput in = uniform(1.0, 0.0, 0.0);
  double t = 0;
  for (int k = 0; k < 12; ++k) {
    const double dt = 0.4 * tau;
    const StepRecord r = bus.step(in, dt);
    t += dt;
    const double expect = i_inf * (1.0 - std::exp(-t / tau));
    for (int m = 0; m < kMotors; ++m)
      EXPECT_NEAR(r.motor_current_a[m], expect, 1e-5 * i_inf) << "t " << t << " motor " << m;
  }
  EXPECT_NEAR(bus.time(), t, 1e-15);
}

TEST(ServoBus, PeriodMeanSupplyCurrentMatchesAnalyticIntegral) {
  // One control period from rest, d = 0.6 and a joint speed: the mean of d*i over the
  // period is d*(i_ss*(1 - tau/T*(1 - exp(-T/tau)))).
  const ElectricalParams p = params();
  ServoBus bus(p);
  const ServoConstants leg = p.legServo(), bj = p.backboneServo();
  const double d = 0.6, w_leg = 1.2, w_bj = 0.4, T = 1.0 / 27.0;
  const StepRecord r = bus.step(uniform(d, w_leg, w_bj), T);
  for (int m = 0; m < kMotors; ++m) {
    const ServoConstants& c = m == 18 ? bj : leg;
    const double w = m == 18 ? w_bj : w_leg;
    const double tau = c.inductance_h / c.resistance_ohm;
    const double iss = (d * c.supply_voltage_v - c.emf_constant_joint * w) / c.resistance_ohm;
    const double mean_i = iss * (1.0 - tau / T * (1.0 - std::exp(-T / tau)));
    EXPECT_NEAR(r.supply_current_a[m], p.quiescent_current_a + d * mean_i, 1e-6) << m;
    EXPECT_NEAR(r.motor_current_a[m], iss * (1.0 - std::exp(-T / tau)), 1e-6) << m;
  }
  double sum = 0;
  for (double s : r.supply_current_a) sum += s;
  EXPECT_NEAR(r.bus_current_a, sum, 1e-12);
  EXPECT_NEAR(r.energy_ws, p.supply_voltage_v * r.bus_current_a * T, 1e-12);
  EXPECT_NEAR(r.quiescent_current_a, kMotors * p.quiescent_current_a, 1e-12);
}

TEST(ServoBus, EnergyBalancePerPeriod) {
  // Bridge energy = copper loss + electromechanical work + change of magnetic energy.
  // Signed bridge energy (Recover), as the balance holds for it in every quadrant.
  ElectricalParams p = params();
  p.quiescent_current_a = 0;
  p.regen = RegenPolicy::Recover;
  ServoBus bus(p);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> du(0.05, 1.0), wu(0.0, 2.0);
  for (int step = 0; step < 20; ++step) {
    PeriodInput in;
    for (int m = 0; m < kMotors; ++m) {
      in.duty[m] = du(rng);
      in.omega_rad_s[m] = wu(rng);  // some periods regenerate
    }
    const auto i0 = bus.motorCurrents();
    const double T = 1.0 / 27.0;
    const StepRecord r = bus.step(in, T);
    for (int m = 0; m < kMotors; ++m) {
      const ServoConstants c = p.servoFor(m);
      const double bridge_ws = p.supply_voltage_v * r.supply_current_a[m] * T;
      const double magnetic = 0.5 * c.inductance_h *
                              (r.motor_current_a[m] * r.motor_current_a[m] - i0[m] * i0[m]);
      const double parts = (r.copper_loss_w[m] + r.mech_power_w[m]) * T + magnetic;
      EXPECT_NEAR(bridge_ws, parts, 1e-6 * std::max(1.0, std::abs(bridge_ws))) << step << " " << m;
    }
  }
}

TEST(ServoBus, RegenerativeQuadrantGivesNoNegativeSupplyEnergy) {
  ElectricalParams p = params();
  const double w0 = p.legServo().no_load_speed_rad_s;
  // Every motor overruns its duty (back-EMF > d*U): current reverses, d*i < 0.
  const PeriodInput in = uniform(0.3, 0.9 * w0, 0.9 * w0 / 3.0);
  const double T = 1.0 / 27.0;

  ServoBus dissipate(p);
  double e = 0, regen = 0;
  for (int k = 0; k < 10; ++k) {
    const StepRecord r = dissipate.step(in, T);
    e += r.energy_ws;
    regen += r.regen_discarded_a * T;
    for (int m = 0; m < kMotors; ++m) {
      EXPECT_LT(r.motor_current_a[m], 0.0);
      EXPECT_GE(r.supply_current_a[m], p.quiescent_current_a - 1e-12);
    }
    EXPECT_GE(r.sensor_current_a, 0.0);
  }
  EXPECT_GE(e, 0.0);
  EXPECT_NEAR(e, p.supply_voltage_v * kMotors * p.quiescent_current_a * 10 * T, 1e-9);
  EXPECT_GT(regen, 0.0);

  p.regen = RegenPolicy::SharedBus;  // all regenerate at once: bus clamped at zero
  ServoBus shared(p);
  double e_shared = 0;
  for (int k = 0; k < 10; ++k) e_shared += shared.step(in, T).energy_ws;
  EXPECT_GE(e_shared, 0.0);
  EXPECT_LT(e_shared, e);  // returned current fed the boards' electronics

  p.regen = RegenPolicy::Recover;  // the check above can fail: signed energy is negative
  ServoBus recover(p);
  double e_rec = 0;
  for (int k = 0; k < 10; ++k) e_rec += recover.step(in, T).energy_ws;
  EXPECT_LT(e_rec, 0.0);
}

TEST(ServoBus, SharedBusLetsOneServoFeedAnother) {
  ElectricalParams p = params();
  p.regen = RegenPolicy::SharedBus;
  const double w0 = p.legServo().no_load_speed_rad_s;
  PeriodInput in;  // motor 0 regenerates, motor 1 drives, the rest idle at d = 0
  in.duty[0] = 0.3;
  in.omega_rad_s[0] = 0.9 * w0;
  in.duty[1] = 0.5;
  ServoBus shared(p);
  p.regen = RegenPolicy::Dissipate;
  ServoBus dissipate(p);
  StepRecord rs, rd;
  for (int k = 0; k < 3; ++k) {
    rs = shared.step(in, 1.0 / 27.0);
    rd = dissipate.step(in, 1.0 / 27.0);
  }
  EXPECT_LT(rs.bus_current_a, rd.bus_current_a - 0.05);
  EXPECT_GT(rs.bus_current_a, 0.0);
  EXPECT_NEAR(rs.regen_discarded_a, 0.0, 1e-9);  // nothing had to be clamped
  EXPECT_GT(rd.regen_discarded_a, 0.05);
}

TEST(ServoBus, ReportsTorqueLineResidual) {
  const ElectricalParams p = params();
  ServoBus bus(p);
  ServoSample s;
  s.duty.fill(0.5);
  s.omega_rad_s.fill(1.0);
  for (int m = 0; m < kMotors; ++m) s.torque_nm[m] = bus.servo(m).lineTorque(0.5, 1.0);
  EXPECT_LT(bus.step(s, 0.01).max_line_residual_nm, 1e-12);
  s.torque_nm[18] += 0.25;  // e.g. the model's BJ servo uses other constants
  EXPECT_NEAR(bus.step(s, 0.01).max_line_residual_nm, 0.25, 1e-12);
}

TEST(ServoBus, RejectsBadInputsNamingTheMotor) {
  ServoBus bus(params());
  PeriodInput in;
  in.omega_rad_s[13] = std::nan("");
  try {
    bus.step(in, 0.01);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(motorName(13)), std::string::npos) << e.what();
  }
  EXPECT_THROW(bus.step(PeriodInput{}, 0.0), std::runtime_error);
}

TEST(ServoBus, SensorSampleIsTheEncodedBusCurrent) {
  const ElectricalParams p = params();
  ServoBus bus(p);
  const StepRecord r = bus.step(uniform(0.4, 0.0, 0.0), 1.0 / 27.0);
  EXPECT_EQ(r.sensor_count, bus.sensor().encode(r.bus_current_end_a));
  EXPECT_NEAR(r.sensor_current_a, bus.sensor().decode(r.sensor_count), 1e-12);
  EXPECT_GT(r.sensor_count, 128);
}

TEST(ServoBus, ControlRateTrialNeedsBoundedSolverWork) {
  // 20 s of a 27 Hz trial with inputs jumping at random every period (worse than walking):
  // CVODE's step count per period stays bounded (speed itself is measured by amos bench,
  // not asserted in a test).
  const ElectricalParams p = params();
  IntegratorOptions o;
  o.integrator = BusIntegrator::Cvode;
  ServoBus bus(p, o);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> du(-1.0, 1.0), wu(-3.0, 3.0);
  long max_steps = 0;
  for (int k = 0; k < 540; ++k) {
    PeriodInput in;
    for (int m = 0; m < kMotors; ++m) {
      in.duty[m] = du(rng);
      in.omega_rad_s[m] = wu(rng);
    }
    max_steps = std::max(max_steps, bus.step(in, 1.0 / 27.0).solver_steps);
  }
  EXPECT_LT(max_steps, 2000);
  EXPECT_NEAR(bus.time(), 20.0, 1e-9);
}
