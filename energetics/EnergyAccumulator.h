// Per-trial energy bookkeeping: P_t = integral of U*I dt, mean current and power, specific
// resistance epsilon = U*I_mean/(m*g*v) with v = distance/time, i.e. epsilon = P_t/(m*g*distance),
// and a breakdown by joint group (TC, CTr, FTi, BJ) and by leg (R0..L2, BJ).
#pragma once

#include <array>

#include <nlohmann/json_fwd.hpp>

#include "energetics/ServoBus.h"
#include "robot/RobotIO.h"

namespace amos::energetics {

constexpr int kJointGroups = 4;  // TC, CTr, FTi, BJ (JointKind order)
constexpr int kLegGroups = 7;    // R0 R1 R2 L0 L1 L2, BJ
const char* jointGroupName(int g);
const char* legGroupName(int g);

struct TrialSummary {
  int steps = 0;
  double duration_s = 0;
  double distance_m = 0;
  double mg_n = 0;
  double speed_m_s = 0;
  double supply_voltage_v = 0;
  // From the model's (or a log's) current, integrated exactly over each step.
  double energy_ws = 0;            // P_t
  double mean_current_a = 0;
  double mean_power_w = 0;
  double specific_resistance = 0;  // P_t/(mg*distance); NaN if distance <= 0
  // The same through the ZAP 25 / ADC model (what the real robot would have logged);
  // NaN when no sensor samples were added.
  double sensor_energy_ws = 0;
  double sensor_mean_current_a = 0;
  double sensor_specific_resistance = 0;
  // Where the model's energy went (NaN/0 for measured-only traces).
  double quiescent_energy_ws = 0;   // U * sum(I_q) * T
  double copper_loss_ws = 0;        // sum of R i^2
  double mech_energy_ws = 0;        // sum of K omega i (negative = absorbed from the load)
  double regen_discarded_ws = 0;    // returned energy the regen policy threw away
  double bus_clamp_ws = 0;          // SharedBus: total minus sum of per-joint parts
  std::array<double, kJointGroups> energy_by_group_ws{};
  std::array<double, kLegGroups> energy_by_leg_ws{};
  std::array<double, kMotors> energy_by_motor_ws{};
};

class EnergyAccumulator {
 public:
  explicit EnergyAccumulator(double supply_voltage_v = 5.0) : u_(supply_voltage_v) {}

  void add(const StepRecord& r);                       // a model step incl. its sensor sample
  // A model step without its sensor sample: for steps shorter than the sensor's sampling
  // period (physics steps), whose ADC reading is added once per control period with
  // addSensorSample().
  void addModelStep(const StepRecord& r);
  void addCurrent(double dt_s, double bus_current_a);  // a measured/any current held over dt
  void addSensorSample(double dt_s, double sensor_current_a);  // a decoded ADC sample
  void reset();

  double energy() const { return energy_ws_; }
  double duration() const { return duration_s_; }
  // The running energy of each motor (what summary() sums into groups and legs).
  const std::array<double, kMotors>& motorEnergy() const { return motor_ws_; }
  // distance_m: forward distance covered in the trial; mg_n: weight (56.9 N for AMOS II).
  // Throws std::invalid_argument if mg_n <= 0.
  TrialSummary summary(double mg_n, double distance_m) const;

 private:
  double u_;
  int steps_ = 0;
  double duration_s_ = 0, energy_ws_ = 0;
  double sensor_duration_s_ = 0, sensor_energy_ws_ = 0;
  double quiescent_ws_ = 0, copper_ws_ = 0, mech_ws_ = 0, regen_ws_ = 0;
  std::array<double, kMotors> motor_ws_{};
};

// epsilon = P_t / (m g d) = U I_mean / (m g v), v = d / T. NaN if distance_m <= 0.
double specificResistance(double energy_ws, double mg_n, double distance_m);

// Board quiescent current that makes a model trial hit a target epsilon (the real robot's
// 23.6 for walking 1 m without obstacle). Energy is affine in I_q under the Dissipate
// policy: P_t(I_q) = P_t(I_q,used) + U*19*(I_q - I_q,used)*T. Throws std::runtime_error if
// the answer is negative (the model's motors alone already use more than the target).
double fitQuiescentCurrent(const TrialSummary& model_trial, double used_quiescent_current_a,
                           double target_specific_resistance);

nlohmann::json toJson(const TrialSummary& s);
nlohmann::json toJson(const StepRecord& r);

}  // namespace amos::energetics
