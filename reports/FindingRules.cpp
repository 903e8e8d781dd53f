// The rules of the learning experiments' claims (Figs. 6B, 8-11; reports/FindingKit.h): each
// reads the records its section reads (weightPairs, aggregateLearning, the CPG's rows), so that
// a finding cannot disagree with its figure.
#include <algorithm>
#include <cmath>
#include <map>

#include "common/Plural.h"
#include "plot/Gnuplot.h"
#include "records/JsonFields.h"
#include "records/LearnAggregate.h"
#include "reports/FindingKit.h"
#include "reports/SectionKit.h"
#include "reports/sections/HeatmapCells.h"
#include "reports/sections/WeightPairs.h"

namespace amos::reports::findings {

namespace {
// The (h, mean) cells of one gait with a finite mean, ascending in h.
std::vector<std::pair<double, const WeightPair*>> gaitCells(const WeightPairs& w, const std::string& gait) {
  std::vector<std::pair<double, const WeightPair*>> v;
  for (const auto& [k, p] : w.pairs)
    if (k.first == gait && std::isfinite(p.mean)) v.push_back({k.second, &p});
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return v;
}
std::string cellNs(const WeightPairs& w) {
  std::vector<int> ns;
  for (const auto& [k, p] : w.pairs) ns.push_back(p.n);
  return nText(ns, "run", "cell");
}

// Per gait, the lowest height whose learning did not converge in at least half of its runs.
std::map<std::string, double> lowestUnconverged(const WeightPairs& w) {
  std::map<std::string, double> low;
  for (const auto& [k, p] : w.pairs)
    if (p.n > 0 && !(p.frac >= 0.5) && (!low.count(k.first) || k.second < low[k.first])) low[k.first] = k.second;
  return low;
}
}  // namespace

Finding cpgRises(Finding f, const json&, const Inputs& in) {
  if (in.cpgs.empty()) return notRun(f, "no amos cpg output");
  std::vector<std::pair<double, double>> cf;
  for (const json& r : in.cpgs.front().doc.value("rows", json::array()))
    if (r.is_object() && r.contains("frequency_hz") && r["frequency_hz"].is_array() && !r["frequency_hz"].empty())
      cf.push_back({records::numberOr(r, "c"), r["frequency_hz"][0].is_number() ? r["frequency_hz"][0].get<double>() : kNaN});
  std::sort(cf.begin(), cf.end());
  if (cf.size() < 2) return notRun(f, "fewer than two values of c");
  int rises = 0;
  for (std::size_t i = 1; i < cf.size(); ++i) rises += cf[i].second > cf[i - 1].second;
  const int steps = static_cast<int>(cf.size()) - 1;
  f.model = "f rises from " + num(cf.front().second, "%.3f") + " Hz (c = " + num(cf.front().first) + ") to " +
            num(cf.back().second, "%.3f") + " Hz (c = " + num(cf.back().first) + ") at the 10 Hz loop, at " +
            std::to_string(rises) + " of " + std::to_string(steps) + " steps of c";
  f.n = amos::plural(static_cast<int>(cf.size()), "value") + " of c, the controller alone";
  f.verdict = verdict(rises == steps);
  return f;
}

Finding converges(Finding f, const json& rule, const Inputs& in) {
  const std::string e = text(rule, "experiment", "convergence");
  const auto recs = recordsOf(in, e, "learn");
  if (recs.empty()) return notRun(f, "no records of experiment \"" + e + "\"");
  std::vector<records::LearnRecord> runs;
  for (const Record* R : recs) runs.push_back(records::LearnRecord::fromJson(R->j));
  const records::LearnCell c = records::aggregateLearning(runs);
  const double lo = param(rule, "min_time_s", 0), hi = param(rule, "max_time_s", INFINITY);
  const double t = c.convergence_time_s.mean;
  f.model = std::to_string(c.n_converged) + " of " + amos::plural(c.n, "run") + " converged, after " +
            withUnit(c.convergence_time_s, "%.0f", "s") + ", at ρ1* = " + pm(c.rho1, "%.3f");
  f.n = amos::plural(c.n, "run") + quick(in, e);
  f.verdict = verdict(c.n_converged == c.n && t >= lo && t <= hi);
  return f;
}

Finding rho1RisesWithH(Finding f, const json& rule, const Inputs& in) {
  const WeightPairs w = weightPairs(in);
  const std::string g = text(rule, "gait", "wave");
  const auto cells = gaitCells(w, g);
  if (cells.empty()) return notRun(f, "no records of experiment \"weights\" for " + g);
  if (cells.size() < 3)
    return tooFew(f, g + " at " + amos::plural(static_cast<int>(cells.size()), "height") + ": a trend needs three",
                  cellNs(w) + quick(in, "weights"));
  std::vector<double> h, r;
  for (const auto& [hh, p] : cells) h.push_back(hh), r.push_back(p->mean);
  const double s = spearman(h, r);
  f.model = g + ": ρ1* from " + num(r.front(), "%.3f") + " at " + cm(h.front()) + " to " + num(r.back(), "%.3f") + " at " +
            cm(h.back()) + "; rank correlation with h " + num(s, "%.2f") + " over " + std::to_string(h.size()) + " heights";
  f.n = cellNs(w) + quick(in, "weights");
  f.verdict = verdict(s >= param(rule, "min_spearman", 0.9));
  return f;
}

Finding rho1RisesWithC(Finding f, const json& rule, const Inputs& in) {
  const WeightPairs w = weightPairs(in);
  std::map<double, std::pair<std::vector<double>, std::vector<double>>> byH;  // h -> (gait index, ρ1*)
  for (const auto& [k, p] : w.pairs)
    if (std::isfinite(p.mean) && gaitIndex(k.first) >= 0)
      byH[k.second].first.push_back(gaitIndex(k.first)), byH[k.second].second.push_back(p.mean);
  int learned = 0, rising = 0;
  const double min = param(rule, "min_spearman", 0.8);
  for (const auto& [h, v] : byH) {
    if (*std::max_element(v.second.begin(), v.second.end()) <= 0) continue;  // no gait leaned: nothing to order
    const double s = spearman(v.first, v.second);
    if (std::isnan(s)) continue;
    ++learned;
    rising += s >= min;
  }
  if (!learned) {
    if (w.pairs.empty()) return notRun(f, "no records of experiment \"weights\"");
    return tooFew(f, "no height where three or more gaits learned: an order needs three", cellNs(w) + quick(in, "weights"));
  }
  f.model = "ρ1* rises with c (rank correlation ≥ " + num(min) + ") at " + std::to_string(rising) + " of the " +
            amos::plural(learned, "height") + " where learning set in";
  f.n = cellNs(w) + quick(in, "weights");
  f.verdict = verdict(2 * rising > learned);
  return f;
}

Finding fastGaitsFailHigh(Finding f, const json&, const Inputs& in) {
  const WeightPairs w = weightPairs(in);
  if (w.pairs.empty()) return notRun(f, "no records of experiment \"weights\"");
  const auto low = lowestUnconverged(w);
  std::string list;
  double prev = INFINITY;
  bool ordered = true;  // faster gaits fail from the same height or lower
  for (const std::string& g : w.gaits) {
    const double h = low.count(g) ? low.at(g) : INFINITY;
    list += (list.empty() ? "" : ", ") + g + " " + (std::isfinite(h) ? cm(h) : "none (converged at every height)");
    ordered = ordered && h <= prev;
    prev = h;
  }
  f.model = "the lowest height where fewer than half of the runs converged: " + list;
  f.n = cellNs(w) + quick(in, "weights");
  f.verdict = verdict(!low.empty() && ordered && !low.count(w.gaits.front()));
  return f;
}

Finding limitsCoincide(Finding f, const json& rule, const Inputs& in) {
  const WeightPairs w = weightPairs(in);
  const auto heat = recordsOf(in, "heatmap", "trial");
  if (w.pairs.empty() || heat.empty()) return notRun(f, "needs experiments \"weights\" and \"heatmap\"");
  const HeatmapCells hc = heatmapCells(heat);
  const double tol = param(rule, "tolerance_cm", 1) / 100 + 1e-6;
  int apart = 0, compared = 0;
  std::string list;
  const auto low = lowestUnconverged(w);
  for (const std::string& g : w.gaits) {
    if (!low.count(g)) continue;
    const double h = low.at(g);
    const double top = highest(hc, "learned", g);
    ++compared;
    // Coincide: the first height not learned is the first not climbed (the heatmap's next height
    // above the highest climbed; with none climbed, its lowest).
    double firstFailed = std::isnan(top) ? (hc.heights.empty() ? kNaN : hc.heights.front()) : top + 0.01;
    if (!std::isnan(top))
      for (double x : hc.heights)
        if (x > top + 1e-6) {
          firstFailed = x;
          break;
        }
    const bool near = std::abs(h - firstFailed) <= tol;
    apart += !near;
    list += (list.empty() ? "" : "; ") + g + ": not learned from " + cm(h) + ", climbed up to " +
            (std::isnan(top) ? std::string("no height") : cm(top));
  }
  if (!compared) return tooFew(f, "every pair's learning converged: no limit to compare", heatN(hc) + quick(in, "heatmap"));
  f.model = list;
  f.n = heatN(hc) + quick(in, "heatmap");
  f.verdict = verdict(apart == 0);
  return f;
}

Finding timesWithin(Finding f, const json& rule, const Inputs& in) {
  const WeightPairs w = weightPairs(in);
  const std::string g = text(rule, "gait", "wave");
  const double most = param(rule, "max_time_s", 10000);
  std::vector<double> hs;
  for (const json& h : rule.value("heights_cm", json::array()))
    if (h.is_number()) hs.push_back(h.get<double>() / 100);
  std::string list;
  std::vector<int> ns;
  int within = 0, shown = 0;
  for (const auto& [h, p] : gaitCells(w, g)) {
    if (std::none_of(hs.begin(), hs.end(), [&](double x) { return std::abs(x - h) < 1e-4; })) continue;
    ++shown;
    ns.push_back(p->n);
    const bool ok = p->frac >= 0.5 && p->tmean <= most;
    within += ok;
    list += (list.empty() ? "" : ", ") + cm(h) + " " +
            (std::isfinite(p->tmean) ? num(p->tmean, "%.0f") + " s" : std::string("not converged")) + " (" +
            std::to_string(p->conv) + "/" + std::to_string(p->n) + " converged)";
  }
  if (!shown) return notRun(f, "none of these heights for " + g + " in experiment \"weights\"");
  f.model = g + ", mean time of the converged runs: " + list;
  f.n = nText(ns, "run", "height") + quick(in, "weights");
  f.verdict = verdict(within == shown);
  return f;
}

Finding allConverge(Finding f, const json& rule, const Inputs& in) {
  const std::string e = text(rule, "experiment", "complex");
  const auto recs = recordsOf(in, e, "learn");
  if (recs.empty()) return notRun(f, "no records of experiment \"" + e + "\"");
  std::map<std::string, std::vector<records::LearnRecord>> by;
  for (const Record* R : recs) by[R->paramText("obstacle")].push_back(records::LearnRecord::fromJson(R->j));
  int n = 0, conv = 0, leaned = 0;
  std::vector<int> ns;
  for (const auto& [o, runs] : by) {
    const records::LearnCell c = records::aggregateLearning(runs);
    n += c.n, conv += c.n_converged;
    leaned += c.rho1.mean > 0;
    ns.push_back(c.n);
  }
  f.model = std::to_string(conv) + " of " + amos::plural(n, "run") + " converged over " + amos::plural(static_cast<int>(by.size()), "obstacle") +
            "; a leaning weight (mean ρ1* > 0) on " + std::to_string(leaned) + " of them";
  f.n = nText(ns, "run", "obstacle") + quick(in, e);
  f.verdict = verdict(conv == n);
  return f;
}

}  // namespace amos::reports::findings
