// One phase of a trial's climb as its record holds it (the `phases` array of a trial record
// or summary; energetics/PhaseEnergy.h writes it, docs/results.md describes it): name, time
// span, energy, mean power, and the energy per leg pair and per joint group.
#pragma once

#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace amos::records {

struct PhaseRecord {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::string name;
  // NaN where the record holds no number (null, absent, another type).
  double t_start_s = kNaN, t_end_s = kNaN, duration_s = kNaN, mean_power_w = kNaN, energy_ws = kNaN;
  std::optional<long> control_periods;
  std::map<std::string, double> energy_by_pair_ws, energy_by_group_ws;  // front/middle/hind; TC/CTr/FTi/BJ
  nlohmann::json other = nlohmann::json::object();  // keys not typed here, written back unchanged

  nlohmann::json toJson() const;
};

// The phases of a `phases` value: nullopt unless it is an array of objects that each have a
// string "name" (then the record keeps the value untyped).
std::optional<std::vector<PhaseRecord>> phasesFromJson(const nlohmann::json& value);
nlohmann::json phasesToJson(const std::vector<PhaseRecord>& phases);

}  // namespace amos::records
