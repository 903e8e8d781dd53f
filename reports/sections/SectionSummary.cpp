// The summary page (issue #14): the study's headline numbers at the top of the bundle and in
// summary.md — highest height climbed per gait and configuration (Fig. 12), ρ1* per (height,
// gait) cell (Fig. 9), experiment 1's convergence times, Table 1 with its p-values. Computed
// by the same functions as those sections (heatmapCells, weightPairs, energyTable,
// records::aggregateLearning); each item says when its records are not in the inputs.
#include <algorithm>
#include <cmath>
#include <map>

#include "records/LearnAggregate.h"
#include "reports/Pages.h"
#include "reports/SectionKit.h"
#include "reports/sections/EnergyTable.h"
#include "reports/sections/HeatmapCells.h"
#include "reports/sections/WeightPairs.h"

namespace amos::reports {

namespace {

// Whether the runs are the study's protocol or amos run --quick.
std::string protocol(const Inputs& in, const std::string& experiment) {
  return quickRun(in, experiment) ? "quick run (amos run " + experiment + " --quick), not the study's protocol"
                                  : "full protocol (not --quick)";
}

// "mean ± SD (n = k)"; pm() already says "(n = 1)" and "–".
std::string withN(const std::string& cell, int n) {
  return cell == "–" || cell.find("(n = ") != std::string::npos ? cell : cell + " (n = " + std::to_string(n) + ")";
}

std::string missing(const std::string& what, const std::string& why) { return what + ": not in these inputs (" + why + ")."; }

// Fig. 12: per configuration and gait the highest height climbed, by the study's headline
// criterion (a success rate above 0.5).
bool highestClimbed(const Inputs& in, Section& s) {
  const std::string what = "Highest height climbed per gait and configuration (Fig. 12)";
  const auto recs = recordsOf(in, "heatmap", "trial");
  if (recs.empty()) {
    s.remarks.push_back(missing(what, "no records of experiment \"heatmap\""));
    return false;
  }
  const HeatmapCells hc = heatmapCells(recs);
  Table t{{"configuration"}, {}};
  for (const auto& g : hc.gaits) t.header.push_back(g);
  std::vector<int> ns;
  for (const std::string& cfg : hc.configs) {
    std::vector<std::string> row = {cfg};
    for (const std::string& g : hc.gaits) {
      std::string cell = "–";
      for (double h : hc.heights) {
        const auto it = hc.by.at(cfg).find({h, g});
        if (it == hc.by.at(cfg).end()) continue;
        ns.push_back(it->second.n);
        if (cell == "–") cell = "none climbed";
        if (2 * it->second.ok > it->second.n)
          cell = heightCm(h) + " cm (" + std::to_string(it->second.ok) + "/" + std::to_string(it->second.n) + ")";
      }
      row.push_back(cell);
    }
    t.rows.push_back(row);
  }
  s.tables.push_back(t);
  s.table_notes.push_back(what + ": the highest obstacle height h climbed with a success rate above 0.5 (the "
                          "study's criterion), with its successes/trials; " + nText(ns, "trial", "cell") + "; " + protocol(in, "heatmap") + ".");
  return true;
}

// Fig. 9: ρ1* per (height, gait) cell with its n.
bool rho1Cells(const Inputs& in, Section& s) {
  const std::string what = "Learned weight ρ1* per (height, gait) cell (Fig. 9)";
  const WeightPairs w = weightPairs(in);
  if (w.pairs.empty()) {
    s.remarks.push_back(missing(what, "no records of experiment \"weights\" and no weights.json"));
    return false;
  }
  std::vector<double> hs;
  for (const auto& [k, p] : w.pairs)
    if (std::find(hs.begin(), hs.end(), k.second) == hs.end()) hs.push_back(k.second);
  std::sort(hs.begin(), hs.end());
  Table t{{"h [cm]"}, {}};
  for (const auto& g : w.gaits) t.header.push_back(g);
  std::vector<int> ns;
  for (double h : hs) {
    std::vector<std::string> row = {heightCm(h)};
    for (const std::string& g : w.gaits) {
      const auto it = w.pairs.find({g, h});
      if (it == w.pairs.end()) {
        row.push_back("–");
        continue;
      }
      const WeightPair& p = it->second;
      ns.push_back(p.nMean);
      // ‡: no run converged, so the mean is over every run's ρ1 at the budget (LearnAggregate's basis "all").
      row.push_back(withN(pm({p.nMean, p.mean, p.sd}, "%.4f"), p.nMean) + (p.conv == 0 && p.n > 0 ? " ‡" : p.frac >= 0.5 ? "" : " †"));
    }
    t.rows.push_back(row);
  }
  s.tables.push_back(t);
  s.table_notes.push_back(what + ": mean ± SD over the converged runs of each cell (n: how many converged), from " + w.source +
                          "; † fewer than half of the cell's runs converged; ‡ none converged, so the mean is over all of its "
                          "runs' ρ1 when the learning budget ended (n: every run); " + nText(ns, "run", "cell") + "; " +
                          protocol(in, "weights") + ".");
  return true;
}

// Experiment 1: convergence times of the 8 cm wave runs (one row per (gait, height)).
bool convergenceTimes(const Inputs& in, Section& s) {
  const std::string what = "Convergence times of experiment 1 (Fig. 8)";
  const auto recs = recordsOf(in, "convergence", "learn");
  if (recs.empty()) {
    s.remarks.push_back(missing(what, "no records of experiment \"convergence\""));
    return false;
  }
  std::map<std::pair<std::string, double>, std::vector<records::LearnRecord>> by;
  for (const Record* R : recs) by[{gaitOf(*R), std::round(R->param("h_m") * 1e5) / 1e5}].push_back(records::LearnRecord::fromJson(R->j));
  Table t{{"gait", "h [cm]", "runs", "converged", "convergence time [s]", "ρ1*"}, {}};
  for (const auto& [k, runs] : by) {
    const records::LearnCell c = records::aggregateLearning(runs);
    t.rows.push_back({k.first.empty() ? "–" : k.first, std::isnan(k.second) ? "–" : heightCm(k.second), std::to_string(c.n),
                      std::to_string(c.n_converged),
                      withN(pm(c.convergence_time_s, "%.0f"), c.convergence_time_s.n),
                      pm(c.rho1, "%.4f")});
  }
  s.tables.push_back(t);
  s.table_notes.push_back(what + ": simulated time until convergence was declared (ρ1's last change + the criterion), mean ± SD over the converged runs (n of them); " +
                          protocol(in, "convergence") + ".");
  return true;
}

// Table 1 and its Welch tests, as the Table 1 section shows them.
bool table1(const Inputs& in, Section& s) {
  const std::string what = "Table 1: energy of a 1 m trial, with p-values";
  const EnergyTable e = energyTable(in);
  if (!e.notice.empty()) {
    s.remarks.push_back(missing(what, e.notice));
    return false;
  }
  s.tables.push_back(e.md);
  s.table_notes.push_back(what + ": P_t and ε, mean ± SD; " + e.nText() + "; " + protocol(in, "energy") + ".");
  if (e.tested) {
    s.tables.push_back(e.mt);
    s.table_notes.push_back("Welch's t-test between each pair of ω, two-sided p-values (n/a where a side has fewer than two "
                            "trials).");
  }
  return true;
}

}  // namespace

std::optional<Section> summarySection(const SectionInput& si) {
  Section s{"summary", "Summary: the headline numbers", "", "", {}, {}, {}, {}, {}, {}};
  s.sentence = "The study's headline numbers from these inputs, computed as in the sections below (each with its n and "
               "whether the runs are the full protocol or --quick).";
  int items = highestClimbed(si.in, s);
  items += rho1Cells(si.in, s);
  items += convergenceTimes(si.in, s);
  items += table1(si.in, s);
  if (!items) s.notice = "none of its records (experiments heatmap, weights, convergence, energy) among the inputs";
  si.b.write("summary.md", "# AMOS II study: what it found and the headline numbers\n\n" + findingsMd(si.findings, "index.html") +
                               sectionMd(s, si.b));
  s.files.push_back({"Markdown", "summary.md"});
  return s;
}

}  // namespace amos::reports
