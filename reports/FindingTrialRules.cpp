// The rules of the trial experiments' claims (Fig. 12, experiment 5, Table 1;
// reports/FindingKit.h), from heatmapCells, the transfer records and energyTable, as their
// sections.
#include <algorithm>
#include <cmath>
#include <set>

#include "common/Plural.h"
#include "plot/Gnuplot.h"
#include "records/TrialRecord.h"
#include "reports/FindingKit.h"
#include "reports/SectionKit.h"
#include "reports/Welch.h"
#include "reports/sections/EnergyTable.h"
#include "reports/sections/HeatmapCells.h"

namespace amos::reports::findings {

namespace {
// The energies P_t of the successful trials at ω (NaN-free), from Table 1's samples.
const std::vector<double>* energiesAt(const EnergyTable& e, double omega) {
  for (const auto& [c, v] : e.samples)
    if (!std::isnan(c.omega) && std::abs(c.omega - omega) < 1e-9) return &v[0];
  return nullptr;
}

Finding energyCompare(Finding f, const json& rule, const Inputs& in, bool less) {
  const EnergyTable e = energyTable(in);
  if (!e.notice.empty()) return notRun(f, e.notice);
  const double wa = param(rule, "omega", 1), wb = param(rule, "than", 0.1), maxP = param(rule, "max_p", 0.05);
  const auto* a = energiesAt(e, wa);
  const auto* b = energiesAt(e, wb);
  if (!a || !b || a->empty() || b->empty()) return notRun(f, "needs ω = " + num(wa) + " and ω = " + num(wb));
  const WelchTest t = welchTest(*a, *b);
  const double ma = stat(*a).mean, mb = stat(*b).mean;
  const std::string nText = std::to_string(a->size()) + " and " + amos::plural(b->size(), "successful trial") + quick(in, "energy");
  if (std::isnan(t.p))  // one trial a side (a quick run): no test, no verdict
    return tooFew(f, "P_t " + num(ma, "%.0f") + " W·s at ω = " + num(wa) + " vs " + num(mb, "%.0f") + " at ω = " + num(wb) +
                         ": a test needs two trials a side", nText);
  f.model = "P_t " + num(ma, "%.0f") + " W·s at ω = " + num(wa) + " vs " + num(mb, "%.0f") + " at ω = " + num(wb) + " (" +
            (ma >= mb ? "+" : "") + num(100 * (ma - mb) / mb, "%.0f") + " %, Welch p = " +
            (std::isnan(t.p) ? std::string("n/a") : num(t.p, "%.2g")) + ")";
  f.n = nText;
  const bool significant = t.p < maxP;
  f.verdict = verdict(less ? ma < mb && significant : !significant);
  return f;
}
}  // namespace

Finding highestClimbed(Finding f, const json& rule, const Inputs& in) {
  const auto heat = recordsOf(in, "heatmap", "trial");
  if (heat.empty()) return notRun(f, "no records of experiment \"heatmap\"");
  const HeatmapCells hc = heatmapCells(heat);
  const std::string cfg = text(rule, "config", "learned"), g = text(rule, "gait", "wave");
  const double top = highest(hc, cfg, g), want = param(rule, "min_h_m", 0.15);
  std::string at;
  if (!std::isnan(top)) {
    const HeatmapCell& c = hc.by.at(cfg).at({top, g});
    at = " (" + std::to_string(c.ok) + " of " + amos::plural(c.n, "trial") + ")";
  }
  f.model = g + ", " + cfg + ": " + (std::isnan(top) ? "no height" : "up to " + cm(top)) + " with a success rate above 0.5" + at;
  f.n = heatN(hc) + quick(in, "heatmap");
  f.verdict = verdict(top >= want - 1e-6);
  return f;
}

Finding climbsHigher(Finding f, const json& rule, const Inputs& in) {
  const auto heat = recordsOf(in, "heatmap", "trial");
  if (heat.empty()) return notRun(f, "no records of experiment \"heatmap\"");
  const HeatmapCells hc = heatmapCells(heat);
  const std::string a = text(rule, "config", "learned"), b = text(rule, "than", "off");
  if (!hc.by.count(a) || !hc.by.count(b)) return notRun(f, "needs configurations " + a + " and " + b);
  int higher = 0;
  std::string list;
  for (const std::string& g : hc.gaits) {
    const double ha = highest(hc, a, g), hb = highest(hc, b, g);
    higher += (std::isnan(hb) && !std::isnan(ha)) || ha > hb;
    list += (list.empty() ? "" : ", ") + g + " " + (std::isnan(ha) ? "–" : heightCm(ha)) + " vs " +
            (std::isnan(hb) ? "–" : heightCm(hb));
  }
  f.model = "highest height climbed (cm), " + a + " vs " + b + ": " + list + "; higher for " + std::to_string(higher) + " of " +
            amos::plural(static_cast<int>(hc.gaits.size()), "gait");
  f.n = heatN(hc) + quick(in, "heatmap");
  f.verdict = verdict(higher == static_cast<int>(hc.gaits.size()));
  return f;
}

Finding transferSucceeds(Finding f, const json& rule, const Inputs& in) {
  const auto recs = recordsOf(in, "transfer", "trial");
  if (recs.empty()) return notRun(f, "no records of experiment \"transfer\"");
  int ok = 0;
  std::set<double> hs;
  for (const Record* R : recs) {
    ok += records::TrialRecord::fromJson(R->j).succeeded();
    hs.insert(std::round(R->param("h_m") * 1e5) / 1e5);
  }
  const int n = static_cast<int>(recs.size());
  f.model = std::to_string(ok) + " of " + amos::plural(n, "run") + " got over (" + amos::plural(static_cast<int>(hs.size()), "height") +
            "), on the emulated robot at 27 Hz (amos emulate; not the real AMOS II)";
  f.n = amos::plural(n, "run") + quick(in, "transfer");
  f.verdict = verdict(static_cast<double>(ok) / n > param(rule, "min_rate", 0.5));
  return f;
}

Finding energyLess(Finding f, const json& rule, const Inputs& in) { return energyCompare(f, rule, in, true); }
Finding energyAlike(Finding f, const json& rule, const Inputs& in) { return energyCompare(f, rule, in, false); }

}  // namespace amos::reports::findings
