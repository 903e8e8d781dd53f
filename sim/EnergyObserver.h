// The electrical side of a simulated trial: the 19 servos' supply current on the 5 V bus
// (energetics::ServoBus), the ZAP 25 reading at the control rate, energy P_t, mean current
// and power, specific resistance epsilon = P_t/(m g distance) and the energy by joint group
// and by leg (energetics::EnergyAccumulator).
//
// Resolution. The supply current of a servo is d*i ~ d^2 U/R: non-linear in the PWM duty d.
// A duty that flips sign within a control period (a position loop chattering about its
// target) averages to ~0 and shows no current if the bus sees only the period means. So by
// default (EnergyResolution::PhysicsStep) the observer installs SimRobot's step listener
// and integrates the bus over every physics step with that step's duty and joint speed,
// exactly the piecewise-constant inputs the mechanics used. ControlPeriod feeds the bus the
// period means of SimRobot::servoSample() instead (the old path, kept for comparison).
//
// Sensor: the ADC is sampled once per control period (the robot's loop), at the period's
// end (IntegratorOptions::sensor_sampling PeriodEnd) or as the period mean (PeriodMean).
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "model/SimRobot.h"
#include "sim/Loop.h"
#include "sim/TrialJudge.h"
#include "energetics/EnergyAccumulator.h"
#include "energetics/ServoBus.h"
#include "model/Servo.h"

namespace amos::sim {

enum class EnergyResolution { PhysicsStep, ControlPeriod };
const char* energyResolutionName(EnergyResolution r);               // "step" | "period"
EnergyResolution energyResolutionFromName(const std::string& name);  // throws std::invalid_argument

// One control period as the time series shows it.
struct EnergyPeriod {
  double dt_s = 0;
  double bus_current_a = 0;   // mean supply current of the 19 servos over the period
  int adc_count = 0;          // ZAP 25 8-bit count
  double sensor_current_a = 0;  // decoded count
  double power_w = 0;         // U * bus_current_a
  double energy_ws = 0;       // cumulative since start()
  int bus_steps = 0;          // bus integration steps in the period (physics steps or 1)
};

class EnergyObserver : public TrialObserver {
 public:
  explicit EnergyObserver(const energetics::ElectricalParams& p, const energetics::IntegratorOptions& o = {},
                          EnergyResolution r = EnergyResolution::PhysicsStep);
  ~EnergyObserver() override;
  EnergyObserver(const EnergyObserver&) = delete;
  EnergyObserver& operator=(const EnergyObserver&) = delete;

  // PhysicsStep resolution: installs robot's step listener (required before the trial;
  // the robot must outlive this observer or be detached). No-op for ControlPeriod.
  void attach(model::SimRobot& robot);
  void detach();

  void start(const RobotIO& robot) override;
  void afterPeriod(const RobotIO& robot, const SensorFrame&, const MotorFrame&) override;
  // supply_current_a, current_adc, sensor_current_a, power_w, energy_ws
  std::vector<std::string> logNames() const override;
  std::vector<double> logValues() const override;
  // Adds energy_ws, mean_current_a, mean_power_w, specific_resistance (m g from the
  // robot, distance = the trial's forward progress) and "energetics" (the rest of the
  // summary: sensor-based figures, breakdowns, parameters used; not repeating the top level).
  void summarize(const model::SimRobot& robot, const TrialResult& result, nlohmann::json& j) const;

  // The building blocks, also for tests and other loops:
  void reset(double t0_s = 0);
  // One physics step of length h with the servo output that drove it (what the listener calls).
  void addPhysicsStep(double h, const model::ServoOutput& o);
  // Closes a control period of length dt: in ControlPeriod resolution first integrates the
  // bus over it with the period means `sample`; then samples the ADC.
  const EnergyPeriod& endPeriod(double dt_s, const ServoSample& sample);

  energetics::TrialSummary summary(double mg_n, double distance_m) const { return acc_.summary(mg_n, distance_m); }
  const EnergyPeriod& lastPeriod() const { return last_; }
  // The running totals (sim/PhaseObserver.h splits them by phase).
  const energetics::EnergyAccumulator& accumulator() const { return acc_; }
  const energetics::ElectricalParams& params() const { return params_; }
  EnergyResolution resolution() const { return resolution_; }
  bool attached() const { return robot_ != nullptr; }

 private:
  energetics::ElectricalParams params_;
  energetics::IntegratorOptions opts_;
  EnergyResolution resolution_;
  energetics::ServoBus bus_;
  energetics::EnergyAccumulator acc_;
  std::mt19937_64 adc_rng_;
  model::SimRobot* robot_ = nullptr;
  // the period being integrated
  double period_charge_as_ = 0, period_time_s_ = 0, period_end_current_a_ = 0;
  int period_steps_ = 0;
  long physics_steps_ = 0, periods_ = 0;
  double max_line_residual_nm_ = 0;
  EnergyPeriod last_;

  void addRecord(const energetics::StepRecord& r);
};

// Help text on the energy figures of a trial (for --help epilogs).
std::string energyHelp();
// "energy 1343.2 W s, mean current 2.71 A, mean power 13.6 W, specific resistance 23.6"
void printEnergyLine(std::ostream& out, const nlohmann::json& summary);

}  // namespace amos::sim
