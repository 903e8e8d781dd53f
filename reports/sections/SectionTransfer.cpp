// Experiment 5: the ρ1 learned in simulation on the robot over the serial link (experiment
// "transfer": amos robot against amos emulate, the Simbody model behind the real robot's
// protocol), success rate and distance per obstacle height.
#include "reports/sections/HeatmapCells.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "plot/Gnuplot.h"
#include "records/JsonFields.h"
#include "records/TrialRecord.h"
#include "reports/SectionKit.h"

namespace amos::reports {
using nlohmann::json;

namespace {

struct TransferCell {
  int n = 0, ok = 0, link_failed = 0, left_lane = 0;
  std::vector<double> distance, rho1;
  double cycles = 0, valid = 0;  // summed over the runs' link counters
};

// The config value of the first results directory holding records of `experiment`, NaN when
// absent (the transfer's runs are pooled; their rate is the experiment file's).
double configNumber(const Inputs& in, const std::string& experiment, const std::string& key) {
  for (const ResultsDir& r : in.results)
    if (std::any_of(r.records.begin(), r.records.end(), [&](const Record& R) { return R.experiment == experiment; }))
      if (const double v = records::numberOr(records::objectOrEmpty(r.manifest, "config"), key.c_str()); !std::isnan(v))
        return v;
  return kNaN;
}

}  // namespace

std::optional<Section> transferSection(const SectionInput& si) {
  const Inputs& in = si.in;
  const auto recs = recordsOf(in, "transfer", "trial");
  if (recs.empty()) return std::nullopt;  // no transfer run among the inputs: not this bundle's experiment
  Section s{"transfer", "Experiment 5: the learned weights on the emulated robot over the serial link", "", "", {}, {}, {},
            {}, {}, {}};
  std::map<double, TransferCell> by;
  for (const Record* R : recs) {
    const double h = R->param("h_m");
    if (std::isnan(h)) throw InputError(R->where() + ": transfer record without params.h_m");
    TransferCell& c = by[std::round(h * 1e5) / 1e5];
    const records::TrialRecord t = records::TrialRecord::fromJson(R->j);
    ++c.n;
    c.ok += t.succeeded();
    c.link_failed += t.outcome && *t.outcome == "link-failed";
    c.left_lane += t.outcome && *t.outcome == "left-lane";
    if (t.distance_m && std::isfinite(*t.distance_m)) c.distance.push_back(*t.distance_m);
    if (const double r = R->param("rho1"); std::isfinite(r)) c.rho1.push_back(r);
    if (t.link) {  // tolerant: a counter of another type counts as absent
      const double cycles = records::numberOr(*t.link, "cycles"), valid = records::numberOr(*t.link, "valid");
      if (std::isfinite(cycles) && std::isfinite(valid)) c.cycles += cycles, c.valid += valid;
    }
  }
  // The same heights' wave trials of Fig. 12 A (learned weights), when in the bundle.
  std::map<double, std::pair<int, int>> model;  // h -> (successes, n)
  if (const auto heat = recordsOf(in, "heatmap", "trial"); !heat.empty()) {
    HeatmapCells hc = heatmapCells(heat);
    for (const auto& [key, cell] : hc.by["learned"])
      if (key.second == "wave") model[key.first] = {cell.ok, cell.n};
  }
  const double rate = configNumber(in, "transfer", "control_rate_hz");
  const double heatRate = configNumber(in, "heatmap", "control_rate_hz");
  const std::string modelLabel =
      "Fig. 12 A, wave (" + (std::isfinite(heatRate) ? num(heatRate) + " Hz model)" : std::string("model)"));
  Table tab{{"h [cm]", "runs", "successes", "success rate", "distance [m] (mean ± SD)", "ρ1", "valid link cycles"}, {}};
  if (!model.empty()) tab.header.push_back(modelLabel);
  std::vector<std::vector<std::string>> rows;
  std::vector<int> ns;
  int linkFailed = 0, leftLane = 0;
  for (const auto& [h, c] : by) {
    const double success = static_cast<double>(c.ok) / c.n;
    const Stat d = stat(c.distance), r = stat(c.rho1);
    const auto m = model.find(h);
    const double modelRate = m == model.end() ? kNaN : static_cast<double>(m->second.first) / m->second.second;
    rows.push_back({heightCm(h), std::to_string(c.n), std::to_string(c.ok), num(success, "%.4f"), num(d.mean), num(d.sd),
                    num(r.mean), num(c.cycles > 0 ? c.valid / c.cycles : kNaN, "%.4f"), num(modelRate, "%.4f")});
    std::vector<std::string> trow = {heightCm(h),
                                     std::to_string(c.n),
                                     std::to_string(c.ok),
                                     num(success, "%.2f"),
                                     pm(d, "%.3f"),
                                     num(r.mean, "%.4f"),
                                     c.cycles > 0 ? num(100 * c.valid / c.cycles, "%.1f") + " %" : "–"};
    if (!model.empty())
      trow.push_back(m == model.end() ? "–"
                                      : num(modelRate, "%.2f") + " (" + std::to_string(m->second.first) + "/" +
                                            std::to_string(m->second.second) + ")");
    tab.rows.push_back(trow);
    ns.push_back(c.n);
    linkFailed += c.link_failed;
    leftLane += c.left_lane;
  }
  const std::string n5 = nText(ns, "run", "height");
  const std::string hz = std::isfinite(rate) ? num(rate) + " Hz" : "the experiment's control rate";
  std::ostringstream g;
  g << "set title \"Transfer to the emulated robot at " << gpString(hz) << " (" << gpString(n5) << ")\"\n"
    << "set xlabel \"obstacle height h [cm]\"\nset ylabel \"success rate\"\nset yrange [0:1.12]\nset ytics 0.2\n"
    // The key below the x label (inside, bottom left, it covered the 0/1 label of a failed run).
    << "set bmargin at screen 0.24\nset key at screen 0.5, screen 0.06 center center horizontal\nset xtics 1\n"
    << "set xrange [" << num(100 * by.begin()->first - 0.5) << ":"
    << num(100 * by.rbegin()->first + 0.5) << "]\n"
    << "plot \"transfer.csv\" using 1:4 with linespoints lt 1 pt 7 title \"amos robot ↔ amos emulate\", \\\n"
    << "     \"\" using 1:4:(sprintf(\"%d/%d\", $3, $2)) with labels offset 0,0.8 font \",12\" notitle";
  if (!model.empty()) g << ", \\\n     \"\" using 1:9 with linespoints lt 3 pt 5 dt 2 title \"" << gpString(modelLabel) << "\"";
  g << "\n";
  s.figures.push_back(si.b.figure("transfer", "Experiment 5: success rate on the emulated robot", "",
                                  {{"transfer.csv", csvText({"h_cm", "n", "successes", "success_rate", "distance_mean_m",
                                                             "distance_sd_m", "rho1", "valid_cycle_fraction",
                                                             "model_success_rate"},
                                                            rows)}},
                                  kDoubleColumnPx, 560, g.str()));
  const double fixedRho1 = configNumber(in, "transfer", "rho1");  // null (NaN): from the weights table
  s.sentence = (std::isfinite(fixedRho1) ? "A fixed ρ1 = " + num(fixedRho1) + " (amos run transfer --rho1)"
                                         : std::string("The weights learned in simulation (ρ1 from experiment 2's "
                                                       "learned-weights table at each height, learned at the original "
                                                       "simulation's 10 Hz)")) +
               " run by `amos robot` at " + hz + " over a serial link (a pty) to `amos emulate`, which answers in the real "
               "robot's protocol from the Simbody model: an emulation of the transfer to AMOS II, not the real robot. "
               "A run succeeds as a trial of Fig. 12 does: the trunk gets the goal distance ahead without having left "
               "the lane (0.5 m to either side of its start) before, judged from the emulator's log of the trunk.";
  s.remarks.push_back(runsRemark(in, "transfer", n5));
  if (linkFailed > 0)
    s.remarks.push_back(std::to_string(linkFailed) + " run(s) ended with a failed link (outcome link-failed); they count as "
                        "unsuccessful.");
  if (leftLane > 0)
    s.remarks.push_back(std::to_string(leftLane) + " run(s) left the lane (outcome left-lane); they count as unsuccessful.");
  s.tables.push_back(tab);
  return s;
}

}  // namespace amos::reports
