// Table 1 (energy of a 1 m trial per ω, with Welch's tests between the ω) and Fig. 14
// (specific resistance per ω), both from energyTable() (experiment "energy").
#include "reports/sections/EnergyTable.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <sstream>

#include "common/Plural.h"
#include "plot/Gnuplot.h"
#include "reports/Welch.h"
#include "records/TrialRecord.h"

namespace amos::reports {

EnergyTable energyTable(const Inputs& in) {
  EnergyTable e;
  const auto recs = recordsOf(in, "energy", "trial");
  nameConditionsIfSeveral(recs);
  std::map<Condition, std::vector<records::TrialRecord>> by;  // the trial records (records/TrialRecord.h)
  int& noEnergy = e.noEnergy;
  for (const Record* R : recs) {
    records::TrialRecord t = records::TrialRecord::fromJson(R->j);
    if (std::isnan(records::valueOrNaN(t.energy_ws))) {
      ++noEnergy;
      continue;
    }
    by[conditionOf(*R)].push_back(std::move(t));
  }
  if (by.empty()) {
    e.notice = recs.empty() ? "no records of experiment \"energy\" (amos run energy) among the inputs"
                            : "the energy records carry no energy_ws";
    return e;
  }
  e.md = {{"Condition", "n", "successes", "P_t [W·s]", "ε"}, {}};
  Table& md = e.md;
  auto& csv = e.csv;
  auto& fcsv = e.fcsv;
  std::string& tex = e.tex;
  tex = "% Table 1 (amos report): energy P_t = integral of U I dt of the 1 m trial, mean +- SD over repetitions.\n"
        "\\begin{tabular}{lrrrr}\n\\hline\nCondition & $n$ & successes & $P_t$ [W\\,s] & $\\varepsilon$ \\\\\n\\hline\n";
  double& ref = e.ref;
  double& refSd = e.refSd;
  int& fx = e.fx;
  std::string& tics = e.tics;
  auto& samples = e.samples;
  std::string& failed = e.failed;
  for (const auto& [cond, rs] : by) {
    std::vector<double> e, eps;  // (shadows the table: these are the condition's samples)
    int ok = 0;
    // The 1 m trial's energy: a trial that did not get there (reflex, lane exit, timeout) walked
    // another distance, and its ε = P_t / (m g d) over a short d is no measure of the condition.
    for (const records::TrialRecord& t : rs) {
      if (!t.succeeded()) continue;
      e.push_back(*t.energy_ws);
      const double x = records::valueOrNaN(t.specific_resistance);
      if (std::isfinite(x)) eps.push_back(x);
      ++ok;
    }
    const Stat se = stat(e), sx = stat(eps);
    if (const int bad = static_cast<int>(rs.size()) - ok; bad > 0) {
      std::string why;
      for (const records::TrialRecord& t : rs)
        if (!t.succeeded()) why += (why.empty() ? "" : ", ") + t.outcome.value_or("?");
      failed += (failed.empty() ? "" : "; ") + std::to_string(bad) + " of " + std::to_string(rs.size()) + " at " + cond.label() +
                  " (" + why + ")";
    }
    const std::string n = std::to_string(rs.size());  // every trial; the means are over the ok ones
    md.rows.push_back({cond.label(), n, std::to_string(ok), pm(se, "%.1f"), pm(sx, "%.2f")});
    csv.push_back({std::isnan(cond.omega) ? "none" : num(cond.omega), n, std::to_string(ok), num(se.mean),
                   num(se.sd), std::to_string(sx.n), num(sx.mean), num(sx.sd), std::isnan(cond.omega) ? "none" : cond.obstacle});
    auto texpm = [](const Stat& s, const char* f) {
      return s.n == 0 ? std::string("--") : num(s.mean, f) + (std::isfinite(s.sd) ? " $\\pm$ " + num(s.sd, f) : "");
    };
    tex += cond.tex() + " & " + n + " & " + std::to_string(ok) + " & " + texpm(se, "%.1f") + " & " +
           texpm(sx, "%.2f") + " \\\\\n";
    if (std::isnan(cond.omega)) {
      ref = sx.mean, refSd = sx.sd;
    } else {
      samples.push_back({cond, {e, eps}});
      fcsv.push_back({num(cond.omega), std::to_string(fx), std::to_string(sx.n), num(sx.mean), num(sx.sd), cond.obstacle});
      tics += (tics.empty() ? "" : ", ") + std::string("\"") + cond.label() + "\" " + std::to_string(fx);
      ++fx;
    }
  }
  tex += "\\hline\n\\end{tabular}\n";
  if (samples.size() >= 2) {  // Welch's t-test between every pair of omegas
    e.tested = true;
    e.mt = {{"ω pair", "n", "ΔP_t [W·s]", "p (P_t)", "Δε", "p (ε)"}, {}};
    Table& mt = e.mt;
    auto& tcsv = e.tcsv;
    std::string& ttex = e.ttex;
    ttex = "% Table 1, tests (amos report): Welch's t-test between omegas, two-sided p; Delta = first minus second.\n"
           "\\begin{tabular}{lrrrrr}\n\\hline\n$\\omega$ pair & $n$ & $\\Delta P_t$ [W\\,s] & $p$ & "
           "$\\Delta\\varepsilon$ & $p$ \\\\\n\\hline\n";
    auto pText = [](double p) { return std::isfinite(p) ? num(p, p < 0.001 ? "%.1e" : "%.3f") : std::string("n/a"); };
    for (size_t i = 0; i < samples.size(); ++i)
      for (size_t k = i + 1; k < samples.size(); ++k) {
        if (samples[i].first.obstacle != samples[k].first.obstacle) continue;  // omegas of one obstacle
        const WelchTest we = welchTest(samples[i].second[0], samples[k].second[0]);
        const WelchTest wx = welchTest(samples[i].second[1], samples[k].second[1]);
        const std::string a = num(samples[i].first.omega), c = num(samples[k].first.omega);
        const std::string n = std::to_string(we.n1) + " / " + std::to_string(we.n2);
        mt.rows.push_back({samples[i].first.prefix() + a + " vs " + c, n, num(we.mean_difference, "%.1f"), pText(we.p),
                           num(wx.mean_difference, "%.2f"), pText(wx.p)});
        tcsv.push_back({samples[i].first.obstacle, a, c, std::to_string(we.n1), std::to_string(we.n2), num(we.mean_difference), num(we.t),
                        num(we.df), num(we.p), num(wx.mean_difference), num(wx.t), num(wx.df), num(wx.p)});
        ttex += samples[i].first.prefix() + "$" + a + "$ vs $" + c + "$ & " + std::to_string(we.n1) + "/" + std::to_string(we.n2) + " & " +
                num(we.mean_difference, "%.1f") + " & " + pText(we.p) + " & " + num(wx.mean_difference, "%.2f") + " & " +
                pText(wx.p) + " \\\\\n";
      }
    ttex += "\\hline\n\\end{tabular}\n";
  }
  return e;
}

std::optional<Section> table1Section(const SectionInput& si) {
  const Inputs& in = si.in;
  Bundle& b = si.b;
  Section t1{"table1", "Table 1: energy of a 1 m trial", "", "", {}, {}, {}, {}, {}, {}};
  const EnergyTable e = energyTable(in);
  if (!e.notice.empty()) {
    t1.notice = e.notice;
    return t1;
  }
  const std::string csvT = csvText({"omega", "n", "successes", "energy_mean_ws", "energy_sd_ws", "n_epsilon", "epsilon_mean",
                                    "epsilon_sd", "obstacle"},
                                   e.csv);
  b.write("tables/table1.csv", csvT);
  b.write("tables/table1.md", e.md.md());
  b.write("tables/table1.tex", e.tex);
  t1.sentence = "Energy P_t = ∫U·I dt [W·s] of the trial and specific resistance ε = P_t / (m·g·distance), mean ± SD "
                "(sample SD, n − 1) over the successful repetitions of each ω (the factor on ρ1) and of walking with no obstacle; "
                "the paper's real-robot reference is ε = 23.6 with no obstacle (wave gait).";
  t1.tables.push_back(e.md);
  t1.files = {{"CSV", "tables/table1.csv"}, {"Markdown", "tables/table1.md"}, {"LaTeX", "tables/table1.tex"}};
  if (e.tested) {
    b.write("tables/table1_tests.csv",
            csvText({"obstacle", "omega_a", "omega_b", "n_a", "n_b", "energy_diff_ws", "energy_t", "energy_df", "energy_p",
                     "epsilon_diff", "epsilon_t", "epsilon_df", "epsilon_p"},
                    e.tcsv));
    b.write("tables/table1_tests.md", e.mt.md());
    b.write("tables/table1_tests.tex", e.ttex);
    t1.tables.push_back(e.mt);
    t1.files.push_back({"tests CSV", "tables/table1_tests.csv"});
    t1.files.push_back({"tests Markdown", "tables/table1_tests.md"});
    t1.files.push_back({"tests LaTeX", "tables/table1_tests.tex"});
    t1.remarks.push_back("Second table: Welch's t-test (unequal variances) between each pair of ω, two-sided p-values; "
                         "Δ is the first ω's mean minus the second's; n/a where a side has fewer than two trials; over the "
                         "successful trials, as the first table.");
  }
  t1.remarks.insert(t1.remarks.begin(), runsRemark(in, "energy", e.nText()));
  if (!e.failed.empty()) t1.remarks.push_back(e.failedRemark());
  if (e.noEnergy)
    t1.remarks.push_back(amos::plural(e.noEnergy, "energy record") + " without energy_ws " + (e.noEnergy == 1 ? "was" : "were") +
                         " left out.");
  return t1;
}

std::optional<Section> fig14Section(const SectionInput& si) {
  const Inputs& in = si.in;
  Bundle& b = si.b;
  Section f14{"fig14", "Fig. 14: specific resistance per ω", "", "", {}, {}, {}, {}, {}, {}};
  const EnergyTable e = energyTable(in);
  if (!e.notice.empty()) {
    f14.notice = e.notice;
    return f14;
  }
  const auto& fcsv = e.fcsv;
  const double ref = e.ref, refSd = e.refSd;
  const int fx = e.fx;
  const std::string& tics = e.tics;
  if (fcsv.empty()) {
    f14.notice = "the energy records hold no obstacle trials (only no-obstacle walking)";
    return f14;
  }
  std::vector<int> nBars;
  for (const auto& r : fcsv) nBars.push_back(std::stoi(r[2]));
  // Row 0: the model's no-obstacle walk (NaN when absent), row 1: the real robot's (the paper).
  const std::vector<std::vector<std::string>> refRows = {{"model_no_obstacle", num(fx - 0.16), num(ref), num(refSd)},
                                                         {"real_robot_no_obstacle_paper", num(fx + 0.16), "23.6", "NaN"}};
  const std::string n14 = nText(nBars, "trial", "bar");
  std::ostringstream s;
  // One column wide; the key below the plot (it covered a bar inside), the y range up to the
  // highest error bar with room for the n labels above the bars.
  double top = std::isfinite(ref) ? ref : 23.6;
  top = std::max(top, 23.6);
  for (const auto& r : fcsv) top = std::max(top, std::atof(r[3].c_str()) + (r[4] == "NaN" ? 0.0 : std::atof(r[4].c_str())));
  s << "set title \"Specific resistance per ω\\n{/*0.85 " << gpString(n14) << "}\"\n"
    << "set ylabel \"specific resistance ε (P_t / m g d)\"\nset xlabel \"ω (factor on the learned ρ_1)\\n{/*0.85 none: no obstacle}\"\n"
    // No obstacle as a group of its own at the right, the model's and the real robot's side by
    // side (as two horizontal lines, 23.4 and 23.6, they lay on top of each other).
    << "set xtics (" << tics << ", \"none\" " << fx << ")" << (Condition::named ? " rotate by -45 noenhanced" : "")
    << "\nset xrange [-0.6:" << fx + 0.75 << "]\nset yrange [0:" << num(top * 1.15, "%.4g") << "]\nset boxwidth 0.55\n"
    << "set key outside below center vertical Left reverse width -1\nset rmargin " << (Condition::named ? 12 : 3) << "\n"
    << "# fig14_reference.csv: the no-obstacle ε of the model (table1.csv, omega = none) and of the real robot (23.6, the paper)\n";
  // Each bar's n above it when the bars differ or are few; else the title's n says it.
  const bool sameN = std::adjacent_find(nBars.begin(), nBars.end(), std::not_equal_to<int>()) == nBars.end();
  s << "plot \"fig14.csv\" using 2:4:" << gpZeroIfNaN(5) << " with boxerrorbars lt 1 fs solid 0.7 title \"obstacle, mean ± SD\", \\\n";
  // Many bars (a sweep): only those with fewer trials than the most (failed ones left out) get a label.
  const int most = nBars.empty() ? 0 : *std::max_element(nBars.begin(), nBars.end());
  if (fx <= 6)
    s << "     \"\" using 2:($4 + " << gpZeroIfNaN(5) << "):(sprintf(\"n = %d\", $3)) with labels offset 0,0.7 font \",13\" notitle, \\\n";
  else if (!sameN)
    s << "     \"\" using 2:($4 + " << gpZeroIfNaN(5) << "):($3 < " << most
      << " ? sprintf(\"n = %d\", $3) : \"\") with labels offset 0,0.7 font \",13\" notitle, \\\n";
  // The values in the key (as labels above the two narrow bars they ran into each other).
  const std::string model = std::isfinite(ref) ? "model: " + num(ref, "%.3g") +
                                                     (std::isfinite(refSd) ? " ± " + num(refSd, "%.2g") : std::string())
                                               : std::string("model: not in these results");
  s << "     \"fig14_reference.csv\" using 2:3:($2 - 0.15):($2 + 0.15):(0):3 every ::0::0 with boxxyerror lt 7 fs solid 0.5 "
       "title \"" << gpString(model) << "\", \\\n"
    << "     \"\" using 2:3:($2 - 0.15):($2 + 0.15):(0):3 every ::1::1 with boxxyerror lt 8 fs pattern 4 "
       "title \"real robot (the paper): 23.6\"\n";
  f14.figures.push_back(b.figure("fig14", "Fig. 14: specific resistance per omega", "",
                                 {{"fig14.csv", csvText({"omega", "x", "n", "epsilon_mean", "epsilon_sd", "obstacle"}, fcsv)},
                                  {"fig14_reference.csv", csvText({"what", "x", "epsilon", "epsilon_sd"}, refRows)}},
                                 fx > 6 ? kDoubleColumnPx : kSingleColumnPx, Condition::named ? 820 : 720, s.str()));
  f14.sentence = "Specific resistance ε per ω, mean with SD bars over the repetitions (" + n14 +
                 std::string(fx <= 6 ? ", written above each bar" : !sameN ? ", written above each bar with fewer" : "") + "); at the right, with no obstacle, the model walking 1 m" +
                 std::string(std::isfinite(ref) ? "" : " (absent from these results)") +
                 " beside the real robot's 23.6 (the paper; hatched).";
  f14.remarks.push_back(runsRemark(in, "energy", n14));
  if (!e.failed.empty()) f14.remarks.push_back(e.failedRemark());
  return f14;
}


std::string EnergyTable::failedRemark() const {
  return "Left out of P_t, ε and the tests, as trials that did not walk the 1 m: " + failed +
         ". n counts every trial, the means are over the successes.";
}

std::string EnergyTable::nText() const {
  std::vector<int> ns;
  for (const auto& r : csv) ns.push_back(std::stoi(r[1]));
  return reports::nText(ns, "trial", "condition");
}

}  // namespace amos::reports
