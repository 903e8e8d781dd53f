// Reading a number under a key path, else under the spellings older amos versions wrote,
// so results already on disk stay readable. The current names follow one convention
// (docs/results.md, "Key names"): lower snake_case, unit suffix in lower case (energy_ws,
// mean_current_a). The old spellings of a trial record's and a trial summary's figures
// (energy_Ws, energy_by_group, energetics.energy_ws, ...) are read by records/TrialRecord.
#pragma once

#include <initializer_list>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace amos::reports {

// A key path: {"overall", "rmse"} is j["overall"]["rmse"].
using KeyPath = std::vector<std::string>;

// The value at a path, or nullptr when a step is missing.
const nlohmann::json* atPath(const nlohmann::json& j, const KeyPath& path);
// The first path (in the order given: current name first, then the old ones) holding a
// number, or NaN.
double firstNumber(const nlohmann::json& j, std::initializer_list<KeyPath> paths);

}  // namespace amos::reports
