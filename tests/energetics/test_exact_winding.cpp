// The closed-form bus (BusIntegrator::Exact) against CVODE (the reference) and against
// the formulas' limits: every field of a step record, every regeneration policy, steps
// from a fraction of the winding's time constant (physics steps) to whole control periods.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "energetics/ExactWinding.h"
#include "energetics/ServoBus.h"

using namespace amos;
using namespace amos::energetics;

namespace {

ElectricalParams params() { return loadElectricalParams(AMOS_ENERGETICS_PARAMS_FILE); }

ServoBus busWith(const ElectricalParams& p, BusIntegrator b) {
  IntegratorOptions o;
  o.integrator = b;
  o.rel_tol = 1e-9;  // a tight reference
  o.abs_tol_current_a = o.abs_tol_charge_as = o.abs_tol_energy_ws = 1e-11;
  return ServoBus(p, o);
}

// Positive part by brute force (midpoint rule on a fine grid).
double positivePartNumeric(double a, double b, double tau, double dt) {
  const int n = 200000;
  double s = 0;
  for (int k = 0; k < n; ++k) s += std::max(0.0, a + b * std::exp(-(k + 0.5) * dt / n / tau));
  return s * dt / n;
}

}  // namespace

TEST(ExactWinding, PositivePartMatchesQuadratureAcrossCrossings) {
  const double tau = 4e-4;
  for (double a : {-2.0, -0.5, 0.0, 0.7, 3.0})
    for (double b : {-4.0, -1.0, 0.0, 1.5, 5.0})
      for (double dt : {1e-5, 1.5e-3, 0.1}) {
        const double ref = positivePartNumeric(a, b, tau, dt);
        EXPECT_NEAR(positivePartIntegral(a, b, tau, dt), ref, 1e-6 * std::max(1e-6, std::abs(ref)) + 1e-12)
            << "a " << a << " b " << b << " dt " << dt;
      }
}

TEST(ExactWinding, ShortStepKeepsItsPrecision) {
  // dt << tau: 1 - e^{-dt/tau} must not cancel (expm1). Against the series in x = dt/tau:
  // (1 - e^{-x})/x = 1 - x/2 + x^2/6, (1 - e^{-2x})/(2x) = 1 - x + 2x^2/3.
  const double i0 = 2.0, iss = 6.0, tau = 4e-4, dt = 1e-9, x = dt / tau, a = i0 - iss;
  const WindingStep w = integrateWinding(i0, iss, tau, 1.0, dt);
  const double mean_i = iss + a * (1 - x / 2 + x * x / 6);
  const double mean_i2 = iss * iss + 2 * iss * a * (1 - x / 2 + x * x / 6) + a * a * (1 - x + 2 * x * x / 3);
  EXPECT_NEAR(w.charge / dt, mean_i, 1e-9 * mean_i);
  EXPECT_NEAR(w.i_squared / dt, mean_i2, 1e-9 * mean_i2);
  EXPECT_NEAR(w.bridge_positive / dt, mean_i, 1e-9 * mean_i);
  EXPECT_NEAR(w.i_end, iss + a * std::exp(-x), 1e-12);
}

TEST(ExactWinding, BusMatchesCvodeForEveryPolicyAndStep) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> du(-1.0, 1.0), wu(-4.0, 4.0);
  for (RegenPolicy policy : {RegenPolicy::Dissipate, RegenPolicy::SharedBus, RegenPolicy::Recover})
    for (double dt : {1.48e-3, 1.0 / 27.0, 0.1}) {
      ElectricalParams p = params();
      p.regen = policy;
      ServoBus exact = busWith(p, BusIntegrator::Exact);
      ServoBus cvode = busWith(p, BusIntegrator::Cvode);
      for (int step = 0; step < 60; ++step) {
        PeriodInput in;
        for (int m = 0; m < kMotors; ++m) {
          in.duty[m] = du(rng);  // chattering duty: sign changes every step
          in.omega_rad_s[m] = wu(rng) / (m == 18 ? 3.0 : 1.0);
        }
        const StepRecord e = exact.step(in, dt), c = cvode.step(in, dt);
        const std::string where = std::string(regenPolicyName(policy)) + " dt " + std::to_string(dt) +
                                  " step " + std::to_string(step);
        // CVODE is the reference to its tolerance (1e-9 relative here; the clamp's kink
        // costs it accuracy): agreement to 1e-6 relative, far inside the 0.5 %
        // and one ZAP 25 count (0.53 A).
        auto near = [](double x, double ref) { return std::abs(x - ref) <= 1e-6 * std::max(1.0, std::abs(ref)); };
        for (int m = 0; m < kMotors; ++m) {
          EXPECT_PRED2(near, e.motor_current_a[m], c.motor_current_a[m]) << where << " motor " << m;
          EXPECT_PRED2(near, e.supply_current_a[m], c.supply_current_a[m]) << where << " motor " << m;
          EXPECT_PRED2(near, e.copper_loss_w[m], c.copper_loss_w[m]) << where << " motor " << m;
          EXPECT_PRED2(near, e.mech_power_w[m], c.mech_power_w[m]) << where << " motor " << m;
        }
        EXPECT_PRED2(near, e.bus_current_a, c.bus_current_a) << where;
        EXPECT_PRED2(near, e.bus_current_end_a, c.bus_current_end_a) << where;
        EXPECT_PRED2(near, e.energy_ws / dt, c.energy_ws / dt) << where;
        // (a difference of two integrals of the bus's size: compared at that scale)
        EXPECT_NEAR(e.regen_discarded_a, c.regen_discarded_a, 1e-6 * std::max(1.0, c.bus_current_a)) << where;
        EXPECT_EQ(e.sensor_count, c.sensor_count) << where;
        EXPECT_EQ(e.solver_steps, 0);
        EXPECT_GT(c.solver_steps, 0);
      }
    }
}

TEST(ExactWinding, IntegratorNamesRoundTrip) {
  EXPECT_EQ(busIntegratorFromName("exact"), BusIntegrator::Exact);
  EXPECT_EQ(busIntegratorFromName(busIntegratorName(BusIntegrator::Cvode)), BusIntegrator::Cvode);
  EXPECT_THROW(busIntegratorFromName("rk4"), std::invalid_argument);
}

TEST(ExactWinding, TheBusSaysWhichIntegratorRan) {
  // The trial summary's "integrator" is this, so it names what ran, not what was asked.
  for (RegenPolicy policy : {RegenPolicy::Dissipate, RegenPolicy::SharedBus, RegenPolicy::Recover}) {
    ElectricalParams p = params();
    p.regen = policy;
    EXPECT_EQ(busWith(p, BusIntegrator::Exact).integratorUsed(), BusIntegrator::Exact) << regenPolicyName(policy);
    EXPECT_EQ(busWith(p, BusIntegrator::Cvode).integratorUsed(), BusIntegrator::Cvode) << regenPolicyName(policy);
  }
}
