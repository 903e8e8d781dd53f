#include "reports/Report.h"
#include "reports/Welch.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "reports/Animation.h"
#include "reports/Climb.h"
#include "reports/Gnuplot.h"
#include "common/DataDir.h"
#include "common/Plural.h"
#include "reports/Inputs.h"
#include "reports/KeyFallback.h"
#include "records/JsonFields.h"
#include "records/LearnAggregate.h"
#include "records/Stats.h"
#include "world/Gaits.h"

namespace amos::reports {
namespace fs = std::filesystem;
using nlohmann::json;

std::string defaultDescriptionPath() { return amos::dataDir() + "/amos2.json"; }

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---------------------------------------------------------------------------------------
// Statistics: mean and sample standard deviation (n - 1), SD NaN for n < 2 (records/Stats.h).
using Stat = records::Stats;
Stat stat(const std::vector<double>& v) { return records::stats(v); }
std::string pm(const Stat& s, const char* fmt) {
  if (s.n == 0 || !std::isfinite(s.mean)) return "–";
  return num(s.mean, fmt) + (std::isfinite(s.sd) ? " ± " + num(s.sd, fmt) : " (n = 1)");
}

std::string html(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string mdCell(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '|' ? std::string("\\|") : std::string(1, c);
  return o;
}

// ---------------------------------------------------------------------------------------
// No absolute path in a bundle (it is moved, shared, published): every text file written is
// passed through PathNames, which writes the inputs relative to the results given and any
// other absolute path by its file name.
class PathNames {
 public:
  PathNames() = default;
  explicit PathNames(const std::vector<std::string>& inputs) {
    auto trim = [](std::string p) {
      while (p.size() > 1 && p.back() == '/') p.pop_back();
      return p;
    };
    // Inputs all given relative (and inside the working directory) are shown as given;
    // otherwise every input relative to the closest directory holding all of them.
    bool relative = true;
    for (const std::string& i : inputs)
      if (fs::path(i).is_absolute() || i.rfind("..", 0) == 0) relative = false;
    std::vector<fs::path> abs;
    for (const std::string& i : inputs) abs.push_back(fs::absolute(trim(i)).lexically_normal());
    fs::path base;
    for (const fs::path& a : abs) {
      const fs::path parent = a.parent_path();
      if (base.empty()) {
        base = parent;
        continue;
      }
      fs::path common;
      for (auto x = base.begin(), y = parent.begin(); x != base.end() && y != parent.end() && *x == *y; ++x, ++y) common /= *x;
      base = common;
    }
    for (std::size_t k = 0; k < inputs.size(); ++k) {
      const std::string given = trim(inputs[k]);
      std::string shown = relative ? given : abs[k].lexically_relative(base).generic_string();
      if (shown.empty() || shown == ".") shown = abs[k].filename().string();
      add(abs[k].string(), shown);
      std::error_code ec;
      const fs::path canon = fs::weakly_canonical(abs[k], ec);
      if (!ec) add(canon.string(), shown);
      if (given != shown) add(given, shown);
    }
    std::sort(subs_.begin(), subs_.end(), [](const auto& a, const auto& b) { return a.first.size() > b.first.size(); });
  }
  std::string text(const std::string& in) const {
    std::string s = in;
    for (const auto& [from, to] : subs_) {
      for (std::size_t pos = 0; (pos = s.find(from, pos)) != std::string::npos;) {
        const std::size_t end = pos + from.size();
        // whole path components only: "/a/res" is not a prefix of "/a/results"
        if ((end < s.size() && !isEnd(s[end])) || (pos > 0 && !isStart(s[pos - 1]))) {
          pos = end;
          continue;
        }
        s.replace(pos, from.size(), to);
        pos += to.size();
      }
    }
    return fileNamesOnly(s);
  }

 private:
  void add(const std::string& from, const std::string& to) {
    if (!from.empty() && from != "/") subs_.push_back({from, to});
  }
  static bool pathChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == '~' || c == '+'; }
  static bool isStart(char c) { return !pathChar(c) && c != '/'; }
  static bool isEnd(char c) { return !pathChar(c); }
  // Any other absolute path ("/x/y...", at least two components, after a space, quote,
  // bracket, '=', ',', ':', ';' (an HTML entity) or at the start) becomes its last component.
  static std::string fileNamesOnly(const std::string& s) {
    std::string o;
    for (std::size_t i = 0; i < s.size();) {
      const bool boundary = i == 0 || std::string(" \t\n\"'(`=,:;[>").find(s[i - 1]) != std::string::npos;
      if (s[i] == '/' && boundary && i + 1 < s.size() && pathChar(s[i + 1])) {
        std::size_t j = i, slashes = 0, last = i;
        while (j < s.size() && (pathChar(s[j]) || s[j] == '/')) {
          if (s[j] == '/') ++slashes, last = j;
          ++j;
        }
        if (slashes >= 2 && last + 1 < j) {
          o += s.substr(last + 1, j - last - 1);
          i = j;
          continue;
        }
      }
      o += s[i++];
    }
    return o;
  }
  std::vector<std::pair<std::string, std::string>> subs_;
};

// ---------------------------------------------------------------------------------------
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::string md() const {
    std::string s = "|";
    for (const auto& h : header) s += " " + mdCell(h) + " |";
    s += "\n|";
    for (std::size_t i = 0; i < header.size(); ++i) s += i ? "---:|" : "---|";
    s += "\n";
    for (const auto& r : rows) {
      s += "|";
      for (const auto& c : r) s += " " + mdCell(c) + " |";
      s += "\n";
    }
    return s;
  }
  std::string htmlTable() const {
    std::string s = "<table>\n<tr>";
    for (const auto& h : header) s += "<th>" + html(h) + "</th>";
    s += "</tr>\n";
    for (const auto& r : rows) {
      s += "<tr>";
      for (const auto& c : r) s += "<td>" + html(c) + "</td>";
      s += "</tr>\n";
    }
    return s + "</table>\n";
  }
};

struct Figure {
  std::string id, title, caption;
};

struct Section {
  std::string id, title, sentence;
  std::string notice;  // non-empty: skipped, with this reason
  std::vector<Figure> figures;
  std::vector<Table> tables;
  std::vector<std::string> table_notes;
  std::vector<std::pair<std::string, std::string>> files;  // (label, relative path)
  std::vector<std::string> remarks;                        // extra sentences (e.g. notices inside a made section)
  std::vector<std::pair<std::string, std::string>> animations;  // (title, relative path of a GIF)
};

class Bundle {
 public:
  Bundle(fs::path root, std::string gnuplot, const std::atomic<bool>* stop, PathNames names)
      : root_(std::move(root)), gnuplot_(std::move(gnuplot)), stop_(stop), names_(std::move(names)) {
    fs::create_directories(root_ / "figures");
    fs::create_directories(root_ / "tables");
    write("figures/style.gp", styleScript());
  }
  void write(const std::string& rel, const std::string& text) {
    checkStop();
    const fs::path p = root_ / rel;
    fs::create_directories(p.parent_path());
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out << names_.text(text);
    out.close();
    if (!out) throw std::runtime_error(p.string() + ": cannot write: " + std::strerror(errno));
  }
  void checkStop() const {
    if (stop_ && stop_->load()) throw Interrupted("interrupted; the unfinished bundle " + root_.string() + " was removed");
  }
  // Writes figures/ID.gp and its data, runs gnuplot, fixes the PDF.
  Figure figure(const std::string& id, const std::string& title, const std::string& caption,
                const std::vector<std::pair<std::string, std::string>>& data, int w, int h, const std::string& body) {
    std::string names;
    for (const auto& [name, text] : data) {
      write("figures/" + name, text);
      names += (names.empty() ? "" : ", ") + name;
    }
    write("figures/" + id + ".gp", figureScript(id, title, names, w, h, body));
    runGnuplot(gnuplot_, (root_ / "figures").string(), id + ".gp");
    for (const char* ext : {".svg", ".png", ".pdf"})
      if (!fs::exists(root_ / "figures" / (id + ext)))
        throw std::runtime_error("gnuplot did not write figures/" + id + ext);
    stripPdfDates((root_ / "figures" / (id + ".pdf")).string());
    data_[id] = names;
    return {id, title, caption};
  }
  const fs::path& root() const { return root_; }
  std::string dataOf(const std::string& id) const {
    const auto it = data_.find(id);
    return it == data_.end() ? "" : it->second;
  }

 private:
  fs::path root_;
  std::string gnuplot_;
  const std::atomic<bool>* stop_;
  PathNames names_;
  std::map<std::string, std::string> data_;
};

// ---------------------------------------------------------------------------------------
// Selections of records.
std::vector<const Record*> recordsOf(const Inputs& in, const std::string& experiment, const std::string& kind) {
  std::vector<const Record*> out;
  for (const ResultsDir& r : in.results)
    for (const Record& R : r.records)
      if (R.experiment == experiment && R.kind == kind) out.push_back(&R);
  return out;
}

// The records a one-experiment section is made from; with none, the section is kept with a
// notice saying so and the empty list tells the caller to stop.
std::vector<const Record*> sectionRecords(Section& s, std::vector<Section>& out, const Inputs& in,
                                          const std::string& experiment, const std::string& kind) {
  std::vector<const Record*> recs = recordsOf(in, experiment, kind);
  if (recs.empty()) {
    s.notice = "no records of experiment \"" + experiment + "\" among the inputs";
    out.push_back(s);
  }
  return recs;
}

// Energy conditions: "none" (no obstacle) or (obstacle, ω), in the order of the obstacle
// name, then ω 0.1, 1, 10, ..., none last. The obstacle's name is shown only when the
// records hold more than one obstacle (a sweep, e.g. of the carpet's run).
struct Condition {
  double omega = kNaN;   // NaN: no obstacle
  std::string obstacle;  // the experiment's obstacle name ("" for none)
  static inline bool named = false;  // set per report: several obstacles among the records
  std::string prefix() const { return named && !obstacle.empty() ? obstacle + ", " : ""; }
  std::string label() const { return std::isnan(omega) ? "no obstacle" : prefix() + "ω = " + num(omega); }
  std::string tex() const { return std::isnan(omega) ? "no obstacle" : prefix() + "$\\omega = " + num(omega) + "$"; }
  bool operator<(const Condition& o) const {
    if (std::isnan(omega) != std::isnan(o.omega)) return !std::isnan(omega);
    if (std::isnan(omega)) return false;
    if (obstacle != o.obstacle) return obstacle < o.obstacle;
    return omega < o.omega;
  }
};
Condition conditionOf(const Record& R) {
  const std::string obstacle = R.paramText("obstacle"), config = R.paramText("config");
  const double h = R.param("h_m");
  if (obstacle == "none" || config == "none" || config == "no-obstacle" || config == "flat" || h == 0) return {kNaN, ""};
  const double w = R.param("omega");
  std::string name = R.paramText("obstacle_name");
  if (name.empty()) {  // records without a name: the spec, with no commas (it goes into CSV cells)
    name = obstacle;
    std::replace(name.begin(), name.end(), ',', ';');
  }
  return {std::isnan(w) ? 1.0 : w, name};
}
// Sets Condition::named for these records.
void nameConditionsIfSeveral(const std::vector<const Record*>& recs) {
  std::set<std::string> names;
  for (const Record* R : recs) {
    const Condition c = conditionOf(*R);
    if (!std::isnan(c.omega)) names.insert(c.obstacle);
  }
  Condition::named = names.size() > 1;
}

std::string heightCm(double h_m) { return num(h_m * 100, "%.3g"); }

std::string shortObstacle(const std::string& spec) { return world::shortObstacleLabel(spec); }

std::string gaitTics(const std::vector<std::string>& gaits, const std::string& axis) {
  std::string s = "set " + axis + " (";
  for (std::size_t i = 0; i < gaits.size(); ++i) s += (i ? ", " : "") + std::string("\"") + gpString(gaits[i]) + "\" " + std::to_string(i);
  return s + ")\n";
}

// gnuplot plot clauses, one curve per gait: the rows whose column `pick` is the gait's index,
// x and y from columns `x` and `y`, error bars from column `sd` (0 where it is NaN: one run).
std::string gaitClauses(const std::string& csv, int pick, int x, int y, int sd, const std::string& style,
                        const std::vector<std::string>& gaits) {
  std::ostringstream g;
  for (std::size_t ig = 0; ig < gaits.size(); ++ig)
    g << (ig ? ", \\\n     " : "") << "\"" << csv << "\" using ($" << pick << "==" << ig << " ? $" << x << " : NaN):" << y
      << ":" << gpZeroIfNaN(sd) << " with " << style << " lt " << (ig % 6) + 1 << " title \""
      << gpString(gaits[ig]) << "\"";
  return g.str();
}

std::vector<std::string> orderedGaits(const std::set<std::string>& present) {
  std::vector<std::string> out;
  for (const std::string& g : gaitNames())
    if (present.count(g)) out.push_back(g);
  for (const std::string& g : present)
    if (gaitIndex(g) < 0) out.push_back(g);
  return out;
}

// How many runs stand behind each point, bar or cell, from the data: "n = 5 trials per cell",
// "n = 1–5 trials per cell" when they differ.
std::string nText(const std::vector<int>& ns, const std::string& unit, const std::string& per) {
  if (ns.empty()) return "n = 0 " + unit + "s";
  const int lo = *std::min_element(ns.begin(), ns.end()), hi = *std::max_element(ns.begin(), ns.end());
  return "n = " + (lo == hi ? amos::plural(lo, unit) : std::to_string(lo) + "–" + std::to_string(hi) + " " + unit + "s") +
         " per " + per;
}

// Whether the results of an experiment come from `amos run --quick` (the experiment file's
// small version, not the study's protocol): the manifest's recorded command says so.
bool quickRun(const Inputs& in, const std::string& experiment) {
  for (const ResultsDir& r : in.results) {
    bool holds = false;
    for (const Record& R : r.records) holds = holds || R.experiment == experiment;
    if (!holds || !r.manifest.is_object()) continue;
    if (r.manifest.contains("quick") && r.manifest["quick"] == true) return true;
    if (r.manifest.contains("command") && r.manifest["command"].is_array())
      for (const json& a : r.manifest["command"])
        if (a == "--quick") return true;
  }
  return false;
}

// The sentence each experiment's section opens its remarks with: quick or not, and n.
std::string runsRemark(const Inputs& in, const std::string& experiment, const std::string& n) {
  return quickRun(in, experiment) ? "Quick run (amos run " + experiment + " --quick, not the study's protocol): " + n + "."
                                  : "Runs: " + n + ".";
}

// ---------------------------------------------------------------------------------------
// Table 1 and Fig. 14 (experiment "energy").
void energySections(const Inputs& in, Bundle& b, std::vector<Section>& out) {
  Section t1{"table1", "Table 1: energy of a 1 m trial", "", "", {}, {}, {}, {}, {}, {}};
  Section f14{"fig14", "Fig. 14: specific resistance per ω", "", "", {}, {}, {}, {}, {}, {}};
  const auto recs = recordsOf(in, "energy", "trial");
  nameConditionsIfSeveral(recs);
  std::map<Condition, std::vector<const Record*>> by;
  int noEnergy = 0;
  for (const Record* R : recs) {
    if (std::isnan(energyWsOf(R->j))) {
      ++noEnergy;
      continue;
    }
    by[conditionOf(*R)].push_back(R);
  }
  if (by.empty()) {
    t1.notice = f14.notice = recs.empty() ? "no records of experiment \"energy\" (amos run energy) among the inputs"
                                          : "the energy records carry no energy_ws";
    out.push_back(t1);
    out.push_back(f14);
    return;
  }
  Table md{{"Condition", "n", "successes", "P_t [W·s]", "ε"}, {}};
  std::vector<std::vector<std::string>> csv, fcsv;
  std::string tex =
      "% Table 1 (amos report): energy P_t = integral of U I dt of the 1 m trial, mean +- SD over repetitions.\n"
      "\\begin{tabular}{lrrrr}\n\\hline\nCondition & $n$ & successes & $P_t$ [W\\,s] & $\\varepsilon$ \\\\\n\\hline\n";
  double ref = kNaN, refSd = kNaN;
  int fx = 0;
  std::string tics;
  std::vector<std::pair<Condition, std::array<std::vector<double>, 2>>> samples;  // P_t, epsilon per omega
  for (const auto& [cond, rs] : by) {
    std::vector<double> e, eps;
    int ok = 0;
    for (const Record* R : rs) {
      e.push_back(energyWsOf(R->j));
      const double x = specificResistanceOf(R->j);
      if (std::isfinite(x)) eps.push_back(x);
      ok += R->outcome == "success";
    }
    const Stat se = stat(e), sx = stat(eps);
    md.rows.push_back({cond.label(), std::to_string(se.n), std::to_string(ok), pm(se, "%.1f"), pm(sx, "%.2f")});
    csv.push_back({std::isnan(cond.omega) ? "none" : num(cond.omega), std::to_string(se.n), std::to_string(ok), num(se.mean),
                   num(se.sd), std::to_string(sx.n), num(sx.mean), num(sx.sd), std::isnan(cond.omega) ? "none" : cond.obstacle});
    auto texpm = [](const Stat& s, const char* f) {
      return s.n == 0 ? std::string("--") : num(s.mean, f) + (std::isfinite(s.sd) ? " $\\pm$ " + num(s.sd, f) : "");
    };
    tex += cond.tex() + " & " + std::to_string(se.n) + " & " + std::to_string(ok) + " & " + texpm(se, "%.1f") + " & " +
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
  const std::string csvT = csvText({"omega", "n", "successes", "energy_mean_ws", "energy_sd_ws", "n_epsilon", "epsilon_mean",
                                    "epsilon_sd", "obstacle"},
                                   csv);
  b.write("tables/table1.csv", csvT);
  b.write("tables/table1.md", md.md());
  b.write("tables/table1.tex", tex);
  t1.sentence = "Energy P_t = ∫U·I dt [W·s] of the trial and specific resistance ε = P_t / (m·g·distance), mean ± SD "
                "(sample SD, n − 1) over the repetitions of each ω (the factor on ρ1) and of walking with no obstacle; "
                "the paper's real-robot reference is ε = 23.6 with no obstacle (wave gait).";
  t1.tables.push_back(md);
  t1.files = {{"CSV", "tables/table1.csv"}, {"Markdown", "tables/table1.md"}, {"LaTeX", "tables/table1.tex"}};
  if (samples.size() >= 2) {  // Welch's t-test between every pair of omegas
    Table mt{{"ω pair", "n", "ΔP_t [W·s]", "p (P_t)", "Δε", "p (ε)"}, {}};
    std::vector<std::vector<std::string>> tcsv;
    std::string ttex =
        "% Table 1, tests (amos report): Welch's t-test between omegas, two-sided p; Delta = first minus second.\n"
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
    b.write("tables/table1_tests.csv",
            csvText({"obstacle", "omega_a", "omega_b", "n_a", "n_b", "energy_diff_ws", "energy_t", "energy_df", "energy_p",
                     "epsilon_diff", "epsilon_t", "epsilon_df", "epsilon_p"},
                    tcsv));
    b.write("tables/table1_tests.md", mt.md());
    b.write("tables/table1_tests.tex", ttex);
    t1.tables.push_back(mt);
    t1.files.push_back({"tests CSV", "tables/table1_tests.csv"});
    t1.files.push_back({"tests Markdown", "tables/table1_tests.md"});
    t1.files.push_back({"tests LaTeX", "tables/table1_tests.tex"});
    t1.remarks.push_back("Second table: Welch's t-test (unequal variances) between each pair of ω, two-sided p-values; "
                         "Δ is the first ω's mean minus the second's; n/a where a side has fewer than two trials. Every trial "
                         "counts, also those that did not reach the goal (the successes column of the first table).");
  }
  {
    std::vector<int> ns;
    for (const auto& r : csv) ns.push_back(std::stoi(r[1]));
    t1.remarks.insert(t1.remarks.begin(), runsRemark(in, "energy", nText(ns, "trial", "condition")));
  }
  if (noEnergy)
    t1.remarks.push_back(amos::plural(noEnergy, "energy record") + " without energy_ws " + (noEnergy == 1 ? "was" : "were") +
                         " left out.");
  out.push_back(t1);

  if (fcsv.empty()) {
    f14.notice = "the energy records hold no obstacle trials (only no-obstacle walking)";
    out.push_back(f14);
    return;
  }
  std::vector<int> nBars;
  for (const auto& r : fcsv) nBars.push_back(std::stoi(r[2]));
  const std::string n14 = nText(nBars, "trial", "bar");
  std::ostringstream s;
  // One column wide; the key below the plot (it covered a bar inside), the y range up to the
  // highest error bar with room for the n labels above the bars.
  double top = std::isfinite(ref) ? ref : 23.6;
  top = std::max(top, 23.6);
  for (const auto& r : fcsv) top = std::max(top, std::atof(r[3].c_str()) + (r[4] == "NaN" ? 0.0 : std::atof(r[4].c_str())));
  s << "set title \"Specific resistance per ω\\n{/*0.85 " << gpString(n14) << "}\"\n"
    << "set ylabel \"specific resistance ε (P_t / m g d)\"\nset xlabel \"ω (factor on the learned ρ_1)\"\n"
    << "set xtics (" << tics << ")" << (Condition::named ? " rotate by -45 noenhanced" : "") << "\nset xrange [-0.6:"
    << fx - 0.4 << "]\nset yrange [0:" << num(top * 1.15, "%.4g") << "]\nset boxwidth 0.55\n"
    << "set key outside below center vertical Left reverse width -1\nset rmargin " << (Condition::named ? 12 : 3) << "\n"
    << "PAPER = 23.6  # the real robot's no-obstacle epsilon (the paper)\n";
  if (std::isfinite(ref)) s << "REF = " << num(ref) << "  # no-obstacle ε (table1.csv, omega = none)\n";
  // Each bar's n above it when the bars differ or are few; else the title's n says it.
  const bool sameN = std::adjacent_find(nBars.begin(), nBars.end(), std::not_equal_to<int>()) == nBars.end();
  s << "plot \"fig14.csv\" using 2:4:" << gpZeroIfNaN(5) << " with boxerrorbars lt 1 fs solid 0.7 title \"obstacle, mean ± SD\", \\\n";
  if (!sameN || fx <= 6)
    s << "     \"\" using 2:($4 + " << gpZeroIfNaN(5) << "):(sprintf(\"n = %d\", $3)) with labels offset 0,0.7 font \",13\" notitle, \\\n";
  s << "     PAPER with lines lt 8 dt 3 lw 2 title \"real robot, no obstacle: 23.6\"";
  if (std::isfinite(ref))
    s << ", \\\n     REF with lines lt 7 dt 2 lw 2 title sprintf(\"model, no obstacle: %.3g"
      << (std::isfinite(refSd) ? " ± " + num(refSd, "%.2g") : std::string("")) << "\", REF)";
  s << "\n";
  f14.figures.push_back(b.figure("fig14", "Fig. 14: specific resistance per omega", "",
                                 {{"fig14.csv", csvText({"omega", "x", "n", "epsilon_mean", "epsilon_sd", "obstacle"}, fcsv)}},
                                 fx > 6 ? kDoubleColumnPx : kSingleColumnPx, Condition::named ? 820 : 720, s.str()));
  f14.sentence = "Specific resistance ε per ω, mean with SD bars over the repetitions (" + n14 +
                 std::string((!sameN || fx <= 6) ? ", written above each bar" : "") + "); the dashed line is the model walking 1 m with no obstacle" +
                 std::string(std::isfinite(ref) ? "" : " (absent from these results)") +
                 ", the dotted line the real robot's 23.6 (the paper).";
  f14.remarks.push_back(runsRemark(in, "energy", n14));
  out.push_back(f14);
}

// Sensitivity of experiment 6 to the carpet's drape: P_t, epsilon and time per omega
// against the run L of the carpet obstacles (data/experiments/energy_carpet_sweep.json).
void energySweepSection(const Inputs& in, Bundle& b, std::vector<Section>& out) {
  Section s{"energy-sweep", "Experiment 6 over the carpet's drape", "", "", {}, {}, {}, {}, {}, {}};
  // (omega, run) -> P_t, epsilon, time of each trial
  std::map<std::pair<double, double>, std::array<std::vector<double>, 3>> by;
  std::set<double> runs;
  for (const Record* R : recordsOf(in, "energy", "trial")) {
    const std::string spec = R->paramText("obstacle");
    if (spec.rfind("carpet:", 0) != 0) continue;
    double run = 0.06;  // the kind's default
    const auto at = spec.find("run=");
    if (at != std::string::npos) run = std::atof(spec.c_str() + at + 4);
    const double w = std::isnan(R->param("omega")) ? 1.0 : R->param("omega");
    auto& v = by[{w, run}];
    const double vals[3] = {energyWsOf(R->j), specificResistanceOf(R->j),
                            records::numberOr(R->j, "time_s")};
    for (int k = 0; k < 3; ++k)
      if (std::isfinite(vals[k])) v[k].push_back(vals[k]);
    runs.insert(run);
  }
  if (runs.size() < 2) return;  // not a sweep: no section (the plain experiment has Table 1 and Fig. 14)
  std::vector<std::vector<std::string>> csv;
  std::set<double> omegas;
  Table t{{"ω", "run L [cm]", "n", "P_t [W·s]", "ε", "time [s]"}, {}};
  for (const auto& [key, v] : by) {
    const Stat e = stat(v[0]), x = stat(v[1]), tm = stat(v[2]);
    omegas.insert(key.first);
    csv.push_back({num(key.first), num(key.second * 100), std::to_string(e.n), num(e.mean), num(e.sd), num(x.mean),
                   num(x.sd), num(tm.mean), num(tm.sd)});
    t.rows.push_back({num(key.first), num(key.second * 100, "%.3g"), std::to_string(e.n), pm(e, "%.1f"), pm(x, "%.2f"),
                      pm(tm, "%.1f")});
  }
  const std::string data = csvText({"omega", "run_cm", "n", "energy_mean_ws", "energy_sd_ws", "epsilon_mean",
                                    "epsilon_sd", "time_mean_s", "time_sd_s"},
                                   csv);
  std::vector<int> nPoints;
  for (const auto& r : csv) nPoints.push_back(std::stoi(r[2]));
  const std::string nSweep = nText(nPoints, "trial", "point");
  std::ostringstream g;
  g << "set multiplot layout 1,3 title \"Experiment 6 against the carpet's run L (11 cm obstacle; " << nSweep << ")\"\n"
    << "set xlabel \"carpet run L [cm]\"\nset xtics 10\nset logscale y\nset key top right\n";
  // Log scale: weak leaning on a short drape costs an order of magnitude more.
  const char* panels[3][3] = {{"P_t [W s]", "4", "5"}, {"specific resistance ε", "6", "7"}, {"time to 1 m [s]", "8", "9"}};
  for (int k = 0; k < 3; ++k) {
    const auto& p = panels[k];
    if (k > 0) g << "unset key\n";  // one key, in the first panel
    g << "set ylabel \"" << p[0] << "\"\nplot ";
    int i = 0;
    for (double w : omegas) {
      g << (i ? ", \\\n     " : "") << "\"energy_sweep.csv\" using ($1==" << num(w) << " ? $2 : 1/0):" << p[1] << ":"
        << p[2] << " with yerrorlines lt " << (i + 1) << " pt 7 title \"ω = " << num(w) << "\"";
      ++i;
    }
    g << "\n";
  }
  g << "unset multiplot\n";
  s.figures.push_back(b.figure("energy_sweep", "Experiment 6 against the carpet's run L", "",
                               {{"energy_sweep.csv", data}}, kDoubleColumnPx, 520, g.str()));
  b.write("tables/energy_sweep.csv", data);
  s.tables.push_back(t);
  s.files = {{"CSV", "tables/energy_sweep.csv"}};
  s.sentence = "Energy P_t, specific resistance ε and time of the 1 m trial per ω (the factor on ρ1) against the horizontal "
               "run L of the carpet's drape in front of the 11 cm box (L = 0: a carpet-covered step), mean ± SD over the "
               "repetitions; the paper gives no L (docs/model.md, docs/energetics.md).";
  s.remarks.push_back(runsRemark(in, "energy", nSweep));
  out.push_back(s);
}

// Energy breakdown per joint group and per leg (energy records, else single trials).
void breakdownSection(const Inputs& in, Bundle& b, std::vector<Section>& out) {
  Section s{"energy-breakdown", "Energy per joint group and per leg", "", "", {}, {}, {}, {}, {}, {}};
  struct Cond {
    std::string label;
    std::vector<const json*> js;
  };
  std::vector<Cond> conds;
  std::string source;
  {
    std::map<Condition, std::vector<const json*>> by;
    nameConditionsIfSeveral(recordsOf(in, "energy", "trial"));
    for (const Record* R : recordsOf(in, "energy", "trial"))
      if (energyByGroupOf(R->j) && energyByLegOf(R->j)) by[conditionOf(*R)].push_back(&R->j);
    for (const auto& [c, js] : by) conds.push_back({c.label(), js});
    source = "the energy experiment's trials, mean over repetitions";
  }
  if (conds.empty()) {
    for (const TrialOutput& t : in.trials)
      if (energyByGroupOf(t.summary) && energyByLegOf(t.summary)) conds.push_back({t.label, {&t.summary}});
    source = "single trials";
  }
  if (conds.empty()) {
    s.notice = "no energy breakdown (energy_by_group_ws / energy_by_leg_ws) in any energy record or trial summary";
    out.push_back(s);
    return;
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
    for (int panel = 0; panel < 2; ++panel) {
      const auto& parts = panel == 0 ? groups : legs;
      for (std::size_t p = 0; p < parts.size(); ++p) {
        std::vector<double> v;
        for (const json* j : conds[c].js) {
          const json* o = panel == 0 ? energyByGroupOf(*j) : energyByLegOf(*j);
          if (o->contains(parts[p]) && (*o)[parts[p]].is_number()) v.push_back((*o)[parts[p]].get<double>());
        }
        const Stat st = stat(v);
        const double x = static_cast<double>(p) + (static_cast<double>(c) - (nc - 1) / 2) * w;
        rows.push_back({panel == 0 ? "group" : "leg", parts[p], std::to_string(p), conds[c].label, std::to_string(c), num(x),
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
    << "set ylabel \"energy [W·s]\"\nset yrange [0:*]\nset boxwidth " << num(w * 0.92) << "\nset key top right\n"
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
  out.push_back(s);
}

// Fig. 12 A-C (experiment "heatmap").
void heatmapSection(const Inputs& in, Bundle& b, std::vector<Section>& out) {
  Section s{"fig12", "Fig. 12 A–C: success rate over obstacle height × gait", "", "", {}, {}, {}, {}, {}, {}};
  const auto recs = sectionRecords(s, out, in, "heatmap", "trial");
  if (recs.empty()) return;
  struct Cell {
    int n = 0, ok = 0;
  };
  std::map<std::string, std::map<std::pair<double, std::string>, Cell>> by;
  std::set<double> heights;
  std::set<std::string> gaitSet;
  for (const Record* R : recs) {
    const double h = R->param("h_m");
    const std::string g = gaitOf(*R);
    if (std::isnan(h) || g.empty()) throw InputError(R->where() + ": heatmap record without params.h_m and params.gait/c");
    std::string cfg = R->paramText("config");
    if (cfg.empty()) cfg = "learned";
    const double hr = std::round(h * 1e5) / 1e5;
    Cell& c = by[cfg][{hr, g}];
    ++c.n;
    c.ok += R->outcome == "success";
    heights.insert(hr);
    gaitSet.insert(g);
  }
  const std::vector<std::string> gaits = orderedGaits(gaitSet);
  const std::vector<double> hs(heights.begin(), heights.end());
  std::vector<std::string> configs;
  for (const char* c : {"learned", "learned-x5", "off"})
    if (by.count(c)) configs.push_back(c);
  for (const auto& [c, _] : by)
    if (std::find(configs.begin(), configs.end(), c) == configs.end()) configs.push_back(c);
  auto configTitle = [](const std::string& c) {
    if (c == "learned") return std::string("BJC with the learned weights ρ_1^*");
    if (c == "learned-x5") return std::string("BJC with 5 × the learned weights");
    if (c == "off") return std::string("BJC off");
    return "configuration " + c;
  };
  std::vector<std::vector<std::string>> rows;
  Table tab{{"Configuration", "h [cm]"}, {}};
  for (const auto& g : gaits) tab.header.push_back(g);
  for (std::size_t p = 0; p < configs.size(); ++p) {
    for (std::size_t ih = 0; ih < hs.size(); ++ih) {
      std::vector<std::string> trow = {configs[p], heightCm(hs[ih])};
      for (std::size_t ig = 0; ig < gaits.size(); ++ig) {
        const auto it = by[configs[p]].find({hs[ih], gaits[ig]});
        if (it == by[configs[p]].end()) {
          trow.push_back("–");
          continue;
        }
        const Cell& c = it->second;
        const double rate = static_cast<double>(c.ok) / c.n;
        rows.push_back({configs[p], std::to_string(p), heightCm(hs[ih]), std::to_string(ih), gaits[ig], std::to_string(ig),
                        std::to_string(c.n), std::to_string(c.ok), num(rate, "%.4f")});
        trow.push_back(num(rate, "%.2f") + " (" + std::to_string(c.ok) + "/" + std::to_string(c.n) + ")");
      }
      tab.rows.push_back(trow);
    }
  }
  const int np = static_cast<int>(configs.size());
  const int H = 90 + np * (150 + 48 * static_cast<int>(gaits.size()));
  const int W = kDoubleColumnPx;
  // n of each cell: in the panel titles; when the cells differ, also in every cell.
  std::vector<int> nCells;
  for (const auto& r : rows) nCells.push_back(std::stoi(r[6]));
  const bool sameN = std::adjacent_find(nCells.begin(), nCells.end(), std::not_equal_to<int>()) == nCells.end();
  const std::string nHeat = nText(nCells, "trial", "cell");
  const std::string cellLabel = sameN ? "sprintf(\"%.2f\", $9)" : "sprintf(\"%.2f\\n{/*0.8 n=%d}\", $9, $7)";
  std::ostringstream g;
  // The colour bar stands once, right of the panels, with its label beside it (inside the
  // canvas: the label of a user-placed colour box falls off the right edge otherwise).
  g << "set cbrange [0:1]\nset cblabel \"success rate\" offset -0.5,0\nset cbtics 0.2\n"
    << "set colorbox user origin screen 0.85, screen 0.10 size screen 0.022, screen 0.74\n"
    << "set lmargin at screen 0.19\nset rmargin at screen 0.82\nunset key\nunset grid\nset border 15\nset tics scale 0\n"
    << "set xlabel \"obstacle height h [cm]\"\nset ylabel \"gait\"\n" << gaitTics(gaits, "ytics") << "set xtics (";
  for (std::size_t i = 0; i < hs.size(); ++i) g << (i ? ", " : "") << "\"" << heightCm(hs[i]) << "\" " << i;
  g << ")\nset xrange [-0.5:" << hs.size() - 0.5 << "]\nset yrange [-0.5:" << gaits.size() - 0.5 << "]\n"
    << "set multiplot layout " << np << ",1 title \"Success rate (goal reached without the reflex in time; " << nHeat
    << ")\" font \",16\"\n";
  for (int p = 0; p < np; ++p) {
    const char letter = static_cast<char>('A' + p);
    g << "set title \"" << letter << ": " << gpString(configTitle(configs[p])) << "\"\n"
      << "plot \"fig12.csv\" using ($2==" << p << " ? $4 : NaN):6:(0.5):(0.5):9 with boxxyerror fs solid 1.0 noborder fc palette";
    // A label clause only where it has cells: gnuplot 5.4 crashes on `with labels` without a
    // single valid point in a one-line file.
    bool dark = false, light = false;
    for (const auto& r : rows)
      if (r[1] == std::to_string(p)) (std::atof(r[8].c_str()) < 0.55 ? dark : light) = true;
    if (dark)
      g << ", \\\n     \"\" using ($2==" << p << " && $9<0.55 ? $4 : NaN):6:(" << cellLabel
        << ") with labels tc rgb \"white\" font \",13\"";
    if (light)
      g << ", \\\n     \"\" using ($2==" << p << " && $9>=0.55 ? $4 : NaN):6:(" << cellLabel
        << ") with labels tc rgb \"black\" font \",13\"";
    g << "\n";
  }
  g << "unset multiplot\n";
  s.figures.push_back(b.figure("fig12", "Fig. 12 A-C: success-rate heatmaps", "",
                               {{"fig12.csv", csvText({"config", "panel", "h_cm", "h_index", "gait", "gait_index", "n",
                                                       "successes", "success_rate"},
                                                      rows)}},
                               W, H, g.str()));
  s.sentence = "Success rate per obstacle height and gait (one panel per configuration, one colour scale): a trial "
               "succeeds when the robot gets over the obstacle without the reflex and reaches the goal in time; cells "
               "without trials are blank.";
  s.remarks.push_back(runsRemark(in, "heatmap", nHeat));
  s.tables.push_back(tab);
  out.push_back(s);
}

// Fig. 9 and Fig. 10 (experiment "weights": learn records, else weights.json).
void weightsSections(const Inputs& in, Bundle& b, std::vector<Section>& out) {
  Section f9{"fig9", "Fig. 9: learned weight ρ1* against obstacle height", "", "", {}, {}, {}, {}, {}, {}};
  Section f10{"fig10", "Fig. 10: convergence time", "", "", {}, {}, {}, {}, {}, {}};
  struct Pair {
    std::vector<records::LearnRecord> runs;
    int n = 0, conv = 0, nMean = 0, nTime = 0;  // runs, converged runs, runs the mean is over, runs with a time
    double mean = kNaN, sd = kNaN, frac = kNaN, tmean = kNaN, tsd = kNaN;
    bool fromTable = false;
  };
  std::map<std::pair<std::string, double>, Pair> pairs;  // (gait, h_m)
  std::set<std::string> gaitSet;
  std::string source;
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
        Pair& p = pairs[{g, std::round(c["h_m"].get<double>() * 1e5) / 1e5}];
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
  if (pairs.empty()) {
    f9.notice = f10.notice = "no records of experiment \"weights\" and no weights.json among the inputs";
    out.push_back(f9);
    out.push_back(f10);
    return;
  }
  const std::vector<std::string> gaits = orderedGaits(gaitSet);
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
  out.push_back(f9);

  // Fig. 10: the paper's heights, else every height.
  std::set<double> sel;
  for (const auto& [k, p] : pairs)
    for (double hc : {2.0, 5.0, 8.0, 11.0, 14.0})
      if (std::abs(k.second * 100 - hc) < 0.05) sel.insert(k.second);
  if (sel.empty()) {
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
      const Pair& p = it->second;
      any = any || std::isfinite(p.tmean);
      rows10.push_back({heightCm(hs[ih]), std::to_string(ih), gaits[ig], std::to_string(ig),
                        num(static_cast<double>(ih) + (static_cast<double>(ig) - (ng - 1) / 2) * w),
                        std::to_string(p.nTime), num(p.tmean), num(p.tsd)});
    }
  if (!any) {
    f10.notice = "no converged learning run among the weights results (no convergence time to show)";
    out.push_back(f10);
    return;
  }
  std::vector<int> nBars;
  for (const auto& r : rows10)
    if (r[6] != "NaN") nBars.push_back(std::stoi(r[5]));
  const std::string n10 = nText(nBars, "converged run", "bar");
  std::ostringstream h;
  h << "set title \"Time until ρ_1 stopped changing (mean ± SD; " << gpString(n10) << ")\"\n"
    << "set xlabel \"obstacle height h [cm]\"\nset ylabel \"convergence time [s]\"\nset yrange [0:*]\n"
    << "set key outside top center horizontal maxrows 2\n"  // below, it ran into the x label
    << "set boxwidth " << num(w * 0.92) << "\nset xtics (";
  for (std::size_t i = 0; i < hs.size(); ++i) h << (i ? ", " : "") << "\"" << heightCm(hs[i]) << "\" " << i;
  h << ")\nset xrange [-0.6:" << hs.size() - 0.4 << "]\nplot ";
  h << gaitClauses("fig10.csv", 4, 5, 7, 8, "boxerrorbars", gaits);
  h << "\n";
  f10.figures.push_back(b.figure("fig10", "Fig. 10: convergence time", "",
                                 {{"fig10.csv", csvText({"h_cm", "h_index", "gait", "gait_index", "x", "n_converged",
                                                         "time_mean_s", "time_sd_s"},
                                                        rows10)}},
                                 kDoubleColumnPx, 650, h.str()));
  f10.remarks.insert(f10.remarks.begin(), runsRemark(in, "weights", n10));
  f10.sentence = "Simulated time until ρ1 last changed (the run then waits for the convergence window), mean ± SD over "
                 "the converged runs, for the selected heights per gait.";
  out.push_back(f10);
}

// Fig. 11 (experiment "complex").
void complexSection(const Inputs& in, Bundle& b, std::vector<Section>& out) {
  Section s{"fig11", "Fig. 11: ρ1* per complex obstacle", "", "", {}, {}, {}, {}, {}, {}};
  const auto recs = sectionRecords(s, out, in, "complex", "learn");
  if (recs.empty()) return;
  std::vector<std::string> order;
  std::map<std::string, std::vector<records::LearnRecord>> runs;
  std::map<std::string, std::string> names;  // params.obstacle_name (amos run), else from the spec
  for (const Record* R : recs) {
    const std::string o = R->paramText("obstacle");
    if (o.empty()) throw InputError(R->where() + ": complex record without params.obstacle");
    if (!runs.count(o)) order.push_back(o);
    if (!R->paramText("obstacle_name").empty()) names[o] = R->paramText("obstacle_name");
    runs[o].push_back(records::LearnRecord::fromJson(R->j));
  }
  // The run's tables' aggregation (records/LearnAggregate.h): over the converged runs.
  std::map<std::string, records::LearnCell> cell;
  for (const auto& [o, rs] : runs) cell[o] = records::aggregateLearning(rs);
  std::vector<std::vector<std::string>> rows;
  Table tab{{"#", "obstacle", "spec", "runs", "converged", "ρ1* (mean ± SD)"}, {}};
  std::string tics;
  auto label = [&](const std::string& o) { return names.count(o) ? names[o] + " (" + shortObstacle(o) + ")" : shortObstacle(o); };
  for (std::size_t i = 0; i < order.size(); ++i) {
    const records::LearnCell& c = cell[order[i]];
    const Stat& st = c.rho1;
    std::string specField = order[i];  // commas would split the CSV field
    std::replace(specField.begin(), specField.end(), ',', ';');
    rows.push_back({std::to_string(i), label(order[i]), specField, std::to_string(c.n), std::to_string(c.n_converged),
                    num(st.mean), num(st.sd)});
    tab.rows.push_back({std::to_string(i + 1), label(order[i]), order[i], std::to_string(c.n), std::to_string(c.n_converged),
                        pm(st, "%.4f")});
    std::string lab = std::to_string(i + 1) + ": " + shortObstacle(order[i]);
    const auto sp = lab.find(' ', lab.find(' ') + 1);  // "1: box" / "8 cm" on two lines
    if (sp != std::string::npos) lab = gpString(lab.substr(0, sp)) + "\\n" + gpString(lab.substr(sp + 1));
    tics += (i ? ", " : "") + std::string("\"") + lab + "\" " + std::to_string(i);
  }
  std::vector<int> nBars;
  for (const auto& o : order) nBars.push_back(cell[o].n);
  const std::string n11 = nText(nBars, "run", "bar");
  double top = 0;
  for (const auto& r : rows) top = std::max(top, std::atof(r[5].c_str()) + (r[6] == "NaN" ? 0.0 : std::atof(r[6].c_str())));
  std::ostringstream g;
  g << "set title \"Learned weight on complex obstacles (mean ± SD; " << gpString(n11) << ")\"\n"
    << "set ylabel \"ρ_1^*\"\nunset xlabel\nset yrange [0:" << num(top > 0 ? top * 1.18 : 1.0, "%.4g")
    << "]\nset boxwidth 0.6\nunset key\nset bmargin 4  # the two-line obstacle names\n"
    << "set xtics (" << tics << ") noenhanced\nset xrange [-0.6:" << order.size() - 0.4 << "]\n"
    << "plot \"fig11.csv\" using 1:6:" << gpZeroIfNaN(7) << " with boxerrorbars lt 3, \\\n"
    << "     \"\" using 1:($6 + " << gpZeroIfNaN(7) << "):(sprintf(\"n = %d\", $4)) with labels offset 0,0.7 font \",13\"\n";
  // Obstacle specs hold commas: fig11.csv writes them with ';' instead.
  s.figures.push_back(b.figure("fig11", "Fig. 11: rho1* per complex obstacle", "",
                               {{"fig11.csv", csvText({"index", "obstacle", "spec", "n", "converged", "rho1_mean", "rho1_sd"},
                                                      rows)}},
                               kDoubleColumnPx, 620, g.str()));
  s.sentence = "The learned weight ρ1* on each complex obstacle (the specs are in the table), mean ± SD over its converged "
               "runs, over all its runs that did not diverge where none converged (" + n11 + ", written above each bar).";
  s.remarks.push_back(runsRemark(in, "complex", n11));
  s.tables.push_back(tab);
  out.push_back(s);
}

// Fig. 8: one learning run's time series.
void learningSection(const Inputs& in, Bundle& b, std::vector<Section>& out) {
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
    out.push_back(s);
    return;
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
  out.push_back(s);
}

// The same trial as an animation (side and top view, time and phase; docs/reports.md): at
// 10 fps, sped up so that it plays in at most 30 s.
void climbAnimation(const TrialOutput& trial, const CsvTable& ts, const RobotGeometry& g, const ObstacleProfile& prof,
                    const ReportOptions& o, Bundle& b, Section& s) {
  AnimationOptions ao;
  ao.width = 640, ao.height = 480;
  const double span = ts.rows.back()[0] - ts.rows.front()[0];
  ao.speed = std::max(1.0, std::ceil(span / 30));
  const Animation a = makeAnimation(trial, ts, g, prof, ao, AnimationFormat::kGif, "climb_animation.gif");
  b.write("figures/climb_animation.gp", a.script);
  runGnuplot(o.gnuplot, (b.root() / "figures").string(), "climb_animation.gp");
  if (!fs::is_regular_file(b.root() / "figures" / "climb_animation.gif"))
    throw std::runtime_error("gnuplot did not write figures/climb_animation.gif");
  s.animations.push_back({"The trial as an animation", "figures/climb_animation.gif"});
  s.files.push_back({"animation (GIF)", "figures/climb_animation.gif"});
  s.files.push_back({"its gnuplot script", "figures/climb_animation.gp"});
  s.remarks.push_back("The animation (figures/climb_animation.gif, " + amos::plural(a.frames, "frame") + " at 10 fps, " +
                      num(ao.speed) + "x the simulated time) shows the same trial from the side and from above, with the "
                      "simulated time and the phase of the climb (approach, lean, climb, over) in each frame; "
                      "amos render makes it in other sizes, spans and speeds, or as MP4.");
  for (const std::string& n : a.notices) s.remarks.push_back("Note (animation): " + n + ".");
}

// The climbing picture.
void climbSection(const Inputs& in, const ReportOptions& o, Bundle& b, std::vector<Section>& out) {
  Section s{"climb", "The robot climbing (side view)", "", "", {}, {}, {}, {}, {}, {}};
  auto obstacleOf = [](const TrialOutput& t) {
    return t.summary.is_object() && t.summary.contains("obstacle") && t.summary["obstacle"].is_string()
               ? t.summary["obstacle"].get<std::string>() : std::string();
  };
  auto hasSeries = [](const TrialOutput& t) { return fs::exists(fs::path(t.dir) / "timeseries.csv"); };
  const TrialOutput* pick = nullptr;
  for (int pass = 0; pass < 3 && !pick; ++pass)
    for (const TrialOutput& t : in.trials) {
      if (pick || !hasSeries(t)) continue;
      const std::string ob = obstacleOf(t);
      const bool obstacle = !ob.empty() && ob != "none";
      const bool success = t.summary.is_object() && t.summary.contains("outcome") && t.summary["outcome"] == "success";
      if ((pass == 0 && obstacle && success) || (pass == 1 && obstacle) || pass == 2) pick = &t;
    }
  if (!pick) {
    s.notice = "no trial time series (amos trial --out, or a kept timeseries.csv) among the inputs";
    out.push_back(s);
    return;
  }
  std::string desc = o.description;
  if (desc.empty() && pick->summary.is_object() && pick->summary.contains("description") && pick->summary["description"].is_string() &&
      fs::exists(pick->summary["description"].get<std::string>()))
    desc = pick->summary["description"].get<std::string>();
  if (desc.empty()) desc = defaultDescriptionPath();
  const RobotGeometry g = readGeometry(desc);
  ObstacleProfile prof;
  try {
    prof = obstacleProfile(obstacleOf(*pick).empty() ? "none" : obstacleOf(*pick), g.trunk_length / 2);
  } catch (const std::invalid_argument& e) {
    throw InputError(pick->dir + "/summary.json: \"obstacle\": " + e.what());
  }
  if (!prof.known) s.remarks.push_back("Obstacle kind '" + prof.kind + "' has no side profile here; the robot is drawn alone.");
  const CsvTable ts = readCsv(pick->dir + "/timeseries.csv");
  if (!ts.skipped_partial.empty()) s.remarks.push_back(ts.skipped_partial);
  ClimbPicture pic = makeClimbPicture(*pick, ts, g, prof);
  for (const auto& n : pic.notices) s.remarks.push_back("Note: " + n + ".");
  s.figures.push_back(b.figure("climb", "The robot climbing, side view", "", {{"climb.csv", pic.csv}}, pic.width, pic.height,
                               pic.script_body));
  s.sentence = pic.caption + ": each leg segment drawn from its body's origin along its axis (lengths from the robot description " +
               fs::path(desc).filename().string() + "), the trunk's two segments as outlines, over the obstacle's side profile at the lane centre — the "
               "approach, the leaning, the front legs on top and the flexion over the edge.";
  // The animation is an extra: if it cannot be made (a gnuplot without the gif terminal, a
  // series too short), the section keeps its picture and says why.
  try {
    climbAnimation(*pick, ts, g, prof, o, b, s);
  } catch (const std::exception& e) {
    s.remarks.push_back(std::string("No animation: ") + e.what() + ".");
  }
  out.push_back(s);
}

// Measured vs predicted current (amos validate --out).
void validationSection(const Inputs& in, Bundle& b, std::vector<Section>& out) {
  Section s{"validation", "Real robot: measured vs predicted current", "", "", {}, {}, {}, {}, {}, {}};
  if (in.validations.empty()) {
    s.notice = "no validation (amos validate --out) among the inputs";
    out.push_back(s);
    return;
  }
  const ValidationOutput& v = in.validations.front();
  const CsvTable t = readCsv(v.dir + "/validation.csv", {"phase"});
  if (!t.skipped_partial.empty()) s.remarks.push_back(t.skipped_partial);
  t.index("t_s"), t.index("measured_a"), t.index("predicted_a");
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    rows.push_back({num(t.at(i, "t_s"), "%.6g"), num(t.at(i, "measured_a"), "%.6g"), num(t.at(i, "predicted_a"), "%.6g")});
  const json& j = v.summary;
  auto m = [&](const char* k) { return firstNumber(j, {{"overall", k}}); };
  Table tab{{"phase", "records", "measured mean [A]", "predicted mean [A]", "bias [A]", "RMSE [A]", "correlation",
             "energy difference"},
            {}};
  auto metricRow = [&](const std::string& name, const json& e) {
    auto f = [&](const char* k, const char* fmt) { return e.contains(k) && e[k].is_number() ? num(e[k].get<double>(), fmt) : "–"; };
    tab.rows.push_back({name, f("n", "%.0f"), f("measured_mean_a", "%.3f"), f("predicted_mean_a", "%.3f"), f("bias_a", "%.3f"),
                        f("rmse_a", "%.3f"), f("correlation", "%.3f"),
                        e.contains("energy_diff_pct") && e["energy_diff_pct"].is_number()
                            ? num(e["energy_diff_pct"].get<double>(), "%.1f") + " %"
                            : "–"});
  };
  if (j.contains("overall") && j["overall"].is_object()) metricRow("all", j["overall"]);
  if (j.contains("phases") && j["phases"].is_array())
    for (const json& p : j["phases"])
      if (p.is_object()) metricRow(p.contains("phase") && p["phase"].is_string() ? p["phase"].get<std::string>() : "?", p);
  std::ostringstream g;
  std::string errs;
  for (const auto& [k, label, unit] : std::vector<std::tuple<const char*, const char*, const char*>>{
           {"rmse_a", "RMSE", " A"}, {"bias_a", "bias", " A"}, {"correlation", "r", ""}, {"energy_diff_pct", "energy", " %"}})
    if (std::isfinite(m(k))) errs += (errs.empty() ? ": " : ", ") + std::string(label) + " " + num(m(k), "%.3g") + unit;
  const std::string nVal = "n = " + amos::plural(rows.size(), "sample") + " of one log";
  g << "set title \"Supply current, measured (ZAP 25) and predicted (model)" << gpString(errs) << "\\n" << gpString(nVal)
    << "\" noenhanced\n"
    << "set xlabel \"time [s]\"\nset ylabel \"current [A]\"\nset key outside top center horizontal\n"
    << "plot \"validation.csv\" using 1:2 with lines lt 1 lw 1.5 title \"measured\", \"\" using 1:3 with lines lt 2 lw 1.5 title \"predicted\"\n";
  s.figures.push_back(b.figure("validation", "Measured vs predicted current", "",
                               {{"validation.csv", csvText({"t_s", "measured_a", "predicted_a"}, rows)}}, kDoubleColumnPx, 560, g.str()));
  s.remarks.push_back("Runs: " + nVal + ".");
  s.sentence = "The robot log " +
               (j.contains("log") && j["log"].is_string() ? fs::path(j["log"].get<std::string>()).filename().string() : v.dir) +
               ": the supply current the robot measured against the model's prediction for the same commands (method " +
               (j.contains("method") && j["method"].is_string() ? j["method"].get<std::string>() : "?") +
               "), with the error figures overall and per gait phase.";
  s.tables.push_back(tab);
  out.push_back(s);
}

// Fig. 6B: the CPG's frequency against c (amos cpg), at the 10 Hz and 27 Hz loops, the six
// gaits marked and tabulated.
void cpgSection(const Inputs& in, Bundle& b, std::vector<Section>& out) {
  Section s{"fig6b", "Fig. 6B: CPG frequency against c", "", "", {}, {}, {}, {}, {}, {}};
  if (in.cpgs.empty()) {
    s.notice = "no CPG rhythm (amos cpg --out) among the inputs";
    out.push_back(s);
    return;
  }
  const CpgOutput& g = in.cpgs.front();
  const std::string file = g.dir + "/cpg_rhythm.json";
  std::vector<std::vector<std::string>> rows;
  std::map<std::string, std::vector<std::string>> at;  // num(c) -> its CSV row
  for (std::size_t i = 0; i < g.doc["rows"].size(); ++i) {
    const json& r = g.doc["rows"][i];
    auto bad = [&](const std::string& what) { return InputError(file + ": rows[" + std::to_string(i) + "]: " + what); };
    if (!r.is_object()) throw bad("expected an object");
    for (const char* k : {"c", "period_steps", "period_sd_steps"})
      if (!r.contains(k) || !r[k].is_number()) throw bad(std::string("\"") + k + "\" must be a number");
    if (!r.contains("frequency_hz") || !r["frequency_hz"].is_array() || r["frequency_hz"].size() != 2 ||
        !r["frequency_hz"][0].is_number() || !r["frequency_hz"][1].is_number())
      throw bad("\"frequency_hz\" must be two numbers (at 10 and 27 Hz)");
    rows.push_back({num(r["c"].get<double>()), num(r["frequency_hz"][0].get<double>(), "%.6g"),
                    num(r["frequency_hz"][1].get<double>(), "%.6g"), num(r["period_steps"].get<double>(), "%.6g")});
    at[num(r["c"].get<double>())] = rows.back();
  }
  Table tab{{"gait", "c", "period [control steps]", "f at 10 Hz [Hz]", "f at 27 Hz [Hz]"}, {}};
  std::vector<std::vector<std::string>> marks;
  for (const world::Gait& gait : world::gaits()) {
    const auto it = at.find(num(gait.c));
    if (it == at.end()) continue;
    const auto& r = it->second;
    tab.rows.push_back({gait.name, r[0], num(std::stod(r[3]), "%.2f"), num(std::stod(r[1]), "%.3f"), num(std::stod(r[2]), "%.3f")});
    marks.push_back({r[0], r[1], r[2], gait.name});
  }
  const json& cy = g.doc.contains("cycles") ? g.doc["cycles"] : json();
  if (!cy.is_number_integer() || cy.get<long>() < 2) throw InputError(file + ": \"cycles\" must be a whole number >= 2");
  if (g.doc.contains("control_rates_hz") && g.doc["control_rates_hz"] != json({10.0, 27.0}))
    throw InputError(file + ": \"control_rates_hz\" must be [10, 27] (the loops amos cpg measures at)");
  const long cycles = cy.get<long>();
  const std::string nText = "n = " + amos::plural(rows.size(), "value") + " of c, each the mean of " +
                            amos::plural(static_cast<std::size_t>(cycles), "period") + " (deterministic, no noise)";
  std::ostringstream p;
  p << "set title \"CPG frequency against c, from the controller alone\\n" << gpString(nText) << "\" noenhanced\n"
    << "set xlabel \"c\"\nset ylabel \"CPG frequency [Hz]\"\nset xrange [0:0.2]\nset yrange [0:*]\n"
    << "set key top left\n"
    << "plot \"fig6b.csv\" using 1:3 with lines lt 2 lw 2 title \"27 Hz loop (real robot)\", \\\n"
    << "     \"\" using 1:2 with lines lt 1 lw 2 title \"10 Hz loop (original simulation)\""
    << (marks.empty() ? "" : ", \\\n     \"fig6b_gaits.csv\" using 1:3 with points pt 7 ps 1.2 lt 2 notitle, \\\n"
                             "     \"\" using 1:2 with points pt 7 ps 1.2 lt 1 notitle, \\\n"
                             "     \"\" using 1:3:4 with labels left offset 0.6,-0.4 font \",12\" notitle")
    << "\n";
  std::vector<std::pair<std::string, std::string>> data = {
      {"fig6b.csv", csvText({"c", "frequency_loop10_hz", "frequency_loop27_hz", "period_steps"}, rows)}};
  if (!marks.empty()) data.push_back({"fig6b_gaits.csv", csvText({"c", "frequency_loop10_hz", "frequency_loop27_hz", "gait"}, marks)});
  s.figures.push_back(b.figure("fig6b", "Fig. 6B: CPG frequency against c", "", data, kDoubleColumnPx, 620, p.str()));
  s.sentence = "The SO(2) oscillator's frequency against its parameter c, measured on the controller alone (amos cpg, "
               "from " + g.dir + "): the same c gives a 2.7× faster rhythm on the real robot's 27 Hz loop than in the "
               "original 10 Hz simulation.";
  s.remarks.push_back("Runs: " + nText + ".");
  s.tables.push_back(tab);
  out.push_back(s);
}

// ---------------------------------------------------------------------------------------
// Provenance: the manifests of the results the bundle was made from.
struct Provenance {
  std::string md, html;
  json j = json::array();
};
Provenance provenance(const Inputs& in) {
  Provenance p;
  Table tab{{"input", "experiment", "version", "commit", "shard", "started", "finished", "machine", "records"}, {}};
  auto str = [](const json& m, const char* k) {
    if (!m.is_object() || !m.contains(k) || m[k].is_null()) return std::string("–");
    return m[k].is_string() ? m[k].get<std::string>() : m[k].dump();
  };
  std::string details_md, details_html;
  for (const ResultsDir& r : in.results) {
    auto either = [&](const char* a, const char* b) { return str(r.manifest, a) != "–" ? str(r.manifest, a) : str(r.manifest, b); };
    tab.rows.push_back({r.path, str(r.manifest, "experiment"), either("amos_version", "version"), either("git_commit", "commit"),
                        str(r.manifest, "shard"), str(r.manifest, "started"), str(r.manifest, "finished"),
                        r.manifest.is_object() && r.manifest.contains("machine") && r.manifest["machine"].is_object() &&
                                r.manifest["machine"].contains("hostname")
                            ? str(r.manifest["machine"], "hostname") + " (" + str(r.manifest["machine"], "cores") + " cores)"
                            : str(r.manifest, "machine"),
                        std::to_string(r.records.size())});
    const std::string text = r.manifest.is_null() ? "(no manifest.json)" : r.manifest.dump(2);
    details_md += "\n`" + r.path + "/manifest.json` (configuration and seeds):\n\n```json\n" + text + "\n```\n";
    details_html += "<details><summary>" + html(r.path) + "/manifest.json (configuration, seeds)</summary><pre>" + html(text) +
                    "</pre></details>\n";
    p.j.push_back({{"input", r.path}, {"type", "results"}, {"manifest", r.manifest}});
  }
  auto single = [&](const std::string& dir, const std::string& type, const json& sm) {
    tab.rows.push_back({dir, type, str(sm, "version"), "–", "–", "–", "–", "–", "–"});
    json small = json::object();
    if (sm.is_object())
      for (const char* k : {"version", "obstacle", "seed", "c", "mu", "bjc", "rho1", "omega", "outcome", "converged", "log",
                            "method", "controller"})
        if (sm.contains(k)) small[k] = sm[k];
    const std::string text = small.dump(2);
    details_md += "\n`" + dir + "` (" + type + "):\n\n```json\n" + text + "\n```\n";
    details_html += "<details><summary>" + html(dir) + " (" + html(type) + ")</summary><pre>" + html(text) + "</pre></details>\n";
    p.j.push_back({{"input", dir}, {"type", type}, {"summary", small}});
  };
  for (const TrialOutput& t : in.trials)
    if (t.label == t.dir) single(t.dir, "trial", t.summary);
  for (const LearnOutput& l : in.learns)
    if (l.label == l.dir) single(l.dir, "learn", l.summary);
  for (const ValidationOutput& v : in.validations) single(v.dir, "validate", v.summary);
  p.md = tab.md() + details_md;
  p.html = tab.htmlTable() + details_html;
  return p;
}

std::string figureLinks(const Figure& f, const std::string& data, bool md) {
  std::vector<std::pair<std::string, std::string>> l = {
      {"SVG", "figures/" + f.id + ".svg"}, {"PDF", "figures/" + f.id + ".pdf"}, {"PNG", "figures/" + f.id + ".png"},
      {"gnuplot script", "figures/" + f.id + ".gp"}};
  std::stringstream ss(data);
  std::string item;
  while (std::getline(ss, item, ',')) {
    while (!item.empty() && item.front() == ' ') item.erase(0, 1);
    l.push_back({item, "figures/" + item});
  }
  std::string s;
  for (const auto& [label, path] : l)
    s += (s.empty() ? "" : md ? " · " : " · ") +
         (md ? "[" + label + "](" + path + ")" : "<a href=\"" + html(path) + "\">" + html(label) + "</a>");
  return s;
}

void writePages(Bundle& b, const ReportOptions& o, const Inputs& in, const std::vector<Section>& secs,
                const std::vector<std::string>& notices) {
  const Provenance prov = provenance(in);
  std::ostringstream md, h;
  md << "# AMOS II study report\n\n"
     << "Made by " << o.generator << " with `amos report` from:\n\n";
  for (const auto& r : in.recognised) md << "- " << r << "\n";
  md << "\nEvery figure is in `figures/` as SVG, PNG and PDF next to the gnuplot script and the CSV data it plots; "
        "to restyle one, edit its script (or `figures/style.gp` for all) and run e.g. `cd figures && gnuplot fig12.gp`. "
        "Tables are in `tables/`. Files are described in docs/reports.md of amos.\n";
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>AMOS II study report</title>\n<style>\n"
    << "body{font-family:'DejaVu Sans',Helvetica,Arial,sans-serif;max-width:1150px;margin:2em auto;padding:0 1em;color:#222;line-height:1.45}\n"
    << "h1{font-size:1.7em}h2{font-size:1.3em;border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:2em}\n"
    << "img{max-width:100%;height:auto;border:1px solid #eee}figure{margin:1em 0}figcaption{font-size:.95em;color:#333}\n"
    << "table{border-collapse:collapse;margin:.8em 0;font-size:.9em}td,th{border:1px solid #ccc;padding:.25em .55em;text-align:right}\n"
    << "td:first-child,th:first-child{text-align:left}th{background:#f3f3f3}.notice{background:#fff4d6;border-left:4px solid #e69f00;padding:.4em .8em}\n"
    << "pre{background:#f7f7f7;padding:.6em;overflow-x:auto;font-size:.85em}nav a{margin-right:.8em}.files{font-size:.9em}\n"
    << "</style>\n</head>\n<body>\n<h1>AMOS II study report</h1>\n<p>Made by " << html(o.generator)
    << " with <code>amos report</code> from:</p>\n<ul>\n";
  for (const auto& r : in.recognised) h << "<li>" << html(r) << "</li>\n";
  h << "</ul>\n<p>Every figure is in <code>figures/</code> as SVG, PNG and PDF next to the gnuplot script and the CSV data it "
       "plots; to restyle one, edit its script (or <code>figures/style.gp</code> for all) and run e.g. "
       "<code>cd figures &amp;&amp; gnuplot fig12.gp</code>. Tables are in <code>tables/</code>.</p>\n<nav>";
  for (const Section& s : secs) h << "<a href=\"#" << s.id << "\">" << html(s.title.substr(0, s.title.find(':'))) << "</a>";
  h << "<a href=\"#provenance\">Provenance</a></nav>\n";
  if (!notices.empty()) {
    md << "\n## Notices\n\n";
    h << "<h2 id=\"notices\">Notices</h2>\n<ul>\n";
    for (const auto& n : notices) {
      md << "- " << n << "\n";
      h << "<li class=\"notice\">" << html(n) << "</li>\n";
    }
    h << "</ul>\n";
  }
  for (const Section& s : secs) {
    md << "\n## " << s.title << "\n\n";
    h << "<h2 id=\"" << s.id << "\">" << html(s.title) << "</h2>\n";
    if (!s.notice.empty()) {
      md << "> **Skipped:** " << s.notice << ".\n";
      h << "<p class=\"notice\"><strong>Skipped:</strong> " << html(s.notice) << ".</p>\n";
      continue;
    }
    md << s.sentence << "\n";
    h << "<p>" << html(s.sentence) << "</p>\n";
    for (const auto& r : s.remarks) {
      md << "\n" << r << "\n";
      h << "<p>" << html(r) << "</p>\n";
    }
    for (const Figure& f : s.figures) {
      md << "\n![" << f.title << "](figures/" << f.id << ".png)\n\n" << figureLinks(f, b.dataOf(f.id), true) << "\n";
      h << "<figure><a href=\"figures/" << f.id << ".svg\"><img src=\"figures/" << f.id << ".png\" alt=\"" << html(f.title)
        << "\"></a>\n<figcaption class=\"files\">" << figureLinks(f, b.dataOf(f.id), false) << "</figcaption></figure>\n";
    }
    for (const auto& [title, path] : s.animations) {
      md << "\n![" << title << "](" << path << ")\n";
      h << "<figure><img src=\"" << html(path) << "\" alt=\"" << html(title) << "\"></figure>\n";
    }
    for (const Table& t : s.tables) {
      md << "\n" << t.md();
      h << t.htmlTable();
    }
    if (!s.files.empty()) {
      std::string a, c;
      for (const auto& [label, path] : s.files) {
        a += (a.empty() ? "" : " · ") + ("[" + label + "](" + path + ")");
        c += (c.empty() ? "" : " · ") + ("<a href=\"" + html(path) + "\">" + html(label) + "</a>");
      }
      md << "\nFiles: " << a << "\n";
      h << "<p class=\"files\">Files: " << c << "</p>\n";
    }
  }
  md << "\n## Provenance\n\nThe manifests of the results this bundle was made from (version, commit, configuration, seeds, "
        "dates):\n\n"
     << prov.md;
  h << "<h2 id=\"provenance\">Provenance</h2>\n<p>The manifests of the results this bundle was made from (version, commit, "
       "configuration, seeds, dates):</p>\n"
    << prov.html << "</body>\n</html>\n";
  b.write("README.md", md.str());
  b.write("index.html", h.str());

  json m = {{"format", "amos-report-1"}, {"generator", o.generator}, {"inputs", in.recognised}, {"sources", prov.j}};
  json sj = json::array();
  for (const Section& s : secs) {
    json e = {{"id", s.id}, {"title", s.title}, {"made", s.notice.empty()}};
    if (!s.notice.empty()) e["notice"] = s.notice;
    json figs = json::array();
    for (const Figure& f : s.figures) figs.push_back(f.id);
    e["figures"] = figs;
    sj.push_back(e);
  }
  m["sections"] = sj;
  m["notices"] = notices;
  b.write("manifest.json", m.dump(2) + "\n");
}

bool isBundle(const fs::path& p) {
  std::error_code ec;
  if (!fs::is_directory(p, ec)) return false;
  if (fs::is_empty(p, ec)) return true;
  try {
    const json m = readJsonFile((p / "manifest.json").string());
    return m.is_object() && m.contains("format") && m["format"] == "amos-report-1";
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

ReportResult makeReport(const ReportOptions& o, std::ostream& log) {
  if (o.out.empty()) throw std::runtime_error("no bundle directory (--out)");
  fs::path out = fs::path(o.out);
  while (out.has_relative_path() && out.filename().empty()) out = out.parent_path();  // "dir/" -> "dir"
  std::error_code ec;
  if (fs::exists(out, ec) && !isBundle(out))
    throw std::runtime_error(out.string() + " exists and is not an amos report bundle; refusing to replace it");
  for (const std::string& i : o.inputs)  // the bundle would replace its own input
    if (fs::exists(out, ec) && fs::equivalent(fs::path(i), out, ec))
      throw std::runtime_error("--out " + out.string() + " is also an input (" + i +
                               "): the new bundle would replace it; write the bundle elsewhere");
  const Inputs in = readInputs(o.inputs);  // before anything is written

  const fs::path parent = out.has_parent_path() ? out.parent_path() : fs::path(".");
  fs::create_directories(parent);
  std::string tmpl = (parent / (out.filename().string() + ".tmp-XXXXXX")).string();
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  if (!mkdtemp(buf.data())) throw std::runtime_error(tmpl + ": cannot create: " + std::strerror(errno));
  const fs::path tmp(buf.data());
  ReportResult res;
  try {
    Bundle b(tmp, o.gnuplot, o.stop, PathNames(o.inputs));
    std::vector<Section> secs;
    energySections(in, b, secs);
    energySweepSection(in, b, secs);
    breakdownSection(in, b, secs);
    heatmapSection(in, b, secs);
    weightsSections(in, b, secs);
    learningSection(in, b, secs);
    complexSection(in, b, secs);
    climbSection(in, o, b, secs);
    validationSection(in, b, secs);
    cpgSection(in, b, secs);
    // Page order: as the paper's experiments, energy last.
    const std::vector<std::string> order = {"fig6b", "fig8", "fig9", "fig10", "fig11", "fig12", "climb", "table1", "fig14",
                                            "energy-sweep", "energy-breakdown", "validation"};
    std::vector<Section> sorted;
    for (const auto& id : order)
      for (const Section& s : secs)
        if (s.id == id) sorted.push_back(s);
    res.notices = in.notes;  // inputs read once, runs counted once
    for (const ResultsDir& r : in.results)
      for (const auto& n : r.partial_notices) res.notices.push_back(n);
    for (const Section& s : sorted) {
      if (!s.notice.empty()) res.notices.push_back(s.title + ": skipped, " + s.notice);
      else res.made.push_back(s.id);
    }
    for (const auto& n : res.notices) log << "amos report: notice: " << n << "\n";
    writePages(b, o, in, sorted, res.notices);
    for (auto it = fs::recursive_directory_iterator(tmp); it != fs::recursive_directory_iterator(); ++it)
      if (it->is_regular_file()) res.files.push_back(fs::relative(it->path(), tmp).generic_string());
    std::sort(res.files.begin(), res.files.end());
    fs::permissions(tmp, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec | fs::perms::others_read |
                             fs::perms::others_exec);
    b.checkStop();
    // Into place: an old bundle moves aside first, then goes.
    fs::path old;
    if (fs::exists(out, ec)) {
      std::string ot = (parent / (out.filename().string() + ".old-XXXXXX")).string();
      std::vector<char> ob(ot.begin(), ot.end());
      ob.push_back('\0');
      if (!mkdtemp(ob.data())) throw std::runtime_error(ot + ": cannot create: " + std::strerror(errno));
      old = fs::path(ob.data()) / "bundle";
      fs::rename(out, old);
    }
    fs::rename(tmp, out);
    if (!old.empty()) fs::remove_all(old.parent_path(), ec);
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
  return res;
}

}  // namespace amos::reports
