#include "energetics/PhaseEnergy.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace amos::energetics {

const char* legPairName(int pair) {
  static const char* n[kLegPairs] = {"front", "middle", "hind"};
  return pair >= 0 && pair < kLegPairs ? n[pair] : "?";
}

double PhaseEnergy::meanPower_w() const {
  return duration_s() > 0 ? energy_ws / duration_s() : std::numeric_limits<double>::quiet_NaN();
}

std::array<double, kJointGroups> PhaseEnergy::energyByGroup() const {
  std::array<double, kJointGroups> g{};
  for (int m = 0; m < kMotors; ++m) g[static_cast<int>(motorKind(m))] += energy_by_motor_ws[m];
  return g;
}

std::array<double, kLegPairs> PhaseEnergy::energyByPair() const {
  std::array<double, kLegPairs> p{};
  for (int m = 0; m < kMotors; ++m)
    if (const int leg = motorLeg(m); leg >= 0) p[leg % 3] += energy_by_motor_ws[m];  // R0/L0 -> 0, R1/L1 -> 1, ...
  return p;
}

void PhaseEnergySplit::start(double t0_s, const EnergyAccumulator& totals) {
  phases_.clear();
  t_ = t0_s;
  energy_ = base_energy_ = totals.energy();
  motor_ = base_motor_ = totals.motorEnergy();
}

void PhaseEnergySplit::enter(const std::string& phase) {
  if (!phases_.empty() && phases_.back().name == phase) return;
  for (const PhaseEnergy& p : phases_)
    if (p.name == phase)
      throw std::invalid_argument("PhaseEnergySplit: phase '" + phase + "' again after '" + phases_.back().name +
                                  "' (phases only advance)");
  PhaseEnergy p;
  p.name = phase;
  p.t_start_s = p.t_end_s = t_;
  phases_.push_back(p);
  base_energy_ = energy_;
  base_motor_ = motor_;
}

void PhaseEnergySplit::addPeriod(const std::string& phase, double t_end_s, const EnergyAccumulator& totals) {
  if (!(t_end_s > t_))
    throw std::invalid_argument("PhaseEnergySplit: a period ending at " + std::to_string(t_end_s) + " s, not after " +
                                std::to_string(t_) + " s");
  enter(phase);
  PhaseEnergy& p = phases_.back();
  ++p.periods;
  p.t_end_s = t_ = t_end_s;
  energy_ = totals.energy();
  motor_ = totals.motorEnergy();
  p.energy_ws = energy_ - base_energy_;
  for (int m = 0; m < kMotors; ++m) p.energy_by_motor_ws[m] = motor_[m] - base_motor_[m];
}

nlohmann::json toJson(const std::vector<PhaseEnergy>& phases) {
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json a = nlohmann::json::array();
  for (const PhaseEnergy& p : phases) {
    nlohmann::json pairs = nlohmann::json::object(), groups = nlohmann::json::object();
    const auto bp = p.energyByPair();
    const auto bg = p.energyByGroup();
    for (int i = 0; i < kLegPairs; ++i) pairs[legPairName(i)] = num(bp[i]);
    for (int i = 0; i < kJointGroups; ++i) groups[jointGroupName(i)] = num(bg[i]);
    a.push_back({{"name", p.name},
                 {"t_start_s", p.t_start_s},
                 {"t_end_s", p.t_end_s},
                 {"duration_s", p.duration_s()},
                 {"control_periods", p.periods},
                 {"mean_power_w", num(p.meanPower_w())},
                 {"energy_ws", num(p.energy_ws)},
                 {"energy_by_pair_ws", pairs},
                 {"energy_by_group_ws", groups}});
  }
  return a;
}

}  // namespace amos::energetics
