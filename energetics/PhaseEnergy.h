// A trial's energy split into consecutive phases (the climb's, world/ClimbPhases.h; here
// they are only names): each phase's time span, energy, and energy per leg pair and per
// joint group, from an EnergyAccumulator's running totals at the end of each control period.
// A phase's energy is the difference of the totals at its end and at its start, so the
// phases add up to the trial's energy (to rounding).
#pragma once

#include <array>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "energetics/EnergyAccumulator.h"

namespace amos::energetics {

constexpr int kLegPairs = 3;  // front (R0, L0), middle (R1, L1), hind (R2, L2)
const char* legPairName(int pair);  // "front", "middle", "hind"

struct PhaseEnergy {
  std::string name;
  double t_start_s = 0, t_end_s = 0;
  long periods = 0;  // control periods spent in it (0: passed within a period)
  double energy_ws = 0;
  std::array<double, kMotors> energy_by_motor_ws{};
  double duration_s() const { return t_end_s - t_start_s; }
  double meanPower_w() const;  // energy / duration, NaN without duration
  std::array<double, kJointGroups> energyByGroup() const;  // TC CTr FTi BJ
  std::array<double, kLegPairs> energyByPair() const;      // the legs' three joints; the BJ is no pair's
};

class PhaseEnergySplit {
 public:
  // The trial starts at t0 with these totals (an accumulator just reset: zero).
  void start(double t0_s, const EnergyAccumulator& totals);
  // Begins `phase` now (when it is not the current one) with no period yet: a phase passed
  // within one period. Throws std::invalid_argument for a phase already left (phases only advance).
  void enter(const std::string& phase);
  // One control period ending at t_end_s that belongs to `phase` (entered if new); totals:
  // the accumulator after it. Throws std::invalid_argument if t_end_s is not after the last end.
  void addPeriod(const std::string& phase, double t_end_s, const EnergyAccumulator& totals);
  const std::vector<PhaseEnergy>& phases() const { return phases_; }

 private:
  std::vector<PhaseEnergy> phases_;
  double t_ = 0, energy_ = 0;           // at the last period's end
  std::array<double, kMotors> motor_{};
  double base_energy_ = 0;              // at the current phase's start
  std::array<double, kMotors> base_motor_{};
};

// [{"name", "t_start_s", "t_end_s", "duration_s", "control_periods", "mean_power_w" (null
// without duration), "energy_ws", "energy_by_pair_ws": {front, middle, hind},
// "energy_by_group_ws": {TC, CTr, FTi, BJ}}, ...]
nlohmann::json toJson(const std::vector<PhaseEnergy>& phases);

}  // namespace amos::energetics
