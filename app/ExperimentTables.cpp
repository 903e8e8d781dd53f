#include "app/ExperimentTables.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

#include "app/AtomicFile.h"
#include "app/FileSystem.h"

namespace amos::app {
namespace {

using nlohmann::json;

std::string num(double v, int prec = 6) {
  if (!std::isfinite(v)) return "";
  std::ostringstream os;
  os << std::setprecision(prec) << v;
  return os.str();
}

// Tolerant field access: records are read back from files, so a field may be absent or of
// another type (docs/results.md: readers ignore what they do not know).
double getD(const json& j, const char* k, double fallback = NAN) {
  return j.is_object() && j.contains(k) && j[k].is_number() ? j[k].get<double>() : fallback;
}
std::string getS(const json& j, const char* k) {
  return j.is_object() && j.contains(k) && j[k].is_string() ? j[k].get<std::string>() : std::string();
}
long getI(const json& j, const char* k) {
  const double v = getD(j, k, 0);
  return v >= -1e15 && v <= 1e15 ? static_cast<long>(v) : 0;
}
bool getB(const json& j, const char* k) { return j.is_object() && j.contains(k) && j[k].is_boolean() && j[k].get<bool>(); }
const json& paramsOf(const json& r) {
  static const json kNone = json::object();
  return r.contains("params") && r["params"].is_object() ? r["params"] : kNone;
}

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

struct LearnStats {
  int n = 0, n_converged = 0, n_diverged = 0;
  double mean = 0, sd = 0;
  std::string basis = "converged";
  double ct_mean = NAN, ct_sd = NAN;
};

LearnStats learnStats(const std::vector<const json*>& rs) {
  LearnStats s;
  std::vector<double> conv, all, ct;
  for (const json* r : rs) {
    ++s.n;
    const std::string o = getS(*r, "outcome");
    if (o == "diverged") {
      ++s.n_diverged;
      continue;
    }
    const double rho = getD(*r, "rho1");
    all.push_back(rho);
    if (o == "converged") {
      ++s.n_converged;
      conv.push_back(rho);
      const double t = getD(*r, "convergence_time_s");
      if (std::isfinite(t)) ct.push_back(t);
    }
  }
  const std::vector<double>& basis = conv.empty() ? all : conv;
  if (conv.empty()) s.basis = "all";
  if (basis.empty()) s.mean = s.sd = NAN;
  else std::tie(s.mean, s.sd) = meanSd(basis);
  if (!ct.empty()) std::tie(s.ct_mean, s.ct_sd) = meanSd(ct);
  return s;
}

using Files = std::vector<std::pair<std::string, std::string>>;
void write(const std::string& rel, const std::string& text, Files& out) { out.push_back({rel, text}); }

std::string gaitOf(const json& p) { return getS(p, "gait"); }

}  // namespace

std::pair<double, double> meanSd(const std::vector<double>& v) {
  if (v.empty()) return {NAN, NAN};
  double m = 0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  if (v.size() < 2) return {m, 0.0};
  double ss = 0;
  for (double x : v) ss += (x - m) * (x - m);
  return {m, std::sqrt(ss / static_cast<double>(v.size() - 1))};
}

WeightsTable weightsFromRecords(const ExperimentConfig& cfg, const std::vector<json>& records) {
  WeightsTable t;
  t.mu = cfg.mu;
  const Groups g = group(cfg, records);
  for (const std::string& id : g.order) {
    const auto& rs = g.by.at(id);
    const json& p = paramsOf(*rs.front());
    const double h = getD(p, "h_m"), cv = getD(p, "c");
    if (!std::isfinite(h) || !std::isfinite(cv)) continue;  // not a cell of the grid
    const LearnStats s = learnStats(rs);
    if (!std::isfinite(s.mean)) continue;  // every run diverged
    WeightsCell c;
    c.h_m = h;
    c.c = cv;
    c.gait = gaitOf(p);
    c.n = s.n;
    c.n_converged = s.n_converged;
    c.mean = s.mean;
    c.sd = s.sd;
    c.basis = s.basis;
    c.converged_fraction = s.n > 0 ? double(s.n_converged) / s.n : 0;
    if (std::isfinite(s.ct_mean)) c.convergence_time_mean_s = s.ct_mean, c.convergence_time_sd_s = s.ct_sd;
    // What the reader of the table (WeightsTable::fromJson) accepts; damaged records are named.
    if (!(c.h_m >= 0 && c.h_m <= 1) || !(c.c > 0 && c.c <= 0.19) || !(c.mean >= 0 && c.mean <= 100) ||
        !std::isfinite(c.sd))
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
  makeDirectories(dir + "/tables");
  std::vector<std::string> out;
  for (const auto& [rel, text] : files) {
    writeFileAtomic(dir + "/" + rel, text);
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
      const LearnStats s = learnStats(rs);
      const double frac = s.n ? double(s.n_converged) / s.n : 0;
      if (byObstacle) csv << getS(p, "obstacle_name") << ",\"" << getS(p, "obstacle") << "\",";
      else csv << num(getD(p, "h_m")) << ',';
      csv << gaitOf(p) << ',' << num(getD(p, "c")) << ',' << s.n << ',' << s.n_converged << ',' << num(frac) << ','
          << s.n_diverged << ',' << s.basis << ',' << num(s.mean) << ',' << num(s.sd) << ',' << num(s.ct_mean) << ','
          << num(s.ct_sd) << '\n';
      md << "| " << (byObstacle ? getS(p, "obstacle_name") : num(getD(p, "h_m") * 100, 3)) << " | " << gaitOf(p)
         << " | " << num(getD(p, "c")) << " | " << s.n << " | " << s.n_converged << " | " << num(s.mean, 4) << " | "
         << num(s.sd, 4) << " | "
         << (std::isfinite(s.ct_mean) ? num(s.ct_mean, 4) + " ± " + num(s.ct_sd, 3) : std::string("—")) << " |\n";
    }
    write("tables/" + e + ".csv", csv.str(), out);
    write("tables/" + e + ".md", md.str(), out);
    // Every run (one row per record), e.g. the single convergence run of Fig. 8.
    std::ostringstream runs;
    runs << "key,outcome,rho1,rho1_right,rho1_left,converged,convergence_time_s,time_s,trials,reflexes,successes,climbs,wall_s\n";
    for (const std::string& id : g.order)
      for (const json* r : g.by.at(id))
        runs << (*r)["key"].get<std::string>() << ',' << getS(*r, "outcome") << ',' << num(getD(*r, "rho1"), 9)
             << ',' << num(getD(*r, "rho1_right"), 9) << ',' << num(getD(*r, "rho1_left"), 9) << ','
             << (getB(*r, "converged") ? "true" : "false") << ',' << num(getD(*r, "convergence_time_s")) << ','
             << num(getD(*r, "time_s")) << ',' << getI(*r, "trials") << ',' << getI(*r, "reflexes") << ','
             << getI(*r, "successes") << ',' << getI(*r, "climbs") << ',' << num(getD(*r, "wall_s"), 4) << '\n';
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
        const std::string o = getS(*r, "outcome");
        ++n[o];
        if (o == "success") ts.push_back(getD(*r, "time_s"));
      }
      const double sr = double(n["success"]) / double(rs.size());
      if (std::isfinite(getD(p, "h_m")) && std::isfinite(getD(p, "c")))  // (NaN is no map key)
        rate[getS(p, "config")][getD(p, "h_m")][getD(p, "c")] = sr;
      csv << getS(p, "config") << ',' << num(getD(p, "h_m")) << ',' << gaitOf(p) << ',' << num(getD(p, "c")) << ','
          << rs.size() << ',' << n["success"] << ',' << num(sr) << ',' << n["reflex"] << ',' << n["timeout"] << ','
          << n["fell"] << ',' << n["left-lane"] << ',' << n["diverged"] << ',' << num(getD(p, "rho1")) << ','
          << num(getD(p, "omega")) << ',' << num(meanSd(ts).first) << '\n';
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
        if (getS(*r, "outcome") == "success") ++succ;
        if (getD(*r, "reflex_periods", 0) > 0) ++refl;
        for (auto [k, v] : {std::pair<const char*, std::vector<double>*>{"energy_ws", &en},
                            {"specific_resistance", &eps}, {"time_s", &t}, {"mean_power_w", &pw}})
          if (std::isfinite(getD(*r, k))) v->push_back(getD(*r, k));
      }
      const auto [em, es] = meanSd(en);
      const auto [xm, xs] = meanSd(eps);
      const auto [tm, tsd] = meanSd(t);
      csv << getS(p, "obstacle_name") << ",\"" << getS(p, "obstacle") << "\"," << gaitOf(p) << ','
          << num(getD(p, "c")) << ',' << num(getD(p, "omega")) << ',' << num(getD(p, "rho1")) << ',' << rs.size()
          << ',' << succ << ',' << refl << ',' << num(em) << ',' << num(es) << ',' << num(xm) << ',' << num(xs) << ','
          << num(tm) << ',' << num(tsd) << ',' << num(meanSd(pw).first) << '\n';
      md << "| " << getS(p, "obstacle_name") << " | " << num(getD(p, "omega")) << " | " << num(getD(p, "rho1"), 4)
         << " | " << rs.size() << " | " << succ << " | " << num(em, 5) << " ± " << num(es, 3) << " | " << num(xm, 4)
         << " ± " << num(xs, 3) << " | " << num(tm, 4) << " |\n";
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
      static const json kNoLink = json::object();
      const json& link = r->contains("link") ? (*r)["link"] : kNoLink;
      csv << (*r)["key"].get<std::string>() << ',' << getS(*r, "outcome") << ',' << num(getD(p, "h_m")) << ','
          << gaitOf(p) << ',' << num(getD(p, "c")) << ',' << num(getD(p, "rho1")) << ',' << num(getD(*r, "distance_m"))
          << ',' << num(getD(*r, "lateral_m")) << ',' << num(getD(*r, "time_s")) << ',' << getI(link, "cycles") << ','
          << getI(link, "valid") << ',' << getI(link, "skipped") << ',' << num(getD(*r, "energy_ws")) << ','
          << num(getD(*r, "mean_current_a")) << '\n';
    }
  write("tables/transfer.csv", csv.str(), out);
  return out;
}

}  // namespace amos::app
