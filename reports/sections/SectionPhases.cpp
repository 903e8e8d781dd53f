// Energy by phase of the climb (issue 30's instrument): stacked bars of each condition's
// energy per phase, and per phase the energy of each leg pair and the BJ, with the table
// of every phase's time, power and energy (reports/sections/PhaseTable.h).
#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

#include "common/Plural.h"
#include "plot/Gnuplot.h"
#include "reports/sections/Builders.h"
#include "reports/sections/PhaseTable.h"

namespace amos::reports {

std::optional<Section> phasesSection(const SectionInput& si) {
  const PhaseTable pt = phaseTable(si.in);
  // Records written before phases existed (the committed study's) make no section: their
  // bundles stay as they were; a run made since has phases in every trial record.
  if (pt.conds.empty() && pt.failed.empty()) return std::nullopt;
  Bundle& b = si.b;
  Section s{"energy-phases", "Energy by phase of the climb", "", "", {}, {}, {}, {}, {}, {}};
  if (pt.conds.empty()) {
    s.notice = "no successful energy trial with phases (left out: " + pt.failed + ")";
    return s;
  }
  // The phases present, in the climb's order.
  std::vector<std::string> phases;
  for (const PhaseCondition& c : pt.conds)
    for (const PhaseStats& p : c.phases)
      if (std::find(phases.begin(), phases.end(), p.phase) == phases.end()) phases.push_back(p.phase);
  std::stable_sort(phases.begin(), phases.end(),
                   [](const std::string& x, const std::string& y) { return phaseOrder(x) < phaseOrder(y); });
  const std::vector<std::string> parts = {"front", "middle", "hind", "BJ"};
  Table tab{{"Condition", "phase", "n", "time [s]", "mean power [W]", "energy [W·s]", "front legs [W·s]", "middle legs [W·s]",
             "hind legs [W·s]", "TC [W·s]", "CTr [W·s]", "FTi [W·s]", "BJ [W·s]"},
            {}};
  std::vector<std::vector<std::string>> csv, fig;
  const double nc = static_cast<double>(pt.conds.size());
  const double w = std::min(0.8 / nc, 0.25);
  std::vector<int> nTrials;
  for (std::size_t c = 0; c < pt.conds.size(); ++c) {
    const PhaseCondition& C = pt.conds[c];
    nTrials.push_back(C.trials);
    std::string label = C.label, tag = C.tag;  // (a sweep's "carpet06, ω = 1" would shift the CSV's columns)
    std::replace(label.begin(), label.end(), ',', ';');
    std::replace(tag.begin(), tag.end(), ',', ';');
    double stack = 0;
    for (const PhaseStats& p : C.phases) {
      std::vector<std::string> row = {C.label, p.phase, std::to_string(p.energy.n), pm(p.duration, "%.1f"), pm(p.power, "%.1f"),
                                      pm(p.energy, "%.1f")};
      std::vector<std::string> crow = {label, p.phase, std::to_string(p.energy.n)};
      for (const Stat* st : {&p.duration, &p.power, &p.energy}) crow.push_back(num(st->mean)), crow.push_back(num(st->sd));
      for (const Stat& st : p.pair) row.push_back(pm(st, "%.1f")), crow.push_back(num(st.mean)), crow.push_back(num(st.sd));
      for (const Stat& st : p.group) row.push_back(pm(st, "%.1f")), crow.push_back(num(st.mean)), crow.push_back(num(st.sd));
      tab.rows.push_back(row);
      csv.push_back(crow);
      const int k = static_cast<int>(std::find(phases.begin(), phases.end(), p.phase) - phases.begin());
      const double e = std::isfinite(p.energy.mean) ? p.energy.mean : 0;
      fig.push_back({"phase", label, tag, std::to_string(c), p.phase, std::to_string(k), std::to_string(k), num(static_cast<double>(c)),
                     num(stack), num(stack + e), std::to_string(p.energy.n)});
      stack += e;
      // Right panel: this phase's bar of condition c, stacked front, middle, hind, BJ.
      const double x = static_cast<double>(k) + (static_cast<double>(c) - (nc - 1) / 2) * w;
      double y = 0;
      for (std::size_t q = 0; q < parts.size(); ++q) {
        const double v = q < 3 ? p.pair[q].mean : p.group[3].mean;
        const double d = std::isfinite(v) ? v : 0;
        fig.push_back({"pair", label, tag, std::to_string(c), p.phase, std::to_string(k), std::to_string(q), num(x), num(y),
                       num(y + d), std::to_string(p.energy.n)});
        y += d;
      }
    }
  }
  std::vector<std::string> header = {"condition", "phase", "n"};
  for (const auto& [f, unit] : std::vector<std::pair<std::string, std::string>>{
           {"time", "s"}, {"power", "w"}, {"energy", "ws"}, {"front", "ws"}, {"middle", "ws"}, {"hind", "ws"}, {"tc", "ws"},
           {"ctr", "ws"}, {"fti", "ws"}, {"bj", "ws"}})  // the unit last (docs/results.md, "Key names")
    header.push_back(f + "_mean_" + unit), header.push_back(f + "_sd_" + unit);
  b.write("tables/energy_phases.csv", csvText(header, csv));
  b.write("tables/energy_phases.md", tab.md());
  const std::string n = nText(nTrials, "trial", pt.single ? "bar" : "condition");
  const double bw = std::max(0.25, 0.6 / std::max(1.0, nc / 4));
  std::ostringstream g;
  g << "set multiplot layout 1,2 title \"Energy by phase of the climb (mean over trials; " << gpString(n) << ")\" font \",16\"\n"
    << "set ylabel \"energy [W·s]\"\nset yrange [0:*]\nset key outside below center horizontal maxcols 3 width -2 noenhanced\n"
    << "set style fill solid 0.85 border lc rgb \"#444444\"\n";
  // Left: one bar per condition, its phases stacked in order.
  g << "set title \"per condition, stacked by phase\"\nset xlabel \"" << (pt.single ? "" : "ω (factor on ρ_1); none: no obstacle")
    << "\"\nset xtics (";
  for (std::size_t c = 0; c < pt.conds.size(); ++c) g << (c ? ", " : "") << "\"" << gpString(pt.conds[c].tag) << "\" " << c;
  g << ")" << (pt.single ? " rotate by -30 noenhanced" : " norotate noenhanced") << "\nset xrange [-0.6:" << nc - 0.4 << "]\nplot ";
  for (std::size_t k = 0; k < phases.size(); ++k)
    g << (k ? ", \\\n     " : "") << "\"energy_phases.csv\" using (strcol(1) eq \"phase\" && $7==" << k << " ? $8 : NaN):(($9+$10)/2):($8-"
      << num(bw / 2) << "):($8+" << num(bw / 2) << "):9:10 with boxxyerror lt " << k % 8 + 1 << " title \"" << gpString(phases[k])
      << "\"";
  // Right: per phase, one bar per condition (left to right as on the left), stacked by leg pair.
  g << "\nset title \"per phase and condition, by leg pair\"\nset xlabel \"\"\nset xtics (";
  for (std::size_t k = 0; k < phases.size(); ++k) g << (k ? ", " : "") << "\"" << gpString(phases[k]) << "\" " << k;
  g << ") rotate by -30 noenhanced\nset xrange [-0.6:" << phases.size() - 0.4 << "]\nplot ";
  for (std::size_t q = 0; q < parts.size(); ++q)
    g << (q ? ", \\\n     " : "") << "\"energy_phases.csv\" using (strcol(1) eq \"pair\" && $7==" << q << " ? $8 : NaN):(($9+$10)/2):($8-"
      << num(w * 0.46) << "):($8+" << num(w * 0.46) << "):9:10 with boxxyerror lt " << q + 5 << " title \""
      << (q < 3 ? parts[q] + " legs" : std::string("BJ")) << "\"";
  g << ", \\\n     \"\" using (strcol(1) eq \"pair\" && $7==3 ? $8 : NaN):10:3 with labels rotate by 90 left offset 0,0.4 font \",9\" "
       "noenhanced notitle\nunset multiplot\n";
  s.figures.push_back(b.figure("energy_phases", "Energy by phase of the climb", "",
                               {{"energy_phases.csv", csvText({"panel", "condition", "tag", "condition_index", "phase", "phase_index",
                                                               "part_index", "x", "lo_ws", "hi_ws", "n"},
                                                              fig)}},
                               kDoubleColumnPx, 620, g.str()));
  s.sentence = "The trial's energy P_t split by the phases of the climb (approach; front legs onto the obstacle; trunk over the "
               "face, until the middle legs are up; hind legs up; walking on; walking for no obstacle), judged online from the "
               "feet and the trunk against the obstacle's face (docs/energetics.md, \"Energy by phase\"). Left: each condition's "
               "mean energy per phase, stacked; right: per phase, the energy of the front, middle and hind leg pairs and the BJ. "
               "The table gives mean ± SD over the trials of each phase's time, mean power and energy, per leg pair and per "
               "joint group; n counts the trials that reached the phase.";
  s.tables.push_back(tab);
  s.files = {{"CSV", "tables/energy_phases.csv"}, {"Markdown", "tables/energy_phases.md"}};
  s.remarks.push_back(pt.single ? "Runs: " + n + " (single trials)." : runsRemark(si.in, "energy", n));
  if (!pt.single && Condition::named) s.remarks.push_back("A sweep: ω = 1 on each obstacle and no obstacle.");
  if (!pt.failed.empty())
    s.remarks.push_back("Left out, as trials that did not walk the 1 m (as in Table 1): " + pt.failed + ".");
  if (pt.without)
    s.remarks.push_back(amos::plural(pt.without, "energy record") + " without phases (written before they existed) " +
                        (pt.without == 1 ? "was" : "were") + " left out.");
  return s;
}

}  // namespace amos::reports
