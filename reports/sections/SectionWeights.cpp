// Fig. 9 (ρ1* against obstacle height, one curve per gait) and Fig. 10 (convergence time at
// the paper's heights), both from weightPairs() (experiment "weights").
#include "reports/sections/WeightPairs.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "common/Plural.h"
#include "records/JsonFields.h"
#include "records/LearnAggregate.h"
#include "plot/Gnuplot.h"
#include "reports/SectionKit.h"
#include "reports/sections/Builders.h"

namespace amos::reports {
using nlohmann::json;

WeightPairs weightPairs(const Inputs& in) {
  WeightPairs w;
  auto& pairs = w.pairs;
  std::set<std::string> gaitSet;
  std::string& source = w.source;
  const auto recs = recordsOf(in, "weights", "learn");
  for (const Record* R : recs) {
    const double h = R->param("h_m");
    const std::string g = gaitOf(*R);
    if (std::isnan(h) || g.empty()) throw InputError(R->where() + ": weights record without params.h_m and params.gait/c");
    pairs[{g, std::round(h * 1e5) / 1e5}].runs.push_back(records::LearnRecord::fromJson(R->j));
    gaitSet.insert(g);
  }
  if (!pairs.empty()) {
    source = "the weights experiment's learning runs";
    for (auto& [k, p] : pairs) {  // the run's tables' aggregation (records/LearnAggregate.h)
      const records::LearnCell c = records::aggregateLearning(p.runs);
      p.n = c.n, p.conv = c.n_converged, p.nMean = c.rho1.n, p.nTime = c.convergence_time_s.n;
      p.mean = c.rho1.mean, p.sd = c.rho1.sd;
      p.frac = c.convergedFraction();
      p.tmean = c.convergence_time_s.mean, p.tsd = c.convergence_time_s.sd;
    }
  } else {
    for (const ResultsDir& r : in.results) {
      if (r.weights.is_null()) continue;
      if (!(r.weights.contains("convergence_time") && r.weights["convergence_time"] == "declared")) w.last_change_times = true;
      int i = 0;
      for (const json& c : r.weights["cells"]) {
        ++i;
        const std::string where = r.weights_path + ": cells[" + std::to_string(i - 1) + "]";
        if (!c.is_object() || !c.contains("h_m") || !c["h_m"].is_number() || !c.contains("mean") || !c["mean"].is_number())
          throw InputError(where + ": needs numbers h_m and mean");
        std::string g = c.contains("gait") && c["gait"].is_string() ? c["gait"].get<std::string>() : "";
        if (g.empty() && c.contains("c") && c["c"].is_number()) {
          Record tmp;
          tmp.j = {{"params", {{"c", c["c"]}}}};
          g = gaitOf(tmp);
        }
        if (g.empty()) throw InputError(where + ": needs gait or c");
        WeightPair& p = pairs[{g, std::round(c["h_m"].get<double>() * 1e5) / 1e5}];
        auto get = [&](const char* k) { return records::numberOr(c, k); };
        p.fromTable = true;
        // (counts written by other tools may be missing: 0, not a NaN cast to int)
        auto count = [&](const char* k) { const double v = get(k); return std::isfinite(v) && v >= 0 && v < 1e9 ? static_cast<int>(v) : 0; };
        p.n = count("n");
        p.conv = count("n_converged");
        // The table's mean is over the converged runs ("basis": "converged"), else over all.
        const bool overAll = c.contains("basis") && c["basis"] == "all";
        p.nMean = overAll || p.conv == 0 ? p.n : p.conv;
        p.mean = get("mean"), p.sd = get("sd"), p.frac = get("converged_fraction");
        p.tmean = get("convergence_time_mean_s"), p.tsd = get("convergence_time_sd_s");
        p.nTime = p.conv;
        gaitSet.insert(g);
      }
      source = r.weights_path;
    }
  }
  w.gaits = orderedGaits(gaitSet);
  return w;
}

namespace {
const char* kNoWeights = "no records of experiment \"weights\" and no weights.json among the inputs";
}

std::optional<Section> fig9Section(const SectionInput& si) {
  const Inputs& in = si.in;
  Bundle& b = si.b;
  Section f9{"fig9", "Fig. 9: learned weight ρ1* against obstacle height", "", "", {}, {}, {}, {}, {}, {}};
  const WeightPairs w = weightPairs(in);
  if (w.pairs.empty()) {
    f9.notice = kNoWeights;
    return f9;
  }
  const auto& pairs = w.pairs;
  const auto& gaits = w.gaits;
  const std::string& source = w.source;
  std::vector<std::vector<std::string>> rows9;
  Table tab{{"gait", "h [cm]", "runs", "converged", "ρ1* (mean ± SD)", "convergence time [s]"}, {}};
  int marked = 0;
  for (std::size_t ig = 0; ig < gaits.size(); ++ig)
    for (const auto& [k, p] : pairs) {
      if (k.first != gaits[ig]) continue;
      const bool mark = !(p.frac >= 0.5);
      marked += mark;
      rows9.push_back({gaits[ig], std::to_string(ig), heightCm(k.second), std::to_string(p.n), num(p.frac, "%.4f"), num(p.mean),
                       num(p.sd), mark ? "1" : "0"});
      tab.rows.push_back({gaits[ig], heightCm(k.second), p.n ? std::to_string(p.n) : "–", num(p.frac * 100, "%.0f") + " %",
                          pm({2, p.mean, p.sd}, "%.4f") + (mark ? " (not converged)" : ""), pm({2, p.tmean, p.tsd}, "%.0f")});
    }
  // n per point: the converged runs the mean is over (all runs of a ringed pair).
  std::vector<int> nPairs;
  for (const auto& [k, p] : pairs) {
    nPairs.push_back(p.nMean);
  }
  const std::string n9 = nText(nPairs, "run", "point");
  std::ostringstream g;
  // The key inside, top left, where the low heights leave room (at the right it took half of
  // the figure; below it ran into the x label).
  g << "set title \"Learned weight ρ_1^* (mean ± SD per pair; " << gpString(n9) << ")\"\n"
    << "set xlabel \"obstacle height h [cm]\"\nset ylabel \"ρ_1^*\"\nset key inside top left vertical Left reverse\n"
    << "set xrange [0:*]\nset yrange [0:*]\n"
    << "plot ";
  g << gaitClauses("fig9.csv", 2, 3, 6, 7, "yerrorlines", gaits);
  g << ", \\\n     \"\" using ($8==1 ? $3 : NaN):6 with points pt 6 ps 3.2 lw 2 lc rgb \"#000000\" title \"not converged (< 50 % of runs)\"\n";
  f9.figures.push_back(b.figure("fig9", "Fig. 9: learned weight rho1* against height", "",
                                {{"fig9.csv", csvText({"gait", "gait_index", "h_cm", "n", "converged_fraction", "rho1_mean",
                                                       "rho1_sd", "not_converged"},
                                                      rows9)}},
                                kDoubleColumnPx, 700, g.str()));
  f9.sentence = "The learned weight ρ1* against obstacle height, one curve per gait, mean ± SD over the converged runs "
                "of each (height, gait) pair (from " + source + "); ringed points: fewer than half of the pair's runs "
                "converged (the mean is still over the converged ones; over all runs that did not diverge only where none "
                "converged).";
  f9.tables.push_back(tab);
  f9.remarks.push_back(runsRemark(in, "weights", n9));
  if (marked)
    f9.remarks.push_back(amos::plural(marked, "pair") + " did not converge in at least half of " + (marked == 1 ? "its" : "their") +
                         " runs.");
  return f9;

}

std::optional<Section> fig10Section(const SectionInput& si) {
  const Inputs& in = si.in;
  Bundle& b = si.b;
  Section f10{"fig10", "Fig. 10: convergence time", "", "", {}, {}, {}, {}, {}, {}};
  const WeightPairs wp = weightPairs(in);
  if (wp.pairs.empty()) {
    f10.notice = kNoWeights;
    return f10;
  }
  const auto& pairs = wp.pairs;
  const auto& gaits = wp.gaits;
  // Fig. 10: the paper's heights, else every height.
  std::set<double> sel;
  for (const auto& [k, p] : pairs)
    for (double hc : {2.0, 5.0, 8.0, 11.0, 14.0})
      if (std::abs(k.second * 100 - hc) < 0.05) sel.insert(k.second);
  const bool every = sel.empty();
  if (every) {
    for (const auto& [k, p] : pairs) sel.insert(k.second);
    f10.remarks.push_back("None of h = 2, 5, 8, 11, 14 cm is in these results; every height is shown.");
  }
  const std::vector<double> hs(sel.begin(), sel.end());
  std::vector<std::vector<std::string>> rows10;
  const double ng = static_cast<double>(gaits.size()), w = std::min(0.8 / ng, 0.25);
  bool any = false;
  for (std::size_t ig = 0; ig < gaits.size(); ++ig)
    for (std::size_t ih = 0; ih < hs.size(); ++ih) {
      const auto it = pairs.find({gaits[ig], hs[ih]});
      if (it == pairs.end()) continue;
      const WeightPair& p = it->second;
      any = any || std::isfinite(p.tmean);
      rows10.push_back({heightCm(hs[ih]), std::to_string(ih), gaits[ig], std::to_string(ig),
                        num(static_cast<double>(ih) + (static_cast<double>(ig) - (ng - 1) / 2) * w),
                        std::to_string(p.nTime), num(p.tmean), num(p.tsd)});
    }
  if (!any) {
    f10.notice = "no converged learning run among the weights results (no convergence time to show)";
    return f10;
  }
  std::vector<int> nBars;
  for (const auto& r : rows10)
    if (r[6] != "NaN") nBars.push_back(std::stoi(r[5]));
  const std::string n10 = nText(nBars, "converged run", "bar");
  std::ostringstream h;
  h << "set title \"" << (wp.last_change_times ? "Time until ρ_1 last changed" : "Time until convergence was declared")
    << " (mean ± SD)\\n{/*0.85 " << gpString(n10)
    << "; each bar's n above it, 0: none converged}\"\n"
    << "set xlabel \"obstacle height h [cm]\"\nset ylabel \"convergence time [s]\"\nset yrange [0:*]\n"
    << "set key outside top center horizontal maxrows 2\n"  // below, it ran into the x label
    << "set boxwidth " << num(w * 0.92) << "\nset xtics (";
  for (std::size_t i = 0; i < hs.size(); ++i) h << (i ? ", " : "") << "\"" << heightCm(hs[i]) << "\" " << i;
  h << ")\nset xrange [-0.6:" << hs.size() - 0.4 << "]\nplot ";
  h << gaitClauses("fig10.csv", 4, 5, 7, 8, "boxerrorbars", gaits);
  // n above each bar: its converged runs (0 at the foot where none converged, so no bar).
  h << ", \\\n     \"fig10.csv\" using 5:(strcol(7) eq \"NaN\" ? 0 : $7 + " << gpZeroIfNaN(8)
    << "):(sprintf(\"%d\", $6)) with labels offset 0,0.6 font \",10\" notitle\n";
  f10.figures.push_back(b.figure("fig10", "Fig. 10: convergence time", "",
                                 {{"fig10.csv", csvText({"h_cm", "h_index", "gait", "gait_index", "x", "n_converged",
                                                         "time_mean_s", "time_sd_s"},
                                                        rows10)}},
                                 kDoubleColumnPx, 650, h.str()));
  f10.remarks.insert(f10.remarks.begin(), runsRemark(in, "weights", n10));
  f10.sentence = std::string(wp.last_change_times ? "Simulated time until ρ1 last changed (a table from before convergence times "
                                                     "were the declared ones: add the criterion, 900 s in the study)"
                                                   : "Simulated time until convergence was declared (ρ1's last change + the "
                                                     "criterion, as the study's Fig. 10)") +
                 ", mean ± SD over "
                 "the converged runs (their number above each bar; 0: none converged, no bar), per gait at " +
                 (every ? std::string("every height of these results") :
                          "h = 2, 5, 8, 11 and 14 cm, the five heights the study's Fig. 10 shows (all heights: Fig. 9's table)") + ".";
  return f10;
}

}  // namespace amos::reports
