// Experiment 6 over the carpet's drape (energy records of carpet obstacles with several runs L).
#include "reports/sections/Builders.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "common/Plural.h"
#include "plot/Gnuplot.h"
#include "reports/SectionKit.h"
#include "records/TrialRecord.h"

namespace amos::reports {
namespace fs = std::filesystem;
using nlohmann::json;

// Sensitivity of experiment 6 to the carpet's drape: P_t, epsilon and time per omega
// against the run L of the carpet obstacles (data/experiments/energy_carpet_sweep.json).
std::optional<Section> energySweepSection(const SectionInput& si) {
  const Inputs& in = si.in;
  Bundle& b = si.b;
  Section s{"energy-sweep", "Experiment 6 over the carpet's drape", "", "", {}, {}, {}, {}, {}, {}};
  // (omega, run) -> P_t, epsilon, time of each trial
  std::map<std::pair<double, double>, std::array<std::vector<double>, 3>> by;
  std::set<double> runs;
  int failed = 0;
  for (const Record* R : recordsOf(in, "energy", "trial")) {
    const std::string spec = R->paramText("obstacle");
    if (spec.rfind("carpet:", 0) != 0) continue;
    double run = 0.06;  // the kind's default
    const auto at = spec.find("run=");
    if (at != std::string::npos) run = std::atof(spec.c_str() + at + 4);
    const double w = std::isnan(R->param("omega")) ? 1.0 : R->param("omega");
    auto& v = by[{w, run}];
    const records::TrialRecord t = records::TrialRecord::fromJson(R->j);
    runs.insert(run);
    if (!t.succeeded()) {  // as Table 1: only the trials that walked the 1 m
      ++failed;
      continue;
    }
    const double vals[3] = {records::valueOrNaN(t.energy_ws), records::valueOrNaN(t.specific_resistance),
                            records::valueOrNaN(t.time_s)};
    for (int k = 0; k < 3; ++k)
      if (std::isfinite(vals[k])) v[k].push_back(vals[k]);
  }
  if (runs.size() < 2) return std::nullopt;  // not a sweep: no section (the plain experiment has Table 1 and Fig. 14)
  std::vector<std::vector<std::string>> csv;
  std::set<double> omegas;
  Table t{{"ω", "run L [cm]", "n", "P_t [W·s]", "ε", "time [s]"}, {}};
  for (const auto& [key, v] : by) {
    const Stat e = stat(v[0]), x = stat(v[1]), tm = stat(v[2]);
    omegas.insert(key.first);
    csv.push_back({num(key.first), num(key.second * 100), std::to_string(e.n), num(e.mean), num(e.sd), num(x.mean),
                   num(x.sd), num(tm.mean), num(tm.sd)});
    t.rows.push_back({num(key.first), num(key.second * 100, "%.3g"), std::to_string(e.n), pm(e, "%.1f"), pm(x, "%.2f"),
                      pm(tm, "%.1f")});
  }
  const std::string data = csvText({"omega", "run_cm", "n", "energy_mean_ws", "energy_sd_ws", "epsilon_mean",
                                    "epsilon_sd", "time_mean_s", "time_sd_s"},
                                   csv);
  std::vector<int> nPoints;
  for (const auto& r : csv) nPoints.push_back(std::stoi(r[2]));
  const std::string nSweep = nText(nPoints, "trial", "point");
  std::ostringstream g;
  g << "set multiplot layout 1,3 title \"Experiment 6 against the carpet's run L (11 cm obstacle; " << nSweep << ")\"\n"
    << "set xlabel \"carpet run L [cm]\"\nset xtics 10\nset logscale y\nset key top right\n";
  // Log scale: weak leaning on a short drape costs an order of magnitude more.
  const char* panels[3][3] = {{"P_t [W s]", "4", "5"}, {"specific resistance ε", "6", "7"}, {"time to 1 m [s]", "8", "9"}};
  for (int k = 0; k < 3; ++k) {
    const auto& p = panels[k];
    if (k > 0) g << "unset key\n";  // one key, in the first panel
    g << "set ylabel \"" << p[0] << "\"\nplot ";
    int i = 0;
    for (double w : omegas) {
      g << (i ? ", \\\n     " : "") << "\"energy_sweep.csv\" using ($1==" << num(w) << " ? $2 : 1/0):" << p[1] << ":"
        << p[2] << " with yerrorlines lt " << (i + 1) << " pt 7 title \"ω = " << num(w) << "\"";
      ++i;
    }
    g << "\n";
  }
  g << "unset multiplot\n";
  s.figures.push_back(b.figure("energy_sweep", "Experiment 6 against the carpet's run L", "",
                               {{"energy_sweep.csv", data}}, kDoubleColumnPx, 520, g.str()));
  b.write("tables/energy_sweep.csv", data);
  s.tables.push_back(t);
  s.files = {{"CSV", "tables/energy_sweep.csv"}};
  s.sentence = "Energy P_t, specific resistance ε and time of the 1 m trial per ω (the factor on ρ1) against the horizontal "
               "run L of the carpet's drape in front of the 11 cm box (L = 0: a carpet-covered step), mean ± SD over the "
               "repetitions; the paper gives no L (docs/model.md, docs/energetics.md).";
  s.remarks.push_back(runsRemark(in, "energy", nSweep));
  if (failed)
    s.remarks.push_back(amos::plural(failed, "trial") + " that did not succeed (lane exits, reflexes, timeouts) " +
                        (failed == 1 ? "is" : "are") + " left out of the points, as of Table 1.");
  return s;
}

}  // namespace amos::reports
