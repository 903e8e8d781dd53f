// Fig. 11: ρ1* per complex obstacle (experiment "complex").
#include "reports/sections/Builders.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "common/Plural.h"
#include "plot/Gnuplot.h"
#include "reports/SectionKit.h"
#include "records/LearnAggregate.h"

namespace amos::reports {
namespace fs = std::filesystem;
using nlohmann::json;

// Fig. 11 (experiment "complex").
std::optional<Section> complexSection(const SectionInput& si) {
  const Inputs& in = si.in;
  Bundle& b = si.b;
  Section s{"fig11", "Fig. 11: ρ1* per complex obstacle", "", "", {}, {}, {}, {}, {}, {}};
  const auto recs = sectionRecords(s, in, "complex", "learn");
  if (recs.empty()) return s;
  std::vector<std::string> order;
  std::map<std::string, std::vector<records::LearnRecord>> runs;
  std::map<std::string, std::string> names;  // params.obstacle_name (amos run), else from the spec
  for (const Record* R : recs) {
    const std::string o = R->paramText("obstacle");
    if (o.empty()) throw InputError(R->where() + ": complex record without params.obstacle");
    if (!runs.count(o)) order.push_back(o);
    if (!R->paramText("obstacle_name").empty()) names[o] = R->paramText("obstacle_name");
    runs[o].push_back(records::LearnRecord::fromJson(R->j));
  }
  // The run's tables' aggregation (records/LearnAggregate.h): over the converged runs.
  std::map<std::string, records::LearnCell> cell;
  for (const auto& [o, rs] : runs) cell[o] = records::aggregateLearning(rs);
  std::vector<std::vector<std::string>> rows;
  Table tab{{"#", "obstacle", "spec", "runs", "converged", "ρ1* (mean ± SD)"}, {}};
  std::string tics;
  auto label = [&](const std::string& o) { return names.count(o) ? names[o] + " (" + shortObstacle(o) + ")" : shortObstacle(o); };
  for (std::size_t i = 0; i < order.size(); ++i) {
    const records::LearnCell& c = cell[order[i]];
    const Stat& st = c.rho1;
    std::string specField = order[i];  // commas would split the CSV field
    std::replace(specField.begin(), specField.end(), ',', ';');
    rows.push_back({std::to_string(i), label(order[i]), specField, std::to_string(c.n), std::to_string(c.n_converged),
                    num(st.mean), num(st.sd)});
    tab.rows.push_back({std::to_string(i + 1), label(order[i]), order[i], std::to_string(c.n), std::to_string(c.n_converged),
                        pm(st, "%.4f")});
    std::string lab = std::to_string(i + 1) + ": " + shortObstacle(order[i]);
    const auto sp = lab.find(' ', lab.find(' ') + 1);  // "1: box" / "8 cm" on two lines
    if (sp != std::string::npos) lab = gpString(lab.substr(0, sp)) + "\\n" + gpString(lab.substr(sp + 1));
    tics += (i ? ", " : "") + std::string("\"") + lab + "\" " + std::to_string(i);
  }
  std::vector<int> nBars;
  for (const auto& o : order) nBars.push_back(cell[o].n);
  const std::string n11 = nText(nBars, "run", "bar");
  double top = 0;
  for (const auto& r : rows) top = std::max(top, std::atof(r[5].c_str()) + (r[6] == "NaN" ? 0.0 : std::atof(r[6].c_str())));
  std::ostringstream g;
  g << "set title \"Learned weight on complex obstacles (mean ± SD; " << gpString(n11) << ")\"\n"
    << "set ylabel \"ρ_1^*\"\nunset xlabel\nset yrange [0:" << num(top > 0 ? top * 1.18 : 1.0, "%.4g")
    << "]\nset boxwidth 0.6\nunset key\nset bmargin 4  # the two-line obstacle names\n"
    << "set xtics (" << tics << ") noenhanced\nset xrange [-0.6:" << order.size() - 0.4 << "]\n"
    << "plot \"fig11.csv\" using 1:6:" << gpZeroIfNaN(7) << " with boxerrorbars lt 3, \\\n"
    << "     \"\" using 1:($6 + " << gpZeroIfNaN(7) << "):(sprintf(\"n = %d\", $4)) with labels offset 0,0.7 font \",13\"\n";
  // Obstacle specs hold commas: fig11.csv writes them with ';' instead.
  s.figures.push_back(b.figure("fig11", "Fig. 11: rho1* per complex obstacle", "",
                               {{"fig11.csv", csvText({"index", "obstacle", "spec", "n", "converged", "rho1_mean", "rho1_sd"},
                                                      rows)}},
                               kDoubleColumnPx, 620, g.str()));
  s.sentence = "The learned weight ρ1* on each complex obstacle (the specs are in the table), mean ± SD over its converged "
               "runs, over all its runs that did not diverge where none converged (" + n11 + ", written above each bar).";
  s.remarks.push_back(runsRemark(in, "complex", n11));
  s.tables.push_back(tab);
  return s;
}

}  // namespace amos::reports
