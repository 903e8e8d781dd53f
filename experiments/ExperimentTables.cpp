#include "experiments/ExperimentTables.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

#include "records/AtomicFile.h"
#include "records/NoFollow.h"
#include "records/JsonFields.h"
#include "records/LearnAggregate.h"
#include "records/LearnRecord.h"
#include "records/TrialRecord.h"
#include "records/Stats.h"

namespace amos::app {
namespace {

using nlohmann::json;

std::string num(double v, int prec = 6) {
  if (!std::isfinite(v)) return "";
  std::ostringstream os;
  os << std::setprecision(prec) << v;
  return os.str();
}

// Records are read back from files: fields are read tolerantly (records/JsonFields.h).
using records::countOr0;
using records::isTrue;
using records::numberOr;
using records::textOr;
using records::valueOrNaN;
const json& paramsOf(const json& r) { return records::objectOrEmpty(r, "params"); }

// Groups records by a cell id, in first-seen order of the ids produced by `order`.
struct Groups {
  std::vector<std::string> order;
  std::map<std::string, std::vector<const json*>> by;
  void add(const std::string& id, const json* r) {
    if (!by.count(id)) order.push_back(id);
    by[id].push_back(r);
  }
};

// A cell id without the trailing "/rep=N" of the key.
std::string cellOf(const std::string& key) {
  const auto p = key.rfind("/rep=");
  return p == std::string::npos ? key : key.substr(0, p);
}

// The canonical order of cells: from the configuration's run list.
std::vector<std::string> canonicalCells(const ExperimentConfig& cfg) {
  std::vector<std::string> cells;
  for (const RunSpec& r : makeRuns(cfg, 0)) {
    const std::string c = cellOf(r.key);
    if (cells.empty() || cells.back() != c) cells.push_back(c);
  }
  return cells;
}

Groups group(const ExperimentConfig& cfg, const std::vector<json>& records) {
  Groups g;
  std::map<std::string, std::vector<const json*>> tmp;
  for (const json& r : records) tmp[cellOf(r["key"].get<std::string>())].push_back(&r);
  for (auto& [c, v] : tmp)  // within a cell by key: the same tables whatever order the runs finished in
    std::stable_sort(v.begin(), v.end(), [](const json* a, const json* b) { return (*a)["key"] < (*b)["key"]; });
  for (const std::string& c : canonicalCells(cfg))
    if (tmp.count(c)) g.order.push_back(c), g.by[c] = tmp[c], tmp.erase(c);
  for (auto& [c, v] : tmp) g.order.push_back(c), g.by[c] = v;  // not in the grid (should not happen)
  return g;
}

// rho1* of a cell's learning runs: the one aggregation (records/LearnAggregate.h).
records::LearnCell learnStats(const std::vector<const json*>& rs) {
  std::vector<records::LearnRecord> runs;
  for (const json* r : rs) runs.push_back(records::LearnRecord::fromJson(*r));
  return records::aggregateLearning(runs);
}

using Files = std::vector<std::pair<std::string, std::string>>;
void write(const std::string& rel, const std::string& text, Files& out) { out.push_back({rel, text}); }

std::string gaitOf(const json& p) { return textOr(p, "gait"); }

// "mean ± SD" in a Markdown table: "—" without values, the mean and "(n = 1)" for one (its
// SD is undefined, records/Stats.h).
std::string meanSdText(const records::Stats& t, int mean_prec, int sd_prec) {
  if (t.n == 0) return "—";
  return num(t.mean, mean_prec) + (t.hasSd() ? " ± " + num(t.sd, sd_prec) : std::string(" (n = 1)"));
}

}  // namespace

WeightsTable weightsFromRecords(const ExperimentConfig& cfg, const std::vector<json>& records) {
  WeightsTable t;
  t.mu = cfg.mu;
  t.harness = cfg.harness;
  const Groups g = group(cfg, records);
  for (const std::string& id : g.order) {
    const auto& rs = g.by.at(id);
    const json& p = paramsOf(*rs.front());
    const double h = numberOr(p, "h_m"), cv = numberOr(p, "c");
    if (!std::isfinite(h) || !std::isfinite(cv)) continue;  // not a cell of the grid
    const records::LearnCell s = learnStats(rs);
    if (!std::isfinite(s.rho1.mean)) continue;  // every run diverged
    WeightsCell c;
    c.h_m = h;
    c.c = cv;
    c.gait = gaitOf(p);
    c.n = s.n;
    c.n_converged = s.n_converged;
    c.mean = s.rho1.mean;
    c.sd = s.rho1.sd;  // NaN (null in weights.json) for fewer than two runs
    c.basis = s.basis;
    c.converged_fraction = s.convergedFraction();
    if (s.convergence_time_s.n > 0) {
      c.convergence_time_mean_s = s.convergence_time_s.mean;
      if (s.convergence_time_s.hasSd()) c.convergence_time_sd_s = s.convergence_time_s.sd;
    }
    // What the reader of the table (WeightsTable::fromJson) accepts; damaged records are named.
    if (!(c.h_m >= 0 && c.h_m <= 1) || !(c.c > 0 && c.c <= 0.19) || !(c.mean >= 0 && c.mean <= 100))
      throw std::runtime_error("records of " + id + ": h_m " + num(c.h_m) + ", c " + num(c.c) + ", rho1* " + num(c.mean) +
                               " are not a learned weight (h_m in [0, 1] m, c in (0, 0.19], rho1 in [0, 100])");
    for (const WeightsCell& o : t.cells)
      if (o.h_m == c.h_m && o.c == c.c)
        throw std::runtime_error("records of " + id + ": a second cell for h_m " + num(c.h_m) + ", c " + num(c.c));
    t.cells.push_back(c);
  }
  return t;
}

std::vector<std::string> writeTables(const std::string& dir, const ExperimentConfig& cfg, const std::vector<json>& records) {
  const Files files = tableFiles(cfg, records);  // everything computed before anything is written
  records::makeDirectoriesInside(dir, "tables");  // tables/ a link: refused, nothing written
  std::vector<std::string> out;
  for (const auto& [rel, text] : files) {
    records::writeFileAtomic(dir + "/" + rel, text);
    out.push_back(rel);
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> tableFiles(const ExperimentConfig& cfg, const std::vector<json>& records) {
  Files out;
  const Groups g = group(cfg, records);
  const std::string e = cfg.experiment;

  if (cfg.kind() == "learn") {
    // One row per cell: rho1* mean +- SD, converged fraction, convergence time.
    std::ostringstream csv, md;
    const bool byObstacle = e == "complex";
    csv << (byObstacle ? "obstacle,spec," : "h_m,") << "gait,c,n,n_converged,converged_fraction,n_diverged,basis,"
        << "rho1_mean,rho1_sd,convergence_time_mean_s,convergence_time_sd_s\n";
    md << "| " << (byObstacle ? "obstacle" : "h [cm]") << " | gait | c | n | converged | rho1* mean | rho1* SD | "
       << "convergence time [s] |\n|---|---|---|---|---|---|---|---|\n";
    for (const std::string& id : g.order) {
      const auto& rs = g.by.at(id);
      const json& p = paramsOf(*rs.front());
      const records::LearnCell s = learnStats(rs);
      const double frac = s.convergedFraction();
      if (byObstacle) csv << textOr(p, "obstacle_name") << ",\"" << textOr(p, "obstacle") << "\",";
      else csv << num(numberOr(p, "h_m")) << ',';
      csv << gaitOf(p) << ',' << num(numberOr(p, "c")) << ',' << s.n << ',' << s.n_converged << ',' << num(frac) << ','
          << s.n_diverged << ',' << s.basis << ',' << num(s.rho1.mean) << ',' << num(s.rho1.sd) << ','
          << num(s.convergence_time_s.mean) << ',' << num(s.convergence_time_s.sd) << '\n';
      md << "| " << (byObstacle ? textOr(p, "obstacle_name") : num(numberOr(p, "h_m") * 100, 3)) << " | " << gaitOf(p)
         << " | " << num(numberOr(p, "c")) << " | " << s.n << " | " << s.n_converged << " | " << num(s.rho1.mean, 4) << " | "
         << num(s.rho1.sd, 4) << " | " << meanSdText(s.convergence_time_s, 4, 3) << " |\n";
    }
    write("tables/" + e + ".csv", csv.str(), out);
    write("tables/" + e + ".md", md.str(), out);
    // Every run (one row per record), e.g. the single convergence run of Fig. 8.
    std::ostringstream runs;
    runs << "key,outcome,rho1,rho1_right,rho1_left,converged,convergence_time_s,rho1_last_change_s,time_s,trials,reflexes,"
            "successes,climbs,wall_s\n";
    for (const std::string& id : g.order)
      for (const json* r : g.by.at(id)) {
        const records::LearnRecord l = records::LearnRecord::fromJson(*r);
        runs << (*r)["key"].get<std::string>() << ',' << l.outcome << ',' << num(l.rho1, 9) << ',' << num(l.rho1_right, 9)
             << ',' << num(l.rho1_left, 9) << ',' << (l.converged ? "true" : "false") << ',' << num(l.convergence_time_s)
             << ',' << num(l.rho1_last_change_s) << ',' << num(l.time_s) << ',' << l.trials << ',' << l.reflexes << ',' << l.successes << ',' << l.climbs << ','
             << num(numberOr(*r, "wall_s"), 4) << '\n';
      }
    write("tables/runs.csv", runs.str(), out);
    if (e == "weights") out.push_back({"weights.json", weightsFromRecords(cfg, records).toJson().dump(2) + "\n"});
    return out;
  }

  if (e == "heatmap") {
    std::ostringstream csv;
    csv << "config,h_m,gait,c,n,successes,success_rate,reflex,timeout,fell,left_lane,diverged,rho1,omega,mean_time_success_s\n";
    // config -> h -> c -> rate (for the matrices)
    std::map<std::string, std::map<double, std::map<double, double>>> rate;
    for (const std::string& id : g.order) {
      const auto& rs = g.by.at(id);
      const json& p = paramsOf(*rs.front());
      std::map<std::string, int> n;
      std::vector<double> ts;
      for (const json* r : rs) {
        const records::TrialRecord t = records::TrialRecord::fromJson(*r);
        ++n[t.outcome.value_or("")];
        if (t.succeeded()) ts.push_back(valueOrNaN(t.time_s));
      }
      const double sr = double(n["success"]) / double(rs.size());
      if (std::isfinite(numberOr(p, "h_m")) && std::isfinite(numberOr(p, "c")))  // (NaN is no map key)
        rate[textOr(p, "config")][numberOr(p, "h_m")][numberOr(p, "c")] = sr;
      csv << textOr(p, "config") << ',' << num(numberOr(p, "h_m")) << ',' << gaitOf(p) << ',' << num(numberOr(p, "c")) << ','
          << rs.size() << ',' << n["success"] << ',' << num(sr) << ',' << n["reflex"] << ',' << n["timeout"] << ','
          << n["fell"] << ',' << n["left-lane"] << ',' << n["diverged"] << ',' << num(numberOr(p, "rho1")) << ','
          << num(numberOr(p, "omega")) << ',' << num(records::stats(ts).mean) << '\n';
    }
    write("tables/heatmap.csv", csv.str(), out);
    std::ostringstream md;
    for (const std::string& conf : cfg.configs) {
      if (!rate.count(conf)) continue;
      std::ostringstream m;
      m << "h_m";
      for (const std::string& gname : cfg.gaits) m << ',' << gname;
      m << '\n';
      md << "### " << conf << " (success rate)\n\n| h [cm] |";
      for (const std::string& gname : cfg.gaits) md << ' ' << gname << " |";
      md << "\n|---|";
      for (size_t i = 0; i < cfg.gaits.size(); ++i) md << "---|";
      md << '\n';
      for (double h : cfg.heights_m) {
        m << num(h);
        md << "| " << num(h * 100, 3) << " |";
        for (const std::string& gname : cfg.gaits) {
          const auto& byH = rate[conf];
          const double c = gaitC(gname);
          const bool have = byH.count(h) && byH.at(h).count(c);
          m << ',' << (have ? num(byH.at(h).at(c), 4) : "");
          md << ' ' << (have ? num(byH.at(h).at(c), 3) : "—") << " |";
        }
        m << '\n';
        md << '\n';
      }
      md << '\n';
      write("tables/heatmap_" + conf + ".csv", m.str(), out);
    }
    write("tables/heatmap.md", md.str(), out);
    return out;
  }

  if (e == "energy") {
    std::ostringstream csv, md;
    csv << "obstacle,spec,gait,c,omega,rho1,n,successes,reflex_trials,energy_mean_ws,energy_sd_ws,"
           "specific_resistance_mean,specific_resistance_sd,time_mean_s,time_sd_s,mean_power_mean_w\n";
    md << "| obstacle | omega | rho1 | n | reached 1 m | P_t [W·s] | epsilon | time [s] |\n|---|---|---|---|---|---|---|---|\n";
    for (const std::string& id : g.order) {
      const auto& rs = g.by.at(id);
      const json& p = paramsOf(*rs.front());
      std::vector<double> en, eps, t, pw;
      int succ = 0, refl = 0;
      for (const json* r : rs) {
        const records::TrialRecord tr = records::TrialRecord::fromJson(*r);
        if (tr.succeeded()) ++succ;
        if (tr.reflex_periods.value_or(0) > 0) ++refl;
        for (auto [f, v] : {std::pair<const std::optional<double>*, std::vector<double>*>{&tr.energy_ws, &en},
                            {&tr.specific_resistance, &eps}, {&tr.time_s, &t}, {&tr.mean_power_w, &pw}})
          if (std::isfinite(valueOrNaN(*f))) v->push_back(**f);
      }
      const records::Stats E = records::stats(en), X = records::stats(eps), T = records::stats(t);
      const double em = E.mean, es = E.sd, xm = X.mean, xs = X.sd, tm = T.mean, tsd = T.sd;
      csv << textOr(p, "obstacle_name") << ",\"" << textOr(p, "obstacle") << "\"," << gaitOf(p) << ','
          << num(numberOr(p, "c")) << ',' << num(numberOr(p, "omega")) << ',' << num(numberOr(p, "rho1")) << ',' << rs.size()
          << ',' << succ << ',' << refl << ',' << num(em) << ',' << num(es) << ',' << num(xm) << ',' << num(xs) << ','
          << num(tm) << ',' << num(tsd) << ',' << num(records::stats(pw).mean) << '\n';
      md << "| " << textOr(p, "obstacle_name") << " | " << num(numberOr(p, "omega")) << " | " << num(numberOr(p, "rho1"), 4)
         << " | " << rs.size() << " | " << succ << " | " << meanSdText(E, 5, 3) << " | " << meanSdText(X, 4, 3) << " | "
         << num(tm, 4) << " |\n";
    }
    write("tables/energy.csv", csv.str(), out);
    write("tables/energy.md", md.str(), out);
    return out;
  }

  // transfer: one row per run
  std::ostringstream csv;
  csv << "key,outcome,h_m,gait,c,rho1,distance_m,lateral_m,time_s,cycles,valid,skipped,energy_ws,mean_current_a\n";
  for (const std::string& id : g.order)
    for (const json* r : g.by.at(id)) {
      const json& p = paramsOf(*r);
      const records::TrialRecord t = records::TrialRecord::fromJson(*r);
      const json link = t.link.value_or(json::object());
      csv << (*r)["key"].get<std::string>() << ',' << t.outcome.value_or("") << ',' << num(numberOr(p, "h_m")) << ','
          << gaitOf(p) << ',' << num(numberOr(p, "c")) << ',' << num(numberOr(p, "rho1")) << ',' << num(valueOrNaN(t.distance_m))
          << ',' << num(valueOrNaN(t.lateral_m)) << ',' << num(valueOrNaN(t.time_s)) << ',' << countOr0(link, "cycles") << ','
          << countOr0(link, "valid") << ',' << countOr0(link, "skipped") << ',' << num(valueOrNaN(t.energy_ws)) << ','
          << num(valueOrNaN(t.mean_current_a)) << '\n';
    }
  write("tables/transfer.csv", csv.str(), out);
  return out;
}

}  // namespace amos::app
