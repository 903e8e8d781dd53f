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

}  // namespace amos::reports
