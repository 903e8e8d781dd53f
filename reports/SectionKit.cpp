// Helpers every figure section shares (reports/SectionKit.h).
#include "reports/SectionKit.h"

#include <algorithm>
#include <sstream>

#include "common/Plural.h"
#include "plot/Gnuplot.h"
#include "world/Gaits.h"
#include "world/Obstacles.h"

namespace amos::reports {
using nlohmann::json;

// Selections of records.
std::vector<const Record*> recordsOf(const Inputs& in, const std::string& experiment, const std::string& kind) {
  std::vector<const Record*> out;
  for (const ResultsDir& r : in.results)
    for (const Record& R : r.records)
      if (R.experiment == experiment && R.kind == kind) out.push_back(&R);
  return out;
}

std::vector<const Record*> sectionRecords(Section& s, const Inputs& in, const std::string& experiment,
                                          const std::string& kind) {
  std::vector<const Record*> recs = recordsOf(in, experiment, kind);
  if (recs.empty()) s.notice = "no records of experiment \"" + experiment + "\" among the inputs";
  return recs;
}

Condition conditionOf(const Record& R) {
  const std::string obstacle = R.paramText("obstacle"), config = R.paramText("config");
  const double h = R.param("h_m");
  if (obstacle == "none" || config == "none" || config == "no-obstacle" || config == "flat" || h == 0) return {kNaN, ""};
  const double w = R.param("omega");
  std::string name = R.paramText("obstacle_name");
  if (name.empty()) {  // records without a name: the spec, with no commas (it goes into CSV cells)
    name = obstacle;
    std::replace(name.begin(), name.end(), ',', ';');
  }
  return {std::isnan(w) ? 1.0 : w, name};
}
// Sets Condition::named for these records.
void nameConditionsIfSeveral(const std::vector<const Record*>& recs) {
  std::set<std::string> names;
  for (const Record* R : recs) {
    const Condition c = conditionOf(*R);
    if (!std::isnan(c.omega)) names.insert(c.obstacle);
  }
  Condition::named = names.size() > 1;
}

std::string heightCm(double h_m) { return num(h_m * 100, "%.3g"); }

std::string shortObstacle(const std::string& spec) { return world::shortObstacleLabel(spec); }

std::string gaitTics(const std::vector<std::string>& gaits, const std::string& axis) {
  std::string s = "set " + axis + " (";
  for (std::size_t i = 0; i < gaits.size(); ++i) s += (i ? ", " : "") + std::string("\"") + gpString(gaits[i]) + "\" " + std::to_string(i);
  return s + ")\n";
}

// gnuplot plot clauses, one curve per gait: the rows whose column `pick` is the gait's index,
// x and y from columns `x` and `y`, error bars from column `sd` (0 where it is NaN: one run).
std::string gaitClauses(const std::string& csv, int pick, int x, int y, int sd, const std::string& style,
                        const std::vector<std::string>& gaits) {
  std::ostringstream g;
  for (std::size_t ig = 0; ig < gaits.size(); ++ig)
    g << (ig ? ", \\\n     " : "") << "\"" << csv << "\" using ($" << pick << "==" << ig << " ? $" << x << " : NaN):" << y
      << ":" << gpZeroIfNaN(sd) << " with " << style << " lt " << (ig % 6) + 1 << " title \""
      << gpString(gaits[ig]) << "\"";
  return g.str();
}

std::vector<std::string> orderedGaits(const std::set<std::string>& present) {
  std::vector<std::string> out;
  for (const std::string& g : gaitNames())
    if (present.count(g)) out.push_back(g);
  for (const std::string& g : present)
    if (gaitIndex(g) < 0) out.push_back(g);
  return out;
}

// How many runs stand behind each point, bar or cell, from the data: "n = 5 trials per cell",
// "n = 1–5 trials per cell" when they differ.
std::string nText(const std::vector<int>& ns, const std::string& unit, const std::string& per) {
  if (ns.empty()) return "n = 0 " + unit + "s";
  const int lo = *std::min_element(ns.begin(), ns.end()), hi = *std::max_element(ns.begin(), ns.end());
  return "n = " + (lo == hi ? amos::plural(lo, unit) : std::to_string(lo) + "–" + std::to_string(hi) + " " + unit + "s") +
         " per " + per;
}

// Whether the results of an experiment come from `amos run --quick` (the experiment file's
// small version, not the study's protocol): the manifest's recorded command says so.
bool quickRun(const Inputs& in, const std::string& experiment) {
  for (const ResultsDir& r : in.results) {
    bool holds = false;
    for (const Record& R : r.records) holds = holds || R.experiment == experiment;
    if (!holds || !r.manifest.is_object()) continue;
    if (r.manifest.contains("quick") && r.manifest["quick"] == true) return true;
    if (r.manifest.contains("command") && r.manifest["command"].is_array())
      for (const json& a : r.manifest["command"])
        if (a == "--quick") return true;
  }
  return false;
}

// The sentence each experiment's section opens its remarks with: quick or not, and n.
std::string runsRemark(const Inputs& in, const std::string& experiment, const std::string& n) {
  return quickRun(in, experiment) ? "Quick run (amos run " + experiment + " --quick, not the study's protocol): " + n + "."
                                  : "Runs: " + n + ".";
}

}  // namespace amos::reports
