#include "records/SameRun.h"

namespace amos::records {

bool sameRun(const nlohmann::json& a, const nlohmann::json& b) {
  if (a == b) return true;
  if (!a.is_object() || !b.is_object()) return false;
  nlohmann::json x = a, y = b;
  for (const char* k : kTimingFields) x.erase(k), y.erase(k);
  return x == y;
}

}  // namespace amos::records
