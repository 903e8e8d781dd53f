// Fig. 12 A–C: success rate over obstacle height × gait, one panel per BJC configuration.
#include "reports/sections/HeatmapCells.h"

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

HeatmapCells heatmapCells(const std::vector<const Record*>& recs) {
  HeatmapCells out;
  auto& by = out.by;
  std::set<double> heights;
  std::set<std::string> gaitSet;
  for (const Record* R : recs) {
    const double h = R->param("h_m");
    const std::string g = gaitOf(*R);
    if (std::isnan(h) || g.empty()) throw InputError(R->where() + ": heatmap record without params.h_m and params.gait/c");
    std::string cfg = R->paramText("config");
    if (cfg.empty()) cfg = "learned";
    const double hr = std::round(h * 1e5) / 1e5;
    HeatmapCell& c = by[cfg][{hr, g}];
    ++c.n;
    c.ok += records::TrialRecord::fromJson(R->j).succeeded();
    heights.insert(hr);
    gaitSet.insert(g);
  }
  out.gaits = orderedGaits(gaitSet);
  out.heights.assign(heights.begin(), heights.end());
  std::vector<std::string>& configs = out.configs;
  for (const char* c : {"learned", "learned-x5", "off"})
    if (by.count(c)) configs.push_back(c);
  for (const auto& [c, _] : by)
    if (std::find(configs.begin(), configs.end(), c) == configs.end()) configs.push_back(c);
  return out;
}

// Fig. 12 A-C (experiment "heatmap").
std::optional<Section> heatmapSection(const SectionInput& si) {
  const Inputs& in = si.in;
  Bundle& b = si.b;
  Section s{"fig12", "Fig. 12 A–C: success rate over obstacle height × gait", "", "", {}, {}, {}, {}, {}, {}};
  const auto recs = sectionRecords(s, in, "heatmap", "trial");
  if (recs.empty()) return s;
  const HeatmapCells hc = heatmapCells(recs);
  auto by = hc.by;
  const std::vector<std::string>& gaits = hc.gaits;
  const std::vector<double>& hs = hc.heights;
  const std::vector<std::string>& configs = hc.configs;
  using Cell = HeatmapCell;
  auto configTitle = [](const std::string& c) {
    if (c == "learned") return std::string("BJC with the learned weights ρ_1^*");
    if (c == "learned-x5") return std::string("BJC with 5 × the learned weights");
    if (c == "off") return std::string("BJC off");
    return "configuration " + c;
  };
  std::vector<std::vector<std::string>> rows;
  Table tab{{"Configuration", "h [cm]"}, {}};
  for (const auto& g : gaits) tab.header.push_back(g);
  for (std::size_t p = 0; p < configs.size(); ++p) {
    for (std::size_t ih = 0; ih < hs.size(); ++ih) {
      std::vector<std::string> trow = {configs[p], heightCm(hs[ih])};
      for (std::size_t ig = 0; ig < gaits.size(); ++ig) {
        const auto it = by[configs[p]].find({hs[ih], gaits[ig]});
        if (it == by[configs[p]].end()) {
          trow.push_back("–");
          continue;
        }
        const Cell& c = it->second;
        const double rate = static_cast<double>(c.ok) / c.n;
        rows.push_back({configs[p], std::to_string(p), heightCm(hs[ih]), std::to_string(ih), gaits[ig], std::to_string(ig),
                        std::to_string(c.n), std::to_string(c.ok), num(rate, "%.4f")});
        trow.push_back(num(rate, "%.2f") + " (" + std::to_string(c.ok) + "/" + std::to_string(c.n) + ")");
      }
      tab.rows.push_back(trow);
    }
  }
  const int np = static_cast<int>(configs.size());
  const int H = 90 + np * (150 + 48 * static_cast<int>(gaits.size()));
  const int W = kDoubleColumnPx;
  // n of each cell: in the panel titles; when the cells differ, also in every cell.
  std::vector<int> nCells;
  for (const auto& r : rows) nCells.push_back(std::stoi(r[6]));
  const bool sameN = std::adjacent_find(nCells.begin(), nCells.end(), std::not_equal_to<int>()) == nCells.end();
  const std::string nHeat = nText(nCells, "trial", "cell");
  const std::string cellLabel = sameN ? "sprintf(\"%.2f\", $9)" : "sprintf(\"%.2f\\n{/*0.8 n=%d}\", $9, $7)";
  std::ostringstream g;
  // The colour bar stands once, right of the panels, with its label beside it (inside the
  // canvas: the label of a user-placed colour box falls off the right edge otherwise).
  g << "set cbrange [0:1]\nset cblabel \"success rate\" offset -0.5,0\nset cbtics 0.2\n"
    << "set colorbox user origin screen 0.85, screen 0.10 size screen 0.022, screen 0.74\n"
    << "set lmargin at screen 0.19\nset rmargin at screen 0.82\nunset key\nunset grid\nset border 15\nset tics scale 0\n"
    << "set xlabel \"obstacle height h [cm]\"\nset ylabel \"gait\"\n" << gaitTics(gaits, "ytics") << "set xtics (";
  for (std::size_t i = 0; i < hs.size(); ++i) g << (i ? ", " : "") << "\"" << heightCm(hs[i]) << "\" " << i;
  g << ")\nset xrange [-0.5:" << hs.size() - 0.5 << "]\nset yrange [-0.5:" << gaits.size() - 0.5 << "]\n"
    << "set multiplot layout " << np << ",1 title \"Success rate (goal reached without the reflex in time; " << nHeat
    << ")\" font \",16\"\n";
  for (int p = 0; p < np; ++p) {
    const char letter = static_cast<char>('A' + p);
    g << "set title \"" << letter << ": " << gpString(configTitle(configs[p])) << "\"\n"
      << "plot \"fig12.csv\" using ($2==" << p << " ? $4 : NaN):6:(0.5):(0.5):9 with boxxyerror fs solid 1.0 noborder fc palette";
    // A label clause only where it has cells: gnuplot 5.4 crashes on `with labels` without a
    // single valid point in a one-line file.
    bool dark = false, light = false;
    for (const auto& r : rows)
      if (r[1] == std::to_string(p)) (std::atof(r[8].c_str()) < 0.55 ? dark : light) = true;
    if (dark)
      g << ", \\\n     \"\" using ($2==" << p << " && $9<0.55 ? $4 : NaN):6:(" << cellLabel
        << ") with labels tc rgb \"white\" font \",13\"";
    if (light)
      g << ", \\\n     \"\" using ($2==" << p << " && $9>=0.55 ? $4 : NaN):6:(" << cellLabel
        << ") with labels tc rgb \"black\" font \",13\"";
    g << "\n";
  }
  g << "unset multiplot\n";
  s.figures.push_back(b.figure("fig12", "Fig. 12 A-C: success-rate heatmaps", "",
                               {{"fig12.csv", csvText({"config", "panel", "h_cm", "h_index", "gait", "gait_index", "n",
                                                       "successes", "success_rate"},
                                                      rows)}},
                               W, H, g.str()));
  s.sentence = "Success rate per obstacle height and gait (one panel per configuration, one colour scale): a trial "
               "succeeds when the robot gets over the obstacle without the reflex and reaches the goal in time; cells "
               "without trials are blank.";
  s.remarks.push_back(runsRemark(in, "heatmap", nHeat));
  s.tables.push_back(tab);
  return s;
}

}  // namespace amos::reports
