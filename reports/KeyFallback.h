// Reading a value under its current key, else under the spellings older amos versions
// wrote, so results already on disk stay readable. The current names follow one
// convention (docs/results.md, "Key names"): lower snake_case, unit suffix in lower case
// (energy_ws, mean_current_a). Older files used energy_Ws, mean_current_A, mean_power_W,
// energy_by_group / energy_by_leg (records), P_t_mean_ws / P_t_sd_ws (energy study), and
// repeated energy figures inside a trial summary's "energetics" object.
#pragma once

#include <initializer_list>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace amos::reports {

// A key path: {"energetics", "energy_by_group_ws"} is j["energetics"]["energy_by_group_ws"].
using KeyPath = std::vector<std::string>;

// The value at a path, or nullptr when a step is missing.
const nlohmann::json* atPath(const nlohmann::json& j, const KeyPath& path);
// The first path (in the order given: current name first, then the old ones) holding a
// number, or NaN; holding an object, or nullptr.
double firstNumber(const nlohmann::json& j, std::initializer_list<KeyPath> paths);
const nlohmann::json* firstObject(const nlohmann::json& j, std::initializer_list<KeyPath> paths);

// A trial's (or a trial record's) figures under any of the layouts amos has written.
double energyWsOf(const nlohmann::json& j);             // energy_ws
double specificResistanceOf(const nlohmann::json& j);   // specific_resistance
const nlohmann::json* energyByGroupOf(const nlohmann::json& j);  // energy_by_group_ws
const nlohmann::json* energyByLegOf(const nlohmann::json& j);    // energy_by_leg_ws

}  // namespace amos::reports
