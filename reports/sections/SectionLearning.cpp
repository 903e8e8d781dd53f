// Fig. 8: one learning run over time, its phases shaded (experiment "convergence" or amos learn --out),
// and the distribution of experiment 1's convergence times (one point per run, mean ± SD).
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

// Fig. 8's second figure (issue #14, experiment 1): each run's convergence time as a point,
// with the mean ± SD of the converged runs (records::aggregateLearning, as the summary).
static void convergenceTimesFigure(const Inputs& in, Bundle& b, Section& s) {
  const auto recs = recordsOf(in, "convergence", "learn");
  std::vector<records::LearnRecord> runs;
  std::vector<std::vector<std::string>> rows;
  for (const Record* R : recs) {
    runs.push_back(records::LearnRecord::fromJson(R->j));
    const records::LearnRecord& L = runs.back();
    if (!L.hasConverged() || !std::isfinite(L.convergence_time_s)) continue;
    const double seed = R->param("seed");
    rows.push_back({std::to_string(rows.size()), std::isfinite(seed) ? num(seed, "%.0f") : "–", num(L.convergence_time_s)});
  }
  if (rows.empty()) return;
  const records::LearnCell c = records::aggregateLearning(runs);
  const Stat& st = c.convergence_time_s;
  const std::string n = "n = " + std::to_string(st.n) + " converged of " + amos::plural(c.n, "run");
  std::ostringstream g;
  // One column wide: the title in two lines (in one it was clipped at both sides), the key
  // below the plot and its x label, where it has the width (placed: gnuplot ran it into the label).
  g << "set title \"Convergence times, experiment 1\\n{/*0.85 mean ± SD; " << gpString(n) << "}\"\n"
    << "set xlabel \"run\"\nset ylabel \"convergence time [s]\"\nset yrange [0:*]\nset xrange [-0.6:" << rows.size() - 0.4
    << "]\nset xtics 1\nset bmargin at screen 0.32\nset key at screen 0.5, screen 0.1 center center vertical Left reverse\nMEAN = " << num(st.mean) << "\n";
  if (st.hasSd()) g << "SD = " << num(st.sd) << "\n";
  g << "plot \"fig8_times.csv\" using 1:3 with points pt 7 ps 1.6 lt 1 title \"one run\", \\\n"
    << "     MEAN with lines lt 2 lw 2 title sprintf(\"mean %.0f s\", MEAN)";
  if (st.hasSd())
    g << ", \\\n     MEAN + SD with lines lt 2 dt 2 title sprintf(\"± SD %.0f s\", SD), \\\n"
      << "     MEAN - SD with lines lt 2 dt 2 notitle";
  g << "\n";
  s.figures.push_back(b.figure("fig8_times", "Fig. 8: convergence times of experiment 1", "",
                               {{"fig8_times.csv", csvText({"run", "seed", "convergence_time_s"}, rows)}}, kSingleColumnPx, 620,
                               g.str()));
  s.remarks.push_back("Second figure: the convergence time of each run of experiment 1 (simulated time until ρ1 last "
                      "changed) and their mean ± SD: " + pm(st, "%.0f") + " s, " + n + "; " +
                      (quickRun(in, "convergence") ? "a quick run (amos run convergence --quick)." : "not --quick."));
}

// Fig. 8: one learning run's time series.
std::optional<Section> learningSection(const SectionInput& si) {
  const Inputs& in = si.in;
  Bundle& b = si.b;
  Section s{"fig8", "Fig. 8: a learning run", "", "", {}, {}, {}, {}, {}, {}};
  const LearnOutput* pick = nullptr;
  for (const ResultsDir& r : in.results)
    for (const Series& se : r.series)
      if (!pick && se.learning && se.experiment == "convergence")
        for (const LearnOutput& l : in.learns)
          if (l.dir == se.dir) pick = &l;
  for (const LearnOutput& l : in.learns)
    if (!pick && l.label == l.dir) pick = &l;  // given directly (amos learn --out)
  if (!pick && !in.learns.empty()) pick = &in.learns.front();
  if (!pick) {
    s.notice = "no learning run (amos learn --out, or a kept learning.csv of experiment \"convergence\") among the inputs";
    return s;
  }
  const CsvTable t = readCsv(pick->dir + "/learning.csv", {"event"});
  if (!t.skipped_partial.empty()) s.remarks.push_back(t.skipped_partial);
  const std::vector<std::string> cols = {"time_s", "rho1_right", "rho1_left", "x1_right", "x1_left", "x0_right",
                                         "x0_left", "bj_output", "us_right", "us_left"};
  for (const auto& c : cols) t.index(c);
  if (t.rows.size() < 2) throw InputError(t.path + ": fewer than 2 rows");
  const std::vector<std::string>& ev = t.text.count("event") ? t.text.at("event") : std::vector<std::string>();
  // Phases: I until rho1 first changes (or the first reflex when it never does), II until its last change, III after.
  const std::size_t n = t.rows.size();
  auto rho = [&](std::size_t i) { return 0.5 * (t.at(i, "rho1_right") + t.at(i, "rho1_left")); };
  double tFirst = kNaN, tLast = kNaN, tReflex = kNaN;
  for (std::size_t i = 1; i < n; ++i)
    if (rho(i) != rho(i - 1)) {
      if (std::isnan(tFirst)) tFirst = t.at(i, "time_s");
      tLast = t.at(i, "time_s");
    }
  for (std::size_t i = 0; i < ev.size(); ++i)
    if (ev[i] == "reflex") {
      tReflex = t.at(i, "time_s");
      break;
    }
  const double t0 = t.at(0, "time_s"), tEnd = t.at(n - 1, "time_s");
  const bool converged = pick->summary.is_object() && pick->summary.contains("converged") && pick->summary["converged"].is_boolean() &&
                         pick->summary["converged"].get<bool>();
  struct Phase {
    std::string name;
    double a, b;
    const char* colour;
  };
  std::vector<Phase> phases;
  const double end1 = std::isfinite(tFirst) ? tFirst : (std::isfinite(tReflex) ? tReflex : tEnd);
  phases.push_back({"I no leaning", t0, end1, "#e8e8e8"});
  if (std::isfinite(tFirst)) {
    phases.push_back({"II ρ_1 growing", tFirst, tLast, "#fde9c8"});
    phases.push_back({converged ? "III converged" : "III unchanged (not converged)", tLast, tEnd, "#d4ecdf"});
  }
  // Decimation for long runs: min and max of every column per bucket (an envelope).
  std::vector<std::vector<std::string>> rows;
  const std::size_t maxRows = 6000;
  std::vector<int> idx;
  for (const auto& c : cols) idx.push_back(t.index(c));
  std::string decimated;
  if (n <= maxRows) {
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<std::string> r;
      for (int k : idx) r.push_back(num(t.rows[i][k], "%.6g"));
      rows.push_back(r);
    }
  } else {
    const std::size_t buckets = maxRows / 2;
    for (std::size_t bk = 0; bk < buckets; ++bk) {
      const std::size_t a = bk * n / buckets, e = (bk + 1) * n / buckets;
      std::vector<std::string> lo, hi;
      for (std::size_t k = 0; k < idx.size(); ++k) {
        double mn = t.rows[a][idx[k]], mx = mn;
        for (std::size_t i = a; i < e; ++i) mn = std::min(mn, t.rows[i][idx[k]]), mx = std::max(mx, t.rows[i][idx[k]]);
        if (k == 0) mn = t.rows[a][idx[0]], mx = t.rows[e - 1][idx[0]];
        lo.push_back(num(mn, "%.6g"));
        hi.push_back(num(mx, "%.6g"));
      }
      rows.push_back(lo);
      rows.push_back(hi);
    }
    decimated = "The " + std::to_string(n) + " control steps are drawn as " + std::to_string(buckets) +
                " buckets, each as its minimum and maximum (an envelope) — fig8.csv holds the envelope; the run's own "
                "learning.csv has every step.";
    s.remarks.push_back(decimated);
  }
  std::vector<std::vector<std::string>> prow;
  for (const Phase& p : phases) prow.push_back({p.name, num(p.a, "%.6g"), num(p.b, "%.6g")});
  std::ostringstream g;
  g << "# Phases (fig8_phases.csv): I until rho1 first changes, II until its last change, III after.\n";
  int obj = 1;
  for (const Phase& p : phases)
    g << "set object " << obj++ << " rect from " << num(p.a, "%.6g") << ", graph 0 to " << num(p.b, "%.6g")
      << ", graph 1 fc rgb \"" << p.colour << "\" fs solid 1.0 noborder behind\n";
  // The title names the run by what it was (obstacle, gait, seed), never by its directory.
  std::string what;
  if (pick->summary.is_object()) {
    const json& sm = pick->summary;
    if (sm.contains("obstacle") && sm["obstacle"].is_string()) what = "obstacle " + sm["obstacle"].get<std::string>();
    if (sm.contains("gait") && sm["gait"].is_string()) what += (what.empty() ? "" : ", ") + sm["gait"].get<std::string>();
    if (sm.contains("seed") && sm["seed"].is_number_integer()) what += (what.empty() ? "seed " : ", seed ") + sm["seed"].dump();
  }
  g << "set xrange [" << num(t0, "%.6g") << ":" << num(tEnd, "%.6g") << "]\nset key outside right top vertical\n"
    << "set lmargin at screen 0.12\nset rmargin at screen 0.78\n"
    << "set multiplot layout 5,1 title \"One learning run (n = 1)" << (what.empty() ? "" : ": " + gpString(what))
    << "\" noenhanced font \",16\"\nset format x \"\"\nunset xlabel\n";
  int lab = 100;
  for (const Phase& p : phases) {
    // The phase names stand in a strip above the first panel, not over the data; a narrow
    // phase (e.g. a short phase I or III) gets its name beside its start or end, one line
    // higher, so that it cannot run into the name of the wide phase next to it.
    const double span = tEnd - t0, pad = 0.01 * span;
    const bool narrow = p.b - p.a < 0.15 * span, early = p.a - t0 < 0.5 * span;
    const double x = !narrow ? 0.5 * (p.a + p.b) : early ? p.a + pad : p.b - pad;
    g << "set label " << lab++ << " \"" << gpString(p.name) << "\" at " << num(x, "%.6g") << ", graph 1 offset 0," << (narrow ? "1.9 " : "0.7 ")
      << (!narrow ? "center" : early ? "left" : "right") << " font \",13\"\n";
  }
  g << "set tmargin 3.3\n";
  // y tics: about four per panel (gnuplot's automatic ones crowd the short panels).
  auto tics = [&](std::initializer_list<int> cs) {
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t i = 0; i < n; ++i)
      for (int c : cs) {
        const double v = t.rows[i][idx[c]];
        if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
      }
    const double range = hi > lo ? hi - lo : 1.0;
    const double raw = range / 4, mag = std::pow(10.0, std::floor(std::log10(raw)));
    const double step = (raw / mag < 1.5 ? 1 : raw / mag < 3.5 ? 2 : raw / mag < 7.5 ? 5 : 10) * mag;
    return "set ytics " + num(step, "%.3g") + "\n";
  };
  g << tics({1, 2}) << "set ylabel \"ρ_1\"\nplot \"fig8.csv\" using 1:2 with lines lt 1 title \"ρ_1 right\", \"\" using 1:3 with lines lt 2 title \"ρ_1 left\"\n";
  g << "unset label\nset tmargin 0.6\n";
  g << tics({3, 4}) << "set ylabel \"x_1 (predictive)\"\nplot \"fig8.csv\" using 1:4 with lines lt 1 lw 1.2 title \"x_1 right\", \"\" using 1:5 with lines lt 2 lw 1.2 title \"x_1 left\"\n";
  g << tics({5, 6}) << "set ylabel \"x_0 (reflex)\"\nplot \"fig8.csv\" using 1:6 with lines lt 1 lw 1.2 title \"x_0 right\", \"\" using 1:7 with lines lt 2 lw 1.2 title \"x_0 left\"\n";
  g << tics({7}) << "set ylabel \"BJ output\"\nplot \"fig8.csv\" using 1:8 with lines lt 3 lw 1.2 title \"BJ output\"\n";
  g << "set format x \"%g\"\nset xlabel \"time [s]\"\n";
  g << tics({8, 9}) << "set ylabel \"US (raw)\"\nplot \"fig8.csv\" using 1:9 with lines lt 1 lw 1 title \"US right\", \"\" using 1:10 with lines lt 2 lw 1 title \"US left\"\n";
  g << "unset multiplot\n";
  s.figures.push_back(b.figure("fig8", "Fig. 8: learning run time series", "",
                               {{"fig8.csv", csvText(cols, rows)}, {"fig8_phases.csv", csvText({"phase", "start_s", "end_s"}, prow)}},
                               kDoubleColumnPx, 1150, g.str()));
  std::string ph;
  for (const Phase& p : phases) ph += (ph.empty() ? "" : "; ") + p.name + " " + num(p.a, "%.0f") + "–" + num(p.b, "%.0f") + " s";
  s.remarks.push_back("Runs: n = 1 learning run (" + pick->label + ")" +
                      (pick->label != pick->dir && quickRun(in, "convergence") ? ", from a quick run (amos run convergence --quick)" : "") +
                      ".");
  s.sentence = "The learning run " + pick->label + " over time: ICO weight ρ1, predictive input x1, reflex input x0, the "
               "backbone joint's motor output and the raw ultrasonic signals, with the phases shaded (" + ph +
               "; boundaries from the data: the first and the last change of ρ1).";
  convergenceTimesFigure(in, b, s);
  return s;
}

}  // namespace amos::reports
