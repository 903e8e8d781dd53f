#include "reports/sections/PhaseTable.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "records/TrialRecord.h"
#include "world/ClimbPhases.h"

namespace amos::reports {
namespace {

PhaseCondition aggregate(const std::string& label, const std::string& tag, const std::vector<records::TrialRecord>& ts) {
  PhaseCondition c{label, tag, static_cast<int>(ts.size()), {}};
  struct Samples {
    std::vector<double> duration, power, energy;
    std::array<std::vector<double>, 3> pair;
    std::array<std::vector<double>, 4> group;
  };
  std::map<std::pair<int, std::string>, Samples> by;
  static const char* pairs[3] = {"front", "middle", "hind"};
  static const char* groups[4] = {"TC", "CTr", "FTi", "BJ"};
  auto add = [](std::vector<double>& v, double x) {
    if (std::isfinite(x)) v.push_back(x);
  };
  for (const records::TrialRecord& t : ts)
    for (const records::PhaseRecord& p : *t.phases) {
      Samples& s = by[{phaseOrder(p.name), p.name}];
      add(s.duration, p.duration_s), add(s.power, p.mean_power_w), add(s.energy, p.energy_ws);
      for (int i = 0; i < 3; ++i)
        if (const auto it = p.energy_by_pair_ws.find(pairs[i]); it != p.energy_by_pair_ws.end()) add(s.pair[i], it->second);
      for (int i = 0; i < 4; ++i)
        if (const auto it = p.energy_by_group_ws.find(groups[i]); it != p.energy_by_group_ws.end()) add(s.group[i], it->second);
    }
  for (const auto& [k, s] : by) {
    PhaseStats p{k.second, stat(s.duration), stat(s.power), stat(s.energy), {}, {}};
    for (int i = 0; i < 3; ++i) p.pair[i] = stat(s.pair[i]);
    for (int i = 0; i < 4; ++i) p.group[i] = stat(s.group[i]);
    c.phases.push_back(p);
  }
  return c;
}

}  // namespace

int phaseOrder(const std::string& name) {
  try {
    return static_cast<int>(world::climbPhaseFromName(name));
  } catch (const std::invalid_argument&) {
    return world::kClimbPhases;
  }
}

PhaseTable phaseTable(const Inputs& in) {
  PhaseTable pt;
  const auto recs = recordsOf(in, "energy", "trial");
  nameConditionsIfSeveral(recs);
  std::map<Condition, std::vector<records::TrialRecord>> by;
  std::map<Condition, std::pair<int, std::string>> failed;  // count, outcomes
  for (const Record* R : recs) {
    records::TrialRecord t = records::TrialRecord::fromJson(R->j);
    if (!t.phases) {
      ++pt.without;
      continue;
    }
    const Condition c = conditionOf(*R);
    if (Condition::named && !std::isnan(c.omega) && c.omega != 1.0) continue;  // a sweep: ω = 1 on each obstacle
    if (!t.succeeded()) {
      auto& f = failed[c];
      ++f.first;
      f.second += (f.second.empty() ? "" : ", ") + t.outcome.value_or("?");
      by[c];  // counted among the trials below
      continue;
    }
    by[c].push_back(std::move(t));
  }
  for (const auto& [c, ts] : by) {
    const int bad = failed.count(c) ? failed.at(c).first : 0;
    if (bad)
      pt.failed += (pt.failed.empty() ? "" : "; ") + std::to_string(bad) + " of " + std::to_string(bad + ts.size()) + " at " +
                   c.label() + " (" + failed.at(c).second + ")";
    if (ts.empty()) continue;
    pt.conds.push_back(aggregate(c.label(), std::isnan(c.omega) ? "none" : c.prefix() + num(c.omega), ts));
  }
  if (!pt.conds.empty() || !pt.failed.empty()) return pt;
  for (const TrialOutput& o : in.trials) {
    records::TrialRecord t = records::TrialRecord::fromJson(o.summary);
    if (t.phases) pt.conds.push_back(aggregate(o.label, o.label, {std::move(t)}));
  }
  pt.single = !pt.conds.empty();
  return pt;
}

}  // namespace amos::reports
