// What the figure sections (reports/sections/) share: selecting records, energy conditions,
// gait order and tics, and the sentences stating n and whether the runs were --quick.
#pragma once

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "plot/Gnuplot.h"
#include "reports/Inputs.h"
#include "reports/Section.h"

namespace amos::reports {

std::vector<const Record*> recordsOf(const Inputs& in, const std::string& experiment, const std::string& kind);
// The records a one-experiment section is made from; with none, the section gets a notice
// saying so and the empty list tells the caller to return it.
std::vector<const Record*> sectionRecords(Section& s, const Inputs& in, const std::string& experiment,
                                          const std::string& kind);

// Energy conditions: "none" (no obstacle) or (obstacle, ω), in the order of the obstacle
// name, then ω 0.1, 1, 10, ..., none last. The obstacle's name is shown only when the
// records hold more than one obstacle (a sweep, e.g. of the carpet's run).
struct Condition {
  double omega = kNaN;   // NaN: no obstacle
  std::string obstacle;  // the experiment's obstacle name ("" for none)
  static inline bool named = false;  // set per report: several obstacles among the records
  std::string prefix() const { return named && !obstacle.empty() ? obstacle + ", " : ""; }
  std::string label() const { return std::isnan(omega) ? "no obstacle" : prefix() + "ω = " + num(omega); }
  std::string tex() const { return std::isnan(omega) ? "no obstacle" : prefix() + "$\\omega = " + num(omega) + "$"; }
  bool operator<(const Condition& o) const {
    if (std::isnan(omega) != std::isnan(o.omega)) return !std::isnan(omega);
    if (std::isnan(omega)) return false;
    if (obstacle != o.obstacle) return obstacle < o.obstacle;
    return omega < o.omega;
  }
};
Condition conditionOf(const Record& R);
// Sets Condition::named for these records.
void nameConditionsIfSeveral(const std::vector<const Record*>& recs);

std::string heightCm(double h_m);
std::string shortObstacle(const std::string& spec);
std::string gaitTics(const std::vector<std::string>& gaits, const std::string& axis);
// gnuplot plot clauses, one curve per gait: the rows whose column `pick` is the gait's index,
// x and y from columns `x` and `y`, error bars from column `sd` (0 where it is NaN: one run).
std::string gaitClauses(const std::string& csv, int pick, int x, int y, int sd, const std::string& style,
                        const std::vector<std::string>& gaits);
// The study's gait order, unknown gaits after.
std::vector<std::string> orderedGaits(const std::set<std::string>& present);
// How many runs stand behind each point, bar or cell: "n = 5 trials per cell", "n = 1–5 ...".
std::string nText(const std::vector<int>& ns, const std::string& unit, const std::string& per);
// Whether an experiment's results come from `amos run --quick` (the manifest's command says so).
bool quickRun(const Inputs& in, const std::string& experiment);
// The sentence each experiment's section opens its remarks with: quick or not, and n.
std::string runsRemark(const Inputs& in, const std::string& experiment, const std::string& n);

}  // namespace amos::reports
