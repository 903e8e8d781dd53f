#include "records/LearnRecord.h"

#include <cmath>

#include "records/JsonFields.h"

namespace amos::records {

using nlohmann::json;

void LearnRecord::writeTo(json& rec) const {
  rec["outcome"] = outcome;
  rec["reason"] = reason;
  rec["rho1"] = rho1;
  rec["rho1_right"] = rho1_right;
  rec["rho1_left"] = rho1_left;
  rec["converged"] = converged;
  rec["convergence_time_s"] = std::isfinite(convergence_time_s) ? json(convergence_time_s) : json(nullptr);
  rec["rho1_last_change_s"] = std::isfinite(rho1_last_change_s) ? json(rho1_last_change_s) : json(nullptr);
  rec["time_s"] = time_s;
  rec["trials"] = trials;
  rec["reflexes"] = reflexes;
  rec["successes"] = successes;
  rec["climbs"] = climbs;
  rec["turns"] = turns;
  rec["falls"] = falls;
  rec["lane_exits"] = lane_exits;
  rec["timeouts"] = timeouts;
}

LearnRecord LearnRecord::fromJson(const json& r) {
  LearnRecord l;
  l.outcome = textOr(r, "outcome");
  l.reason = textOr(r, "reason");
  l.rho1 = numberOr(r, "rho1");
  l.rho1_right = numberOr(r, "rho1_right");
  l.rho1_left = numberOr(r, "rho1_left");
  l.converged = isTrue(r, "converged");
  l.convergence_time_s = numberOr(r, "convergence_time_s");
  l.time_s = numberOr(r, "time_s");
  l.rho1_last_change_s = numberOr(r, "rho1_last_change_s");
  if (!r.contains("rho1_last_change_s") && std::isfinite(l.convergence_time_s)) {  // the old spelling
    l.rho1_last_change_s = l.convergence_time_s;
    l.convergence_time_s = l.time_s;
  }
  l.trials = countOr0(r, "trials");
  l.reflexes = countOr0(r, "reflexes");
  l.successes = countOr0(r, "successes");
  l.climbs = countOr0(r, "climbs");
  l.turns = countOr0(r, "turns");
  l.falls = countOr0(r, "falls");
  l.lane_exits = countOr0(r, "lane_exits");
  l.timeouts = countOr0(r, "timeouts");
  return l;
}

}  // namespace amos::records
