// The 19 servos on the robot's 5 V bus, integrated over each step (a physics step or a
// control period) with the step's inputs held.
//
// Two integrators give the same integrals: BusIntegrator::Exact (default) evaluates the
// closed-form solution of the RL circuit (energetics/ExactWinding.h), one exp per step;
// BusIntegrator::Cvode integrates the ODEs below with SUNDIALS CVODE and is the reference
// the tests compare the exact one against.
//
// State per motor k: winding current i_k, and running integrals of i_k, of the positive
// part of the bridge current max(0, d_k*i_k) and of the copper loss R*i_k^2; plus one
// integral of the clamped bus current (for RegenPolicy::SharedBus). The RL circuit
// (L/R ~ 0.4 ms) is stiff next to the control period (~37 ms): BDF with a band direct
// linear solver and an analytic (banded) Jacobian. Inputs (duty, joint speed) are the period means
// the model reports and are held constant over the period; the integrator is re-initialised
// at each period boundary because the inputs jump there.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <random>
#include <string>

#include "energetics/CurrentSensor.h"
#include "energetics/ServoElectrical.h"
#include "robot/RobotIO.h"

namespace amos::energetics {

// The inputs of one control period, per motor (motor order of robot/RobotIO.h).
struct PeriodInput {
  std::array<double, kMotors> duty{};         // PWM duty in [-1, 1] (clamped)
  std::array<double, kMotors> omega_rad_s{};  // joint speed
  std::array<double, kMotors> torque_nm{};    // optional, only for the line check
  bool has_torque = false;
};
PeriodInput periodInputFrom(const ServoSample& s);  // duty, omega and torque
// Duty reconstructed from torque and speed by inverting the servo's torque-speed line.
PeriodInput periodInputFromTorque(const ElectricalParams& p,
                                  const std::array<double, kMotors>& torque_nm,
                                  const std::array<double, kMotors>& omega_rad_s);

// What one control period produced (one row of the per-step time series).
struct StepRecord {
  double t_start_s = 0;
  double dt_s = 0;
  std::array<double, kMotors> motor_current_a{};   // winding current at the period's end
  std::array<double, kMotors> supply_current_a{};  // mean servo supply current incl. I_q
                                                   // (signed bridge part under SharedBus)
  std::array<double, kMotors> copper_loss_w{};     // mean R*i^2
  std::array<double, kMotors> mech_power_w{};      // mean K*omega*i (electrical -> mechanical)
  double bus_current_a = 0;      // mean total servo current (policy applied)
  double bus_current_end_a = 0;  // instantaneous total at the period's end
  double power_w = 0;            // U * bus_current_a
  double energy_ws = 0;          // U * bus_current_a * dt
  double quiescent_current_a = 0;  // part of bus_current_a that is board idle current
  double regen_discarded_a = 0;  // mean regenerated current the policy did not give back
  int sensor_count = 0;          // ZAP 25 ADC count, as in a real log
  double sensor_current_a = 0;   // decode(sensor_count)
  double max_line_residual_nm = 0;  // max |torque - tau_stall*(d - omega/omega0)|, if torque given
  long solver_steps = 0;         // CVODE steps taken in this period (0 for Exact)
};

enum class BusIntegrator { Exact, Cvode };
const char* busIntegratorName(BusIntegrator b);               // "exact" | "cvode"
BusIntegrator busIntegratorFromName(const std::string& name);  // throws std::invalid_argument

struct IntegratorOptions {
  BusIntegrator integrator = BusIntegrator::Exact;
  // CVODE only. Defaults: energy per period to ~1e-7 relative (the ADC's LSB is 0.53 A),
  // about 0.5-1 ms of CPU per 19-servo control period.
  double rel_tol = 1e-6;
  double abs_tol_current_a = 1e-6;
  double abs_tol_charge_as = 1e-8;
  double abs_tol_energy_ws = 1e-8;
  long max_steps_per_period = 20000;
  enum class SensorSampling { PeriodEnd, PeriodMean } sensor_sampling = SensorSampling::PeriodEnd;
  std::uint64_t noise_seed = 1;  // for the sensor noise (only if noise_counts_sd > 0)
};

class ServoBus {
 public:
  explicit ServoBus(const ElectricalParams& p, const IntegratorOptions& o = {});
  ~ServoBus();
  ServoBus(ServoBus&&) noexcept;
  ServoBus& operator=(ServoBus&&) noexcept;
  ServoBus(const ServoBus&) = delete;
  ServoBus& operator=(const ServoBus&) = delete;

  // Integrates one period of length dt_s > 0 with the given inputs. Throws
  // std::runtime_error on non-finite inputs or a CVODE failure.
  StepRecord step(const PeriodInput& in, double dt_s);
  StepRecord step(const ServoSample& s, double dt_s) { return step(periodInputFrom(s), dt_s); }

  void reset(double t0_s = 0.0);  // currents to zero
  void setMotorCurrents(const std::array<double, kMotors>& i_a);
  double time() const;
  std::array<double, kMotors> motorCurrents() const;
  const ElectricalParams& params() const;
  // The integrator the steps use: Exact unless CVODE was asked for, or SharedBus meets
  // servos with different L/R (the clamped bus integral then has no closed form here).
  BusIntegrator integratorUsed() const;
  const ServoElectricalModel& servo(int motor) const;
  const CurrentSensor& sensor() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace amos::energetics
