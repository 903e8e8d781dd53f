#include "reports/KeyFallback.h"

#include <limits>

namespace amos::reports {

using nlohmann::json;

const json* atPath(const json& j, const KeyPath& path) {
  const json* p = &j;
  for (const std::string& k : path) {
    if (!p->is_object() || !p->contains(k)) return nullptr;
    p = &(*p)[k];
  }
  return p;
}

double firstNumber(const json& j, std::initializer_list<KeyPath> paths) {
  for (const auto& path : paths) {
    const json* p = atPath(j, path);
    if (p && p->is_number()) return p->get<double>();
  }
  return std::numeric_limits<double>::quiet_NaN();
}

const json* firstObject(const json& j, std::initializer_list<KeyPath> paths) {
  for (const auto& path : paths) {
    const json* p = atPath(j, path);
    if (p && p->is_object()) return p;
  }
  return nullptr;
}

double energyWsOf(const json& j) { return firstNumber(j, {{"energy_ws"}, {"energy_Ws"}, {"energetics", "energy_ws"}}); }
double specificResistanceOf(const json& j) {
  return firstNumber(j, {{"specific_resistance"}, {"energetics", "specific_resistance"}});
}
const json* energyByGroupOf(const json& j) {
  return firstObject(j, {{"energy_by_group_ws"}, {"energy_by_group"}, {"energetics", "energy_by_group_ws"}});
}
const json* energyByLegOf(const json& j) {
  return firstObject(j, {{"energy_by_leg_ws"}, {"energy_by_leg"}, {"energetics", "energy_by_leg_ws"}});
}

}  // namespace amos::reports
