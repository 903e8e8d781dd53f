// Where the energy goes: per joint group and per leg (energy records, else single trials).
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

// Energy breakdown per joint group and per leg (energy records, else single trials).
std::optional<Section> breakdownSection(const SectionInput& si) {
  const Inputs& in = si.in;
  Bundle& b = si.b;
  Section s{"energy-breakdown", "Energy per joint group and per leg", "", "", {}, {}, {}, {}, {}, {}};
  struct Cond {
    std::string label;
    std::vector<records::TrialRecord> js;  // records, or trial summaries read as one (their energetics.*)
  };
  std::vector<Cond> conds;
  std::string source;
  {
    std::map<Condition, std::vector<records::TrialRecord>> by;
    nameConditionsIfSeveral(recordsOf(in, "energy", "trial"));
    for (const Record* R : recordsOf(in, "energy", "trial")) {
      records::TrialRecord t = records::TrialRecord::fromJson(R->j);
      if (t.energy_by_group_ws && t.energy_by_leg_ws) by[conditionOf(*R)].push_back(std::move(t));
    }
    // A sweep (several obstacles): ω = 1, the learned weight, on each, and no obstacle; all of
    // its conditions made the bars too thin to see.
    for (const auto& [c, js] : by)
      if (!Condition::named || std::isnan(c.omega) || c.omega == 1.0) conds.push_back({c.label(), js});
    source = Condition::named ? "the energy experiment's trials at ω = 1 on each obstacle and with none, mean over repetitions"
                              : "the energy experiment's trials, mean over repetitions";
  }
  if (conds.empty()) {
    for (const TrialOutput& o : in.trials) {
      records::TrialRecord t = records::TrialRecord::fromJson(o.summary);
      if (t.energy_by_group_ws && t.energy_by_leg_ws) conds.push_back({o.label, {std::move(t)}});
    }
    source = "single trials";
  }
  if (conds.empty()) {
    s.notice = "no energy breakdown (energy_by_group_ws / energy_by_leg_ws) in any energy record or trial summary";
    return s;
  }
  const std::vector<std::string> groups = {"TC", "CTr", "FTi", "BJ"}, legs = {"R0", "R1", "R2", "L0", "L1", "L2", "BJ"};
  std::vector<std::vector<std::string>> rows;
  Table tab{{"Condition"}, {}};
  for (const auto& g : groups) tab.header.push_back(g + " [W·s]");
  for (const auto& l : legs) tab.header.push_back((l == "BJ" ? std::string("BJ (leg view)") : "leg " + l) + " [W·s]");
  const double nc = static_cast<double>(conds.size());
  const double w = std::min(0.8 / nc, 0.25);
  for (std::size_t c = 0; c < conds.size(); ++c) {
    std::vector<std::string> trow = {conds[c].label};
    // A sweep's label ("carpet06, ω = 1") has a comma, which would shift the CSV's columns.
    std::string csvLabel = conds[c].label;
    std::replace(csvLabel.begin(), csvLabel.end(), ',', ';');
    for (int panel = 0; panel < 2; ++panel) {
      const auto& parts = panel == 0 ? groups : legs;
      for (std::size_t p = 0; p < parts.size(); ++p) {
        std::vector<double> v;
        for (const records::TrialRecord& t : conds[c].js) {
          const std::map<std::string, double>& o = panel == 0 ? *t.energy_by_group_ws : *t.energy_by_leg_ws;
          const auto it = o.find(parts[p]);
          if (it != o.end() && !std::isnan(it->second)) v.push_back(it->second);  // (a null entry reads NaN)
        }
        const Stat st = stat(v);
        const double x = static_cast<double>(p) + (static_cast<double>(c) - (nc - 1) / 2) * w;
        rows.push_back({panel == 0 ? "group" : "leg", parts[p], std::to_string(p), csvLabel, std::to_string(c), num(x),
                        std::to_string(st.n), num(st.mean), num(st.sd)});
        trow.push_back(pm(st, "%.1f"));
      }
    }
    tab.rows.push_back(trow);
  }
  std::vector<int> nConds;
  for (const Cond& c : conds) nConds.push_back(static_cast<int>(c.js.size()));
  const std::string nBreak = nText(nConds, "trial", "bar");
  std::ostringstream g;
  g << "set multiplot layout 1,2 title \"Where the energy goes (mean ± SD; " << nBreak << ")\" font \",16\"\n"
    // The key above both panels, in one row (inside the left one it covered a bar).
    // (a sweep's eight conditions take four rows: the panels start lower)
    << "set tmargin at screen " << (conds.size() > 4 ? "0.62" : "0.72") << "\nset key at screen 0.5, screen "
    << (conds.size() > 4 ? "0.795" : "0.855") << " center center horizontal maxcols 4 width -2\n"
    << "set ylabel \"energy [W·s]\"\nset yrange [0:*]\nset boxwidth " << num(w * 0.92) << "\n"
    << "set title \"per joint group\"\nset xlabel \"joint group\"\n" << gaitTics(groups, "xtics") << "set xrange [-0.6:"
    << groups.size() - 0.4 << "]\nplot ";
  for (std::size_t c = 0; c < conds.size(); ++c)
    g << (c ? ", \\\n     " : "") << "\"energy_breakdown.csv\" using (strcol(1) eq \"group\" && $5==" << c
      << " ? $6 : NaN):8:" << gpZeroIfNaN(9) << " with boxerrorbars lt " << (c % 8) + 1 << " title \"" << gpString(conds[c].label)
      << "\" noenhanced";
  g << "\nset title \"per leg (BJ: the backbone joint)\"\nset xlabel \"leg\"\n" << gaitTics(legs, "xtics") << "set xrange [-0.6:"
    << legs.size() - 0.4 << "]\nunset key\nplot ";
  for (std::size_t c = 0; c < conds.size(); ++c)
    g << (c ? ", \\\n     " : "") << "\"energy_breakdown.csv\" using (strcol(1) eq \"leg\" && $5==" << c
      << " ? $6 : NaN):8:" << gpZeroIfNaN(9) << " with boxerrorbars lt " << (c % 8) + 1 << " notitle";
  g << "\nunset multiplot\n";
  s.figures.push_back(b.figure("energy_breakdown", "Energy per joint group and per leg", "",
                               {{"energy_breakdown.csv", csvText({"panel", "part", "part_index", "condition", "condition_index",
                                                                  "x", "n", "energy_mean_ws", "energy_sd_ws"},
                                                                 rows)}},
                               kDoubleColumnPx, 600, g.str()));
  s.remarks.push_back(source == "single trials" ? "Runs: " + nBreak + "." : runsRemark(in, "energy", nBreak));
  s.sentence = "Energy each joint group (TC, CTr, FTi, BJ) and each leg drew from the 5 V bus, from " + source +
               ", mean with SD bars (a figure the paper does not have).";
  s.tables.push_back(tab);
  return s;
}

}  // namespace amos::reports
