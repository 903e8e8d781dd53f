// amos report on results made here: a documented toy process writes results directories in
// the format of docs/results.md (every number drawn from a seeded generator, never typed in),
// tiny real `amos trial` / `amos learn` runs give the single-run outputs, and the expected
// tables are recomputed independently from the generated values.
//
// Toy process (seed fixed per test): experiment energy: omega in {0.1, 1, 10} x 3 repetitions
// plus 3 without obstacle; energy_ws = 300 + 60 log10(omega) + U(-15, 15) (no obstacle: 200 +
// U(-5, 5)), specific_resistance = energy_ws / 56.9, energy_by_group_ws = fixed shares (TC 0.3,
// CTr 0.4, FTi 0.25, BJ 0.05) and by leg (0.95/6 each, BJ 0.05). Experiment heatmap: h in {2, 8,
// 14} cm x {wave, fast-tripod} x {learned, learned-x5, off} x 4 repetitions, success with
// probability max(0, 1 - h (6 + gait index) (2 when off)). Experiment weights: h in {2, 5, 8} cm
// x {wave, tetrapod} x 3 runs, rho1 = 5 h (1 + 0.3 gait index) + U(-0.02, 0.02), converged with
// probability 1 - 6 h gait index, convergence time 400 + 3000 h + U(-50, 50) s. Experiment
// complex: three obstacles x 4 runs, rho1 = 0.3 + U(-0.05, 0.05). Energy trials' phases (a
// second generator, seed + 1): approach, front_legs_on, trunk_over, hind_legs_up, walking_on
// with shares 0.45, 0.2, 0.15, 0.12 + U(-0.02, 0.02) each and the rest, 10 s per share, pairs
// front 0.3 / middle 0.45 / hind 0.2 and the BJ 0.05 (groups as the trial's); no obstacle: one
// phase, walking, the whole trial. Validation: 200 samples of a
// measured current 1 + 0.5 sin(t) + U(-0.1, 0.1) and its prediction 1 + 0.5 sin(t - 0.1).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>
#include <tuple>

#include "reports/Inputs.h"
#include "reports/Report.h"
#include "reports/Welch.h"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace amos::reports;

namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    std::string t = (fs::temp_directory_path() / "amos-report-test-XXXXXX").string();
    path = mkdtemp(t.data());
  }
  ~TempDir() {
    if (!std::getenv("AMOS_REPORT_TEST_KEEP")) fs::remove_all(path);
  }
};

void writeText(const fs::path& p, const std::string& s) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << s;
}
std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Expected {
  std::map<std::string, std::vector<double>> energy;  // "0.1", "1", "10", "none"
  std::map<std::string, std::pair<int, int>> heat;    // "config/h_cm/gait" -> (n, successes)
  std::map<std::string, std::vector<double>> rho;     // "gait/h_cm" -> rho1 of converged runs
  std::map<std::string, std::map<std::string, std::vector<double>>> phase;  // omega -> phase -> energy_ws
};

// A phase of a toy record (the header comment's shares).
json toyPhase(const std::string& name, double t0, double share, double total) {
  const double e = share * total;
  return {{"name", name}, {"t_start_s", t0}, {"t_end_s", t0 + 10 * share}, {"duration_s", 10 * share}, {"control_periods", 1},
          {"mean_power_w", e / (10 * share)}, {"energy_ws", e},
          {"energy_by_pair_ws", {{"front", 0.3 * e}, {"middle", 0.45 * e}, {"hind", 0.2 * e}}},
          {"energy_by_group_ws", {{"TC", 0.3 * e}, {"CTr", 0.4 * e}, {"FTi", 0.25 * e}, {"BJ", 0.05 * e}}}};
}

double meanOf(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}
double sdOf(const std::vector<double>& v) {
  const double m = meanOf(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

// The toy process of the header comment; `experiments` selects which ones are written.
// `oldKeys`: the spellings records had before the naming convention (energy_by_group,
// energy_by_leg without the unit suffix), which readers still accept. `manifestExtra` is
// merged into every manifest (e.g. the recorded command of a --quick run).
Expected makeToyResults(const fs::path& dir, const std::set<std::string>& experiments, unsigned seed = 7,
                        bool oldKeys = false, const json& manifestExtra = json::object(), bool phases = true) {
  Expected e;
  std::mt19937 rng(seed), rngPhases(seed + 1);
  auto U = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  std::ostringstream rec;
  auto put = [&](const json& j) { rec << j.dump() << "\n"; };
  if (experiments.count("energy")) {
    for (double om : {0.1, 1.0, 10.0})
      for (int rep = 0; rep < 3; ++rep) {
        const double en = 300 + 60 * std::log10(om) + U(-15, 15);
        std::ostringstream k;
        k << om;
        e.energy[k.str()].push_back(en);
        const json groups = {{"TC", 0.3 * en}, {"CTr", 0.4 * en}, {"FTi", 0.25 * en}, {"BJ", 0.05 * en}};
        json legs = {{"BJ", 0.05 * en}};
        for (const char* l : {"R0", "R1", "R2", "L0", "L1", "L2"}) legs[l] = 0.95 * en / 6;
        json r = {{"key", "obstacle=ramp11/c=0.03/omega=" + k.str() + "/rep=" + std::to_string(rep)},
                  {"experiment", "energy"},
                  {"kind", "trial"},
                  {"params", {{"obstacle", "ramp:h=0.11,length=0.3,d=0.285"}, {"omega", om}, {"config", "omega"}, {"h_m", 0.11}, {"rep", rep}}},
                  {"outcome", "success"},
                  {"energy_ws", en},
                  {"specific_resistance", en / 56.9},
                  {oldKeys ? "energy_by_group" : "energy_by_group_ws", groups},
                  {oldKeys ? "energy_by_leg" : "energy_by_leg_ws", legs}};
        json ps = json::array();
        double t0 = 0, rest = 1;
        const std::vector<std::pair<const char*, double>> shares = {
            {"approach", 0.45}, {"front_legs_on", 0.2}, {"trunk_over", 0.15}, {"hind_legs_up", 0.12}, {"walking_on", 0}};
        for (const auto& [name, base] : shares) {
          const double share = base > 0 ? base + std::uniform_real_distribution<double>(-0.02, 0.02)(rngPhases) : rest;
          ps.push_back(toyPhase(name, t0, share, en));
          e.phase[k.str()][name].push_back(share * en);
          t0 += 10 * share, rest -= share;
        }
        if (phases) r["phases"] = ps;
        put(r);
      }
    for (int rep = 0; rep < 3; ++rep) {
      const double en = 200 + U(-5, 5);
      e.energy["none"].push_back(en);
      json r = {{"key", "obstacle=none/c=0.03/omega=1/rep=" + std::to_string(rep)},
                {"experiment", "energy"},
                {"kind", "trial"},
                {"params", {{"obstacle", "none"}, {"omega", 1.0}, {"config", "omega"}, {"h_m", 0.0}, {"rep", rep}}},
                {"outcome", "success"},
                {"energy_ws", en},
                {"specific_resistance", en / 56.9}};
      e.phase["none"]["walking"].push_back(en);
      if (phases) r["phases"] = json::array({toyPhase("walking", 0, 1, en)});
      put(r);
    }
  }
  if (experiments.count("heatmap")) {
    const char* gaits[] = {"wave", "fast-tripod"};
    const int gi[] = {0, 5};
    for (const char* cfg : {"learned", "learned-x5", "off"})
      for (double h : {0.02, 0.08, 0.14})
        for (int g = 0; g < 2; ++g)
          for (int rep = 0; rep < 4; ++rep) {
            const double p = std::max(0.0, 1 - h * (6 + gi[g]) * (std::string(cfg) == "off" ? 2 : 1));
            const bool ok = U(0, 1) < p;
            std::ostringstream k;
            k << cfg << "/" << h * 100 << "/" << gaits[g];
            auto& c = e.heat[k.str()];
            ++c.first;
            c.second += ok;
            put({{"key", k.str() + "/rep=" + std::to_string(rep)},
                 {"experiment", "heatmap"},
                 {"kind", "trial"},
                 {"params", {{"h_m", h}, {"c", 0.03 * (gi[g] + 1)}, {"gait", gaits[g]}, {"config", cfg}, {"rep", rep}}},
                 {"outcome", ok ? "success" : "reflex"}});
          }
  }
  if (experiments.count("weights")) {
    for (double h : {0.02, 0.05, 0.08})
      for (int g = 0; g < 2; ++g)
        for (int rep = 0; rep < 3; ++rep) {
          const double rho = 5 * h * (1 + 0.3 * g) + U(-0.02, 0.02);
          const bool conv = U(0, 1) < 1 - 6 * h * g;
          std::ostringstream k;
          k << (g ? "tetrapod" : "wave") << "/" << h * 100;
          if (conv) e.rho[k.str()].push_back(rho);
          put({{"key", k.str() + "/rep=" + std::to_string(rep)},
               {"experiment", "weights"},
               {"kind", "learn"},
               {"params", {{"h_m", h}, {"c", 0.03 * (g + 1)}, {"gait", g ? "tetrapod" : "wave"}, {"rep", rep}}},
               {"outcome", conv ? "converged" : "not-converged"},
               {"converged", conv},
               {"rho1", rho},
               {"convergence_time_s", conv ? json(1300 + 3000 * h + U(-50, 50)) : json(nullptr)},
               {"rho1_last_change_s", conv ? json(400 + 3000 * h) : json(nullptr)}});
        }
  }
  if (experiments.count("complex")) {
    for (const char* o : {"step:h=0.08,d=0.5", "hetero:left=0.05,right=0.08,d=0.5", "stairs:h=0.06,lengths=0.1/0.2,d=0.5"})
      for (int rep = 0; rep < 4; ++rep)
        put({{"key", std::string(o) + "/rep=" + std::to_string(rep)},
             {"experiment", "complex"},
             {"kind", "learn"},
             {"params", {{"obstacle", o}, {"mu", 0.1}, {"rep", rep}}},
             {"outcome", "converged"},
             {"converged", true},
             {"rho1", 0.3 + U(-0.05, 0.05)}});
  }
  if (experiments.count("transfer")) {
    // Per height: 3 runs, the first `wins` of them reach the goal; at 12 cm the last run's link failed.
    for (const auto& [h, wins] : std::vector<std::pair<double, int>>{{0.06, 3}, {0.08, 2}, {0.12, 0}})
      for (int rep = 0; rep < 3; ++rep) {
        const bool ok = rep < wins, lost = h > 0.1 && rep == 2;
        put({{"key", "h=" + std::to_string(h) + "/c=0.03/rep=" + std::to_string(rep)},
             {"experiment", "transfer"},
             {"kind", "trial"},
             {"params", {{"h_m", h}, {"c", 0.03}, {"gait", "wave"}, {"rho1", 2 * h}, {"rep", rep}}},
             {"outcome", lost ? "link-failed" : ok ? "success" : h == 0.08 ? "left-lane" : "ended"},
             {"distance_m", ok ? 1.3 : 0.6 + 0.1 * rep},
             {"link", {{"cycles", 100}, {"valid", lost ? 50 : 98}}}});
      }
  }
  writeText(dir / "records.jsonl", rec.str());
  json manifest = json({{"experiment", "toy"},
                                         {"version", "amos toy"},
                                         {"commit", "toy"},
                                         {"configuration", {{"seed", seed}}},
                                         {"seeds", {seed}},
                                         {"shard", nullptr},
                                         {"started", "2000-01-01T00:00:00Z"},
                                         {"finished", "2000-01-01T00:01:00Z"},
                                         {"machine", {{"hostname", "test"}, {"cores", 1}}}});
  manifest.update(manifestExtra);
  writeText(dir / "manifest.json", manifest.dump(2));
  return e;
}

void makeToyValidation(const fs::path& dir) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-0.1, 0.1);
  std::ostringstream csv;
  csv << "t_s,cycle,fresh,measured_raw,measured_a,predicted_a,predicted_raw,predicted_mean_a,phase,model_x_m\n";
  double se = 0;
  for (int i = 0; i < 200; ++i) {
    const double t = 0.1 * i, m = 1 + 0.5 * std::sin(t) + U(rng), p = 1 + 0.5 * std::sin(t - 0.1);
    se += (m - p) * (m - p);
    csv << t << "," << i << ",1,128," << m << "," << p << ",128," << p << ",stance,0\n";
  }
  writeText(dir / "validation.csv", csv.str());
  writeText(dir / "validation.json",
            json({{"log", "toy.csv"}, {"method", "toy"}, {"overall", {{"n", 200}, {"rmse_a", std::sqrt(se / 200)}}}}).dump(2));
}

int run(const std::string& cmd) {
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

std::vector<std::vector<std::string>> readCsvText(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(readText(p));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) f.push_back(c);
    rows.push_back(f);
  }
  return rows;
}

ReportOptions options(const std::vector<fs::path>& in, const fs::path& out) {
  ReportOptions o;
  for (const auto& p : in) o.inputs.push_back(p.string());
  o.out = out.string();
  o.description = std::string(AMOS_DATA_DIR) + "/amos2.json";
  o.generator = "amos test";
  return o;
}

// Tiny real runs, made once for the whole suite (a few seconds).
const fs::path& realRuns() {
  static TempDir dir;
  static bool made = false;
  if (!made) {
    made = true;
    const std::string exe = AMOS_EXE;
    EXPECT_EQ(run(exe + " trial --obstacle step:h=0.04,d=0.05 --rho1 1 --time-limit 12 --out " + (dir.path / "trial").string() +
                  " > " + (dir.path / "trial.log").string() + " 2>&1"),
              0);
    EXPECT_EQ(run(exe + " learn --obstacle step:h=0.08,d=0.05 --max-time 25 --convergence-time 10 --out " +
                  (dir.path / "learn").string() + " > " + (dir.path / "learn.log").string() + " 2>&1"),
              0);
    EXPECT_EQ(run(exe + " cpg --c-step 0.01 --out " + (dir.path / "cpg").string() + " > /dev/null 2>&1"), 0);
  }
  return dir.path;
}

const std::vector<std::string> kAllFigures = {"fig6b", "fig8", "fig9", "fig10", "fig11", "fig12", "fig14", "energy_breakdown", "energy_phases", "climb",
                                              "validation"};

}  // namespace

TEST(Report, EveryFileFromEveryKindOfInput) {
  TempDir t;
  const Expected e = makeToyResults(t.path / "results", {"energy", "heatmap", "weights", "complex"});
  makeToyValidation(t.path / "validation");
  const fs::path& real = realRuns();
  std::ostringstream log;
  const ReportResult r = makeReport(
      options({t.path / "results", real / "trial", real / "learn", real / "cpg", t.path / "validation"}, t.path / "bundle"), log);
  EXPECT_TRUE(r.notices.empty()) << log.str();
  for (const char* f : {"index.html", "README.md", "manifest.json", "tables/table1.csv", "tables/table1.md",
                               "tables/table1.tex", "figures/style.gp"})
    EXPECT_TRUE(fs::is_regular_file(t.path / "bundle" / f)) << f;
  for (const std::string& id : kAllFigures)
    for (const char* ext : {".gp", ".svg", ".png", ".pdf"}) {
      const fs::path p = t.path / "bundle" / "figures" / (id + ext);
      EXPECT_TRUE(fs::is_regular_file(p)) << p;
      EXPECT_GT(fs::file_size(p), 500u) << p;
    }
  const std::string index = readText(t.path / "bundle" / "index.html");
  for (const std::string& id : kAllFigures) EXPECT_NE(index.find("figures/" + id + ".png"), std::string::npos) << id;
  EXPECT_GT(fs::file_size(t.path / "bundle" / "figures" / "climb_animation.gif"), 10000u);  // the trial, animated
  EXPECT_NE(index.find("figures/climb_animation.gif"), std::string::npos);
  EXPECT_EQ(index.find("http://"), std::string::npos);  // no network
  EXPECT_EQ(index.find("https://"), std::string::npos);
  EXPECT_NE(index.find("2000-01-01T00:01:00Z"), std::string::npos);  // the results' manifest
  EXPECT_FALSE(fs::exists(t.path / "bundle.tmp"));
  for (const auto& d : fs::directory_iterator(t.path))
    EXPECT_EQ(d.path().filename().string().find(".tmp-"), std::string::npos) << d.path();
  // A figure re-runs from its own directory with one command.
  fs::remove(t.path / "bundle" / "figures" / "fig12.png");
  EXPECT_EQ(run("cd " + (t.path / "bundle" / "figures").string() + " && gnuplot fig12.gp"), 0);
  EXPECT_TRUE(fs::exists(t.path / "bundle" / "figures" / "fig12.png"));
}

// Width and height of a PNG from its IHDR chunk (bytes 16-23, big-endian), 0 when not a PNG.
std::pair<unsigned, unsigned> pngSize(const fs::path& p) {
  const std::string d = readText(p);
  if (d.size() < 24 || d.compare(1, 3, "PNG") != 0 || d.compare(12, 4, "IHDR") != 0) return {0, 0};
  auto be = [&](std::size_t i) {
    return (static_cast<unsigned>(static_cast<unsigned char>(d[i])) << 24) | (static_cast<unsigned>(static_cast<unsigned char>(d[i + 1])) << 16) |
           (static_cast<unsigned>(static_cast<unsigned char>(d[i + 2])) << 8) | static_cast<unsigned>(static_cast<unsigned char>(d[i + 3]));
  };
  return {be(16), be(20)};
}

// Every figure's PNG holds at least 300 dpi at its printed size (W/150 by H/150 inches, the
// layout in its script; docs/reports.md), and no figure is wider than a double column (7 in).
TEST(Report, FigurePngsHold300DpiAtThePrintedSize) {
  TempDir t;
  makeToyResults(t.path / "results", {"energy", "heatmap", "weights", "complex"});
  makeToyValidation(t.path / "validation");
  const fs::path& real = realRuns();
  std::ostringstream log;
  makeReport(options({t.path / "results", real / "trial", real / "learn", real / "cpg", t.path / "validation"}, t.path / "bundle"), log);
  const std::string style = readText(t.path / "bundle" / "figures" / "style.gp");
  EXPECT_NE(style.find("PX_PER_IN = 150.0"), std::string::npos);
  EXPECT_NE(style.find("DPI = 300"), std::string::npos);
  for (const std::string& id : kAllFigures) {
    const std::string gp = readText(t.path / "bundle" / "figures" / (id + ".gp"));
    const auto at = gp.find("\nW = ");
    ASSERT_NE(at, std::string::npos) << id;
    int w = 0, h = 0;
    ASSERT_EQ(std::sscanf(gp.c_str() + at, "\nW = %d; H = %d", &w, &h), 2) << id;
    const double inW = w / 150.0, inH = h / 150.0;
    EXPECT_LE(inW, 7.0 + 1e-9) << id << ": wider than a double column";
    const auto [pw, ph] = pngSize(t.path / "bundle" / "figures" / (id + ".png"));
    EXPECT_GE(pw / inW, 300.0 - 1e-9) << id << ": " << pw << " px over " << inW << " in";
    EXPECT_GE(ph / inH, 300.0 - 0.5 / inH) << id << ": " << ph << " px over " << inH << " in";  // rounding to whole pixels
  }
}

// No file of a bundle holds an absolute path: not of the (temporary) results, nor of the
// data directory or the source tree, nor anything under /tmp; a manifest's own absolute
// paths (the description, --out) are shown relative or by their file names.
TEST(Report, NoAbsolutePathInAnyFileOfTheBundle) {
  TempDir t;
  const fs::path results = fs::absolute(t.path / "results");
  makeToyResults(results, {"energy", "heatmap", "weights", "complex"}, 7, false,
                 {{"command", {"amos", "run", "energy", "--out", results.string()}},
                  {"data", {{"description", {{"path", std::string(AMOS_DATA_DIR) + "/amos2.json"}}}}}});
  makeToyValidation(t.path / "validation");
  const fs::path real = fs::absolute(realRuns());
  std::ostringstream log;
  makeReport(options({results, real / "trial", real / "learn", real / "cpg", fs::absolute(t.path / "validation")}, t.path / "bundle"), log);
  const std::string data = fs::weakly_canonical(AMOS_DATA_DIR).string();
  const std::vector<std::string> banned = {fs::absolute(t.path).string(), real.string(), data,
                                           fs::path(data).parent_path().string() + "/", "/tmp/"};
  int files = 0;
  for (const auto& f : fs::recursive_directory_iterator(t.path / "bundle")) {
    if (!f.is_regular_file()) continue;
    ++files;
    const std::string text = readText(f.path());
    for (const std::string& b : banned) EXPECT_EQ(text.find(b), std::string::npos) << f.path() << " holds " << b;
  }
  EXPECT_GT(files, 40);
  // The inputs are named relative to the directory holding them.
  const std::string index = readText(t.path / "bundle" / "index.html");
  EXPECT_NE(index.find("<li>" + t.path.filename().string() + "/results: results directory"), std::string::npos);
  EXPECT_NE(index.find("amos2.json"), std::string::npos);  // the manifest's description, by its name
  // Every figure script still runs from the bundle's figures/ (its data paths are relative).
  for (const std::string id : {"fig8", "fig14", "climb"}) {
    fs::remove(t.path / "bundle" / "figures" / (id + ".png"));
    EXPECT_EQ(run("cd " + (t.path / "bundle" / "figures").string() + " && gnuplot " + id + ".gp"), 0) << id;
    EXPECT_TRUE(fs::exists(t.path / "bundle" / "figures" / (id + ".png"))) << id;
  }
}

// Each experiment's section says whether its numbers come from `amos run --quick` and how
// many runs stand behind each point, bar or cell (from the data); so does every figure.
TEST(Report, QuickRunsAndNPerCellAreStated) {
  TempDir t;
  makeToyResults(t.path / "quick", {"energy", "heatmap"}, 7, false, {{"command", {"amos", "run", "energy", "--quick", "--out", "quick"}}});
  makeToyResults(t.path / "full", {"weights", "complex"}, 8, false, {{"command", {"amos", "run", "weights", "--out", "full"}}});
  std::ostringstream log;
  makeReport(options({t.path / "quick", t.path / "full"}, t.path / "bundle"), log);
  const std::string index = readText(t.path / "bundle" / "index.html"), md = readText(t.path / "bundle" / "README.md");
  for (const std::string& page : {index, md}) {
    EXPECT_NE(page.find("Quick run (amos run energy --quick, not the study's protocol): n = 3 trials per condition."),
              std::string::npos);
    EXPECT_NE(page.find("Quick run (amos run heatmap --quick, not the study's protocol): n = 4 trials per cell."),
              std::string::npos);
    EXPECT_NE(page.find("Quick run (amos run energy --quick, not the study's protocol): n = 3 trials per bar."),
              std::string::npos);  // Fig. 14
    EXPECT_NE(page.find("Runs: n = 4 runs per bar."), std::string::npos);  // Fig. 11, not quick
    EXPECT_EQ(page.find("amos run weights --quick"), std::string::npos);
    EXPECT_EQ(page.find("amos run complex --quick"), std::string::npos);
  }
  EXPECT_NE(index.find("a quick run (amos run --quick)"), std::string::npos);  // the input list
  // n in the figures themselves.
  auto gp = [&](const std::string& id) { return readText(t.path / "bundle" / "figures" / (id + ".gp")); };
  EXPECT_NE(gp("fig12").find("n = 4 trials per cell"), std::string::npos);
  EXPECT_NE(gp("fig14").find("n = 3 trials per bar"), std::string::npos);
  EXPECT_NE(gp("fig14").find("sprintf(\"n = %d\", $3)"), std::string::npos);  // above each bar
  EXPECT_NE(gp("fig11").find("n = 4 runs per bar"), std::string::npos);
  EXPECT_NE(gp("fig9").find(" runs per point"), std::string::npos);
  EXPECT_NE(gp("fig10").find(" converged run"), std::string::npos);
  EXPECT_NE(gp("energy_breakdown").find("n = 3 trials per bar"), std::string::npos);
  // Cells with different n carry their own n.
  TempDir u;
  makeToyResults(u.path / "r", {"heatmap"});
  std::ofstream(u.path / "r" / "records.jsonl", std::ios::app)
      << json({{"key", "learned/2/wave/rep=9"}, {"experiment", "heatmap"}, {"kind", "trial"},
               {"params", {{"h_m", 0.02}, {"c", 0.03}, {"gait", "wave"}, {"config", "learned"}, {"rep", 9}}},
               {"outcome", "success"}}).dump()
      << "\n";
  makeReport(options({u.path / "r"}, u.path / "bundle"), log);
  const std::string g12 = readText(u.path / "bundle" / "figures" / "fig12.gp");
  EXPECT_NE(g12.find("n = 4–5 trials per cell"), std::string::npos);
  EXPECT_NE(g12.find("n=%d"), std::string::npos);
}

// Counts read right: "1 record", never "1 records" (common/Plural.h), in the bundle too.
TEST(Report, OneRecordIsSingular) {
  TempDir t;
  writeText(t.path / "r" / "records.jsonl",
            json({{"key", "k"}, {"experiment", "heatmap"}, {"kind", "trial"},
                  {"params", {{"h_m", 0.02}, {"gait", "wave"}, {"config", "learned"}}}, {"outcome", "success"}}).dump() + "\n");
  writeText(t.path / "r" / "manifest.json", "{\"experiment\": \"heatmap\"}\n");
  std::ostringstream log;
  makeReport(options({t.path / "r"}, t.path / "bundle"), log);
  const std::string index = readText(t.path / "bundle" / "index.html");
  EXPECT_NE(index.find("(1 record, heatmap: 1)"), std::string::npos);
  EXPECT_NE(index.find("n = 1 trial per cell"), std::string::npos);
  for (const char* bad : {"1 records", "1 runs", "1 trials", " 1 jobs", "1 pairs"})
    EXPECT_EQ(index.find(std::string(" ") + bad), std::string::npos) << bad;
}

// One run of one complex obstacle, and experiment 6 with one trial per bar: every SD is NaN
// and every figure is a single bar, which once crashed gnuplot 5.4 (a segfault, no message).
TEST(Report, SingleBarFiguresWithoutSdRender) {
  TempDir t;
  std::ostringstream rec;
  rec << json({{"key", "obstacle=step8/c=0.03/rep=0"}, {"experiment", "complex"}, {"kind", "learn"},
               {"params", {{"obstacle", "step:h=0.08,d=0.75"}, {"mu", 0.1}, {"rep", 0}}}, {"outcome", "not-converged"},
               {"converged", false}, {"rho1", 0.0}}).dump() << "\n";
  writeText(t.path / "c" / "records.jsonl", rec.str());
  writeText(t.path / "c" / "manifest.json", "{\"experiment\": \"complex\"}\n");
  std::ostringstream e;
  for (const char* om : {"0.1", "none"})
    e << json({{"key", std::string("obstacle=") + (std::string(om) == "none" ? "none" : "ramp11") + "/c=0.03/omega=" +
                           (std::string(om) == "none" ? "1" : om) + "/rep=0"},
               {"experiment", "energy"}, {"kind", "trial"},
               {"params", {{"obstacle", std::string(om) == "none" ? "none" : "ramp:h=0.11,length=0.3,d=0.5"},
                           {"omega", std::string(om) == "none" ? 1.0 : 0.1}, {"config", "omega"}, {"h_m", 0.11}, {"rep", 0}}},
               {"outcome", "success"}, {"energy_ws", 300.0}, {"specific_resistance", 5.0},
               {"energy_by_group_ws", {{"TC", 100.0}, {"CTr", 100.0}, {"FTi", 90.0}, {"BJ", 10.0}}}}).dump() << "\n";
  writeText(t.path / "e" / "records.jsonl", e.str());
  writeText(t.path / "e" / "manifest.json", "{\"experiment\": \"energy\"}\n");
  std::ostringstream log;
  ASSERT_NO_THROW(makeReport(options({t.path / "c", t.path / "e"}, t.path / "bundle"), log));
  for (const char* f : {"fig11", "fig14"}) EXPECT_TRUE(fs::exists(t.path / "bundle" / "figures" / (std::string(f) + ".png"))) << f;
}

TEST(Report, TablesHoldTheAggregatedNumbers) {
  TempDir t;
  const Expected e = makeToyResults(t.path / "results", {"energy", "heatmap", "weights"});
  std::ostringstream log;
  makeReport(options({t.path / "results"}, t.path / "bundle"), log);
  // Table 1: mean and sample SD per omega and without obstacle.
  const auto t1 = readCsvText(t.path / "bundle" / "tables" / "table1.csv");
  ASSERT_EQ(t1.size(), 5u);
  EXPECT_EQ(t1[0][0], "omega");
  std::set<std::string> seen;
  for (std::size_t i = 1; i < t1.size(); ++i) {
    const std::string k = t1[i][0];
    ASSERT_TRUE(e.energy.count(k)) << k;
    seen.insert(k);
    const auto& v = e.energy.at(k);
    EXPECT_EQ(std::stoi(t1[i][1]), static_cast<int>(v.size()));
    EXPECT_NEAR(std::stod(t1[i][3]), meanOf(v), 1e-5 * meanOf(v)) << k;
    EXPECT_NEAR(std::stod(t1[i][4]), sdOf(v), 1e-4 * sdOf(v) + 1e-9) << k;
    EXPECT_NEAR(std::stod(t1[i][6]), meanOf(v) / 56.9, 1e-5 * meanOf(v) / 56.9) << k;
  }
  EXPECT_EQ(seen.size(), 4u);
  const std::string md = readText(t.path / "bundle" / "tables" / "table1.md");
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f ± %.1f", meanOf(e.energy.at("10")), sdOf(e.energy.at("10")));
  EXPECT_NE(md.find(buf), std::string::npos) << md;
  EXPECT_NE(readText(t.path / "bundle" / "tables" / "table1.tex").find("\\begin{tabular}"), std::string::npos);
  // Table 1's tests: Welch's t-test of P_t for each pair of omegas.
  const auto tt = readCsvText(t.path / "bundle" / "tables" / "table1_tests.csv");
  ASSERT_EQ(tt.size(), 4u);  // header + 3 pairs
  EXPECT_EQ(tt[0][8], "energy_p");
  for (std::size_t i = 1; i < tt.size(); ++i) {
    const auto w = amos::reports::welchTest(e.energy.at(tt[i][1]), e.energy.at(tt[i][2]));
    EXPECT_NEAR(std::stod(tt[i][8]), w.p, 1e-5 * w.p + 1e-12) << tt[i][1] << " vs " << tt[i][2];
    EXPECT_NEAR(std::stod(tt[i][5]), w.mean_difference, 1e-5 * std::abs(w.mean_difference));
  }
  EXPECT_NE(readText(t.path / "bundle" / "tables" / "table1_tests.md").find("0.1 vs 10"), std::string::npos);
  // Fig. 12: success rate per cell.
  const auto f12 = readCsvText(t.path / "bundle" / "figures" / "fig12.csv");
  ASSERT_EQ(f12.size(), e.heat.size() + 1);
  for (std::size_t i = 1; i < f12.size(); ++i) {
    const std::string k = f12[i][0] + "/" + f12[i][2] + "/" + f12[i][4];
    ASSERT_TRUE(e.heat.count(k)) << k;
    const auto [n, ok] = e.heat.at(k);
    EXPECT_EQ(std::stoi(f12[i][6]), n) << k;
    EXPECT_EQ(std::stoi(f12[i][7]), ok) << k;
    EXPECT_NEAR(std::stod(f12[i][8]), static_cast<double>(ok) / n, 1e-4) << k;
  }
  // Fig. 9: rho1* over the converged runs.
  const auto f9 = readCsvText(t.path / "bundle" / "figures" / "fig9.csv");
  int checked = 0;
  for (std::size_t i = 1; i < f9.size(); ++i) {
    const std::string k = f9[i][0] + "/" + f9[i][2];
    if (!e.rho.count(k) || e.rho.at(k).size() < 2) continue;
    EXPECT_NEAR(std::stod(f9[i][5]), meanOf(e.rho.at(k)), 1e-5) << k;
    EXPECT_NEAR(std::stod(f9[i][6]), sdOf(e.rho.at(k)), 1e-5) << k;
    ++checked;
  }
  EXPECT_GE(checked, 3);
}

TEST(Report, CarpetSweepGivesItsFigureAndNamedConditions) {
  TempDir t;
  std::ostringstream rec;
  std::map<std::string, std::vector<double>> energy;  // "run_cm/omega"
  for (double run : {0.0, 0.06, 0.3})
    for (double om : {0.1, 1.0})
      for (int rep = 0; rep < 3; ++rep) {
        const double en = 400 - 500 * run + 30 * om + 7 * rep;
        std::ostringstream name, key;
        name << "carpet" << run * 100;
        key << run * 100 << "/" << om;
        energy[key.str()].push_back(en);
        std::ostringstream spec;
        spec << "carpet:h=0.11,run=" << run << ",d=0.5";
        rec << json({{"key", "obstacle=" + name.str() + "/omega=" + std::to_string(om) + "/rep=" + std::to_string(rep)},
                     {"experiment", "energy"},
                     {"kind", "trial"},
                     {"params", {{"obstacle", spec.str()}, {"obstacle_name", name.str()}, {"omega", om}, {"config", "omega"},
                                 {"h_m", 0.11}, {"rep", rep}}},
                     {"outcome", "success"},
                     {"time_s", 30.0 + rep},
                     {"energy_ws", en},
                     {"specific_resistance", en / 56.9}})
                   .dump()
            << "\n";
      }
  writeText(t.path / "results" / "records.jsonl", rec.str());
  writeText(t.path / "results" / "manifest.json",
            json({{"experiment", "energy"}, {"version", "amos toy"}, {"commit", "toy"}, {"configuration", {{"seed", 1}}},
                  {"seeds", {1}}, {"shard", nullptr}, {"started", "2000-01-01T00:00:00Z"},
                  {"finished", "2000-01-01T00:01:00Z"}, {"machine", {{"hostname", "test"}, {"cores", 1}}}})
                .dump(2));
  std::ostringstream log;
  const ReportResult r = makeReport(options({t.path / "results"}, t.path / "bundle"), log);
  EXPECT_NE(std::find(r.made.begin(), r.made.end(), "energy-sweep"), r.made.end()) << log.str();
  for (const char* ext : {".gp", ".svg", ".png", ".pdf"})
    EXPECT_TRUE(fs::is_regular_file(t.path / "bundle" / "figures" / (std::string("energy_sweep") + ext))) << ext;
  const auto sw = readCsvText(t.path / "bundle" / "tables" / "energy_sweep.csv");
  ASSERT_EQ(sw.size(), 7u);  // header + 3 runs x 2 omegas
  for (std::size_t i = 1; i < sw.size(); ++i) {
    const std::string k = sw[i][1] + "/" + sw[i][0];
    ASSERT_TRUE(energy.count(k)) << k;
    EXPECT_EQ(std::stoi(sw[i][2]), 3);
    EXPECT_NEAR(std::stod(sw[i][3]), meanOf(energy.at(k)), 1e-6 * meanOf(energy.at(k))) << k;
    EXPECT_NEAR(std::stod(sw[i][7]), 31.0, 1e-9) << k;  // mean time
  }
  // Several obstacles: Table 1 names them, and the tests pair omegas of one obstacle only.
  const std::string md = readText(t.path / "bundle" / "tables" / "table1.md");
  EXPECT_NE(md.find("carpet6, ω = 0.1"), std::string::npos) << md;
  const auto tt = readCsvText(t.path / "bundle" / "tables" / "table1_tests.csv");
  EXPECT_EQ(tt.size(), 4u);  // header + one pair per obstacle
  for (std::size_t i = 1; i < tt.size(); ++i) EXPECT_TRUE(tt[i][1] == "0.1" && tt[i][2] == "1") << i;
}

TEST(Report, MissingExperimentsGiveNoticesNotCrashes) {
  TempDir t;
  makeToyResults(t.path / "results", {"heatmap"});
  std::ostringstream log;
  const ReportResult r = makeReport(options({t.path / "results"}, t.path / "bundle"), log);
  EXPECT_EQ(r.made, (std::vector<std::string>{"summary", "fig12"}));
  EXPECT_GE(r.notices.size(), 8u);
  EXPECT_NE(log.str().find("Table 1"), std::string::npos) << log.str();
  EXPECT_NE(log.str().find("Fig. 8"), std::string::npos);
  const std::string index = readText(t.path / "bundle" / "index.html");
  EXPECT_NE(index.find("Skipped:"), std::string::npos);
  EXPECT_NE(readText(t.path / "bundle" / "README.md").find("Skipped:"), std::string::npos);
  EXPECT_FALSE(fs::exists(t.path / "bundle" / "tables" / "table1.csv"));
  // Only a manifest: every section is a notice.
  writeText(t.path / "empty" / "manifest.json", "{\"experiment\": \"energy\"}\n");
  const ReportResult r2 = makeReport(options({t.path / "empty"}, t.path / "bundle2"), log);
  EXPECT_TRUE(r2.made.empty());
  EXPECT_TRUE(fs::exists(t.path / "bundle2" / "index.html"));
}

TEST(Report, MalformedFilesNameFileAndLine) {
  TempDir t;
  makeToyResults(t.path / "results", {"heatmap"});
  std::string rec = readText(t.path / "results" / "records.jsonl");
  std::size_t second = rec.find('\n', rec.find('\n') + 1) + 1;
  rec.insert(second, "{\"key\": \"broken\", \"experiment\": \n");  // line 3
  writeText(t.path / "results" / "records.jsonl", rec);
  std::ostringstream log;
  try {
    makeReport(options({t.path / "results"}, t.path / "bundle"), log);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find((t.path / "results" / "records.jsonl").string() + ":3:"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(t.path / "bundle"));
  for (const auto& d : fs::directory_iterator(t.path))
    EXPECT_EQ(d.path().filename().string().find(".tmp-"), std::string::npos) << d.path();

  // A record without its experiment.
  writeText(t.path / "r2" / "records.jsonl", "{\"key\": \"a\", \"kind\": \"trial\"}\n");
  EXPECT_THROW(
      {
        try {
          makeReport(options({t.path / "r2"}, t.path / "bundle"), log);
        } catch (const InputError& e) {
          EXPECT_NE(std::string(e.what()).find("records.jsonl:1: missing string \"experiment\""), std::string::npos) << e.what();
          throw;
        }
      },
      InputError);

  // A trailing partial line (a killed run) is skipped with a notice.
  makeToyResults(t.path / "r3", {"heatmap"});
  std::ofstream(t.path / "r3" / "records.jsonl", std::ios::app) << "{\"key\": \"half";
  const ReportResult r = makeReport(options({t.path / "r3"}, t.path / "b3"), log);
  ASSERT_FALSE(r.notices.empty());
  EXPECT_NE(r.notices.front().find("records.jsonl:"), std::string::npos);

  // A damaged learning.csv: the line and the column.
  const fs::path& real = realRuns();
  fs::copy(real / "learn", t.path / "learn");
  std::string csv = readText(t.path / "learn" / "learning.csv");
  std::size_t p = 0;
  for (int i = 0; i < 4; ++i) p = csv.find('\n', p) + 1;  // start of line 5
  csv.replace(p, csv.find(',', p) - p, "12x");
  writeText(t.path / "learn" / "learning.csv", csv);
  try {
    makeReport(options({t.path / "learn"}, t.path / "b4"), log);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("learning.csv:5: column time_s: '12x' is not a number"), std::string::npos) << e.what();
  }
  // Bad JSON in a manifest names the line.
  writeText(t.path / "r5" / "manifest.json", "{\n  \"experiment\": \"x\",\n  oops\n}\n");
  try {
    makeReport(options({t.path / "r5"}, t.path / "b5"), log);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("manifest.json:3:"), std::string::npos) << e.what();
  }
  // Not a results directory at all.
  fs::create_directories(t.path / "nothing");
  EXPECT_THROW(makeReport(options({t.path / "nothing"}, t.path / "b6"), log), InputError);
}

TEST(Report, OldKeySpellingsGiveTheSameTables) {
  // Results written before the naming convention (docs/results.md, "Key names") are read
  // to the same numbers: the same toy results under old and new keys give identical tables.
  TempDir t;
  makeToyResults(t.path / "new", {"energy", "heatmap"}, 11, false);
  makeToyResults(t.path / "old", {"energy", "heatmap"}, 11, true);
  ASSERT_NE(readText(t.path / "new" / "records.jsonl"), readText(t.path / "old" / "records.jsonl"));
  std::ostringstream log;
  const ReportResult a = makeReport(options({t.path / "new"}, t.path / "a"), log);
  const ReportResult b = makeReport(options({t.path / "old"}, t.path / "b"), log);
  ASSERT_EQ(a.files, b.files);
  int tables = 0;
  for (const std::string& f : a.files)
    if (f.rfind("tables/", 0) == 0) {
      ++tables;
      EXPECT_EQ(readText(t.path / "a" / f), readText(t.path / "b" / f)) << f;
    }
  EXPECT_GT(tables, 1);
}

TEST(Report, RerunGivesIdenticalFilesAndReplacesTheBundle) {
  TempDir t;
  makeToyResults(t.path / "results", {"energy", "heatmap", "weights", "complex"});
  makeToyValidation(t.path / "validation");
  const fs::path& real = realRuns();
  const std::vector<fs::path> in = {t.path / "results", real / "trial", real / "learn", real / "cpg", t.path / "validation"};
  std::ostringstream log;
  const ReportResult a = makeReport(options(in, t.path / "a"), log);
  const ReportResult b = makeReport(options(in, t.path / "b"), log);
  ASSERT_EQ(a.files, b.files);
  for (const std::string& f : a.files) EXPECT_EQ(readText(t.path / "a" / f), readText(t.path / "b" / f)) << f;
  // Into an existing bundle: replaced whole, still identical.
  writeText(t.path / "a" / "stale.txt", "old");
  const ReportResult c = makeReport(options(in, t.path / "a"), log);
  EXPECT_FALSE(fs::exists(t.path / "a" / "stale.txt"));
  for (const std::string& f : c.files) EXPECT_EQ(readText(t.path / "a" / f), readText(t.path / "b" / f)) << f;
  // Something that is not a bundle is never replaced.
  writeText(t.path / "mine" / "thesis.tex", "precious");
  EXPECT_THROW(makeReport(options(in, t.path / "mine"), log), std::runtime_error);
  EXPECT_EQ(readText(t.path / "mine" / "thesis.tex"), "precious");
  for (const auto& d : fs::directory_iterator(t.path)) {
    EXPECT_EQ(d.path().filename().string().find(".tmp-"), std::string::npos) << d.path();
    EXPECT_EQ(d.path().filename().string().find(".old-"), std::string::npos) << d.path();
  }
  // For scripts/browser_test.sh: keep a full bundle when asked.
  if (const char* keep = std::getenv("AMOS_REPORT_BROWSER_BUNDLE")) {
    fs::remove_all(keep);
    fs::copy(t.path / "b", keep, fs::copy_options::recursive);
  }
}

TEST(ReportCommand, RealRunsThroughTheBinary) {
  TempDir t;
  const fs::path& real = realRuns();
  const std::string exe = AMOS_EXE;
  const std::string out = (t.path / "bundle").string();
  EXPECT_EQ(run(exe + " report " + (real / "trial").string() + " " + (real / "learn").string() + " --out " + out + " > " +
                (t.path / "log").string() + " 2>&1"),
            0)
      << readText(t.path / "log");
  const std::string log = readText(t.path / "log");
  EXPECT_NE(log.find("notice: Table 1"), std::string::npos) << log;  // on stderr
  for (const char* f : {"figures/climb.png", "figures/fig8.png", "figures/energy_breakdown.png", "index.html"})
    EXPECT_TRUE(fs::exists(t.path / "bundle" / f)) << f;
  EXPECT_EQ(run(exe + " report " + (real / "trial").string() + " > /dev/null 2>&1"), 2);  // no --out
  EXPECT_EQ(run(exe + " report --out " + out + " > /dev/null 2>&1"), 2);                  // no results
  EXPECT_EQ(run(exe + " report " + (t.path / "nope").string() + " --out " + out + " > /dev/null 2>&1"), 1);
  EXPECT_TRUE(fs::exists(t.path / "bundle" / "index.html"));  // the old bundle survives a failed run
}

// `amos report results/study --out ...`: a directory with report_inputs.json gives the bundle
// of the subdirectories it lists, the same bundle as naming them (reports/InputList.h).
TEST(ReportCommand, DirectoryNamingItsInputsGivesTheBundleOfThem) {
  TempDir t;
  const fs::path& real = realRuns();
  const std::string exe = AMOS_EXE;
  const fs::path study = t.path / "study";
  fs::create_directories(study);
  fs::create_directory_symlink(real / "trial", study / "trial");
  fs::create_directory_symlink(real / "learn", study / "learn");
  writeText(study / "report_inputs.json", R"({"inputs": ["learn", "trial"]})");
  const std::string quiet = " > " + (t.path / "log").string() + " 2>&1";
  ASSERT_EQ(run(exe + " report " + study.string() + " --out " + (t.path / "a").string() + quiet), 0) << readText(t.path / "log");
  ASSERT_EQ(run(exe + " report " + (study / "learn").string() + " " + (study / "trial").string() + " --out " +
                (t.path / "b").string() + quiet),
            0);
  for (const char* f : {"README.md", "index.html", "summary.md", "manifest.json"})
    EXPECT_EQ(readText(t.path / "a" / f), readText(t.path / "b" / f)) << f;
  const std::string readme = readText(t.path / "a" / "README.md");  // absolute inputs are named by their last part
  ASSERT_NE(readme.find("\n- learn: learning run"), std::string::npos) << readme;
  EXPECT_LT(readme.find("\n- learn: "), readme.find("\n- trial: "));  // in the list's order
  writeText(study / "report_inputs.json", R"({"inputs": ["learn", "heatmap"]})");
  EXPECT_EQ(run(exe + " report " + study.string() + " --out " + (t.path / "a").string() + quiet), 1);
  EXPECT_NE(readText(t.path / "log").find("report_inputs.json: inputs entry \"heatmap\""), std::string::npos)
      << readText(t.path / "log");
  EXPECT_TRUE(fs::exists(t.path / "a" / "index.html"));  // an error before anything is written
}

// amos cpg writes the rhythm; amos report draws Fig. 6B from it with the six gaits marked.
TEST(ReportCommand, CpgRhythmGivesFig6BWithTheSixGaits) {
  TempDir t;
  const std::string exe = AMOS_EXE;
  const std::string cpg = (t.path / "cpg").string(), out = (t.path / "bundle").string();
  ASSERT_EQ(run(exe + " cpg --c-step 0.03 --out " + cpg + " > /dev/null 2>&1"), 0);
  const json doc = json::parse(readText(t.path / "cpg" / "cpg_rhythm.json"));
  ASSERT_EQ(doc["rows"].size(), 6u);  // 0.03 ... 0.18: the six gaits
  for (const json& r : doc["rows"]) {
    EXPECT_NEAR(r["frequency_hz"][1].get<double>(), 2.7 * r["frequency_hz"][0].get<double>(), 1e-12);
    EXPECT_NEAR(r["frequency_hz"][0].get<double>(), 10.0 / r["period_steps"].get<double>(), 1e-12);
  }
  ASSERT_EQ(run(exe + " report " + cpg + " --out " + out + " > /dev/null 2>&1"), 0);
  EXPECT_TRUE(fs::exists(t.path / "bundle" / "figures" / "fig6b.png"));
  const auto gaits = readCsvText(t.path / "bundle" / "figures" / "fig6b_gaits.csv");
  ASSERT_EQ(gaits.size(), 7u);  // header + six gaits
  EXPECT_EQ(gaits[1][3], "wave");
  EXPECT_EQ(gaits[6][3], "fast-tripod");
  const std::string index = readText(t.path / "bundle" / "index.html");
  EXPECT_NE(index.find("n = 6 values of c, each the mean of 20 periods"), std::string::npos);
}

TEST(Report, MalformedCpgRhythmNamesFileAndRow) {
  TempDir t;
  writeText(t.path / "cpg" / "cpg_rhythm.json",
            R"({"rows": [{"c": 0.03, "period_steps": 87.5, "period_sd_steps": 0, "frequency_hz": [0.11, 0.31]},
                         {"c": 0.06, "period_steps": 60, "period_sd_steps": 0}]})");
  std::ostringstream log;
  try {
    makeReport(options({t.path / "cpg"}, t.path / "bundle"), log);
    FAIL() << "accepted a row without frequency_hz";
  } catch (const amos::reports::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cpg_rhythm.json: rows[1]: \"frequency_hz\""), std::string::npos) << e.what();
  }
  for (const char* bad : {R"("cycles": "many")", R"("cycles": -3)", R"("cycles": 20, "control_rates_hz": [10, 30])"}) {
    writeText(t.path / "cpg" / "cpg_rhythm.json",
              std::string(R"({"rows": [{"c": 0.03, "period_steps": 87.5, "period_sd_steps": 0, "frequency_hz": [0.11, 0.31]}], )") +
                  bad + "}");
    try {
      makeReport(options({t.path / "cpg"}, t.path / "bundle"), log);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const amos::reports::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("cpg_rhythm.json: \""), std::string::npos) << e.what();
    }
  }
  writeText(t.path / "cpg" / "cpg_rhythm.json", R"({"rows": []})");
  EXPECT_THROW(makeReport(options({t.path / "cpg"}, t.path / "bundle"), log), amos::reports::InputError);
  EXPECT_FALSE(fs::exists(t.path / "bundle"));
}

// The summary page (issue #14): highest height climbed, ρ1* per cell, experiment 1's
// convergence times and Table 1 with p-values, each with n and quick/full, at the top of the
// pages and in summary.md; recomputed here from the toy process's values.
namespace {
void makeConvergence(const fs::path& dir, const std::vector<double>& times) {
  std::ostringstream rec;
  for (std::size_t i = 0; i < times.size(); ++i)
    rec << json({{"key", "h=0.080/c=0.03/rep=" + std::to_string(i)}, {"experiment", "convergence"}, {"kind", "learn"},
                 {"params", {{"h_m", 0.08}, {"c", 0.03}, {"gait", "wave"}, {"rep", static_cast<int>(i)}}},
                 {"outcome", "converged"}, {"converged", true}, {"rho1", 0.12 + 0.01 * static_cast<double>(i)},
                 {"convergence_time_s", times[i]}, {"rho1_last_change_s", times[i] - 900}})
               .dump()
        << "\n";
  writeText(dir / "records.jsonl", rec.str());
  writeText(dir / "manifest.json", json({{"experiment", "convergence"}, {"command", {"amos", "run", "convergence"}}}).dump(2));
}
std::string fmt(const char* f, double a, double b = 0) {
  char buf[96];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}
}  // namespace

TEST(Report, SummaryListsTheHeadlineNumbers) {
  TempDir t;
  const Expected e = makeToyResults(t.path / "results", {"energy", "heatmap", "weights"});
  makeConvergence(t.path / "conv", {1000, 1200, 1400});
  std::ostringstream log;
  const ReportResult r = makeReport(options({t.path / "results", t.path / "conv"}, t.path / "bundle"), log);
  ASSERT_FALSE(r.made.empty());
  EXPECT_EQ(r.made.front(), "summary");
  const std::string sum = readText(t.path / "bundle" / "summary.md");
  ASSERT_FALSE(sum.empty());
  EXPECT_EQ(sum.find("not in these inputs"), std::string::npos) << sum;
  // Highest height climbed (success rate above 0.5) per configuration and gait.
  int cells = 0;
  for (const char* cfg : {"learned", "learned-x5", "off"})
    for (const char* g : {"wave", "fast-tripod"}) {
      std::string want = "none climbed";
      for (const char* h : {"2", "8", "14"}) {
        const auto [n, ok] = e.heat.at(std::string(cfg) + "/" + h + "/" + g);
        if (2 * ok > n) want = std::string(h) + " cm (" + std::to_string(ok) + "/" + std::to_string(n) + ")";
      }
      EXPECT_NE(sum.find("| " + want + " |"), std::string::npos) << cfg << " " << g << ": " << want << "\n" << sum;
      ++cells;
    }
  EXPECT_EQ(cells, 6);
  EXPECT_NE(sum.find("n = 4 trials per cell; full protocol (not --quick)"), std::string::npos) << sum;
  // ρ1* per cell with its n.
  int rhoCells = 0;
  for (const auto& [k, v] : e.rho)
    if (v.size() >= 2) {
      const std::string want = fmt("%.4f ± %.4f", meanOf(v), sdOf(v)) + " (n = " + std::to_string(v.size()) + ")";
      EXPECT_NE(sum.find(want), std::string::npos) << k << ": " << want << "\n" << sum;
      ++rhoCells;
    }
  EXPECT_GE(rhoCells, 3);
  // Experiment 1: 1000, 1200, 1400 s -> 1200 ± 200 s over 3 converged runs.
  EXPECT_NE(sum.find("| wave | 8 | 3 | 3 | 1200 ± 200 (n = 3) |"), std::string::npos) << sum;
  // Table 1 and its p-values, as in tables/table1.md and table1_tests.md.
  EXPECT_NE(sum.find(readText(t.path / "bundle" / "tables" / "table1.md")), std::string::npos);
  EXPECT_NE(sum.find(readText(t.path / "bundle" / "tables" / "table1_tests.md")), std::string::npos);
  EXPECT_NE(sum.find("n = 3 trials per condition"), std::string::npos);
  // At the top of both pages, linked, and in the manifest.
  for (const auto& [page, summary, fig9] : std::vector<std::tuple<const char*, const char*, const char*>>{
           {"index.html", "<h2 id=\"summary\">", "<h2 id=\"fig9\">"}, {"README.md", "## Summary", "## Fig. 9"}}) {
    const std::string p = readText(t.path / "bundle" / page);
    const auto at = p.find(summary);
    ASSERT_NE(at, std::string::npos) << page;
    ASSERT_NE(p.find(fig9), std::string::npos) << page;
    EXPECT_LT(at, p.find(fig9)) << page;
    EXPECT_NE(p.find("summary.md"), std::string::npos) << page;
  }
  const json m = json::parse(readText(t.path / "bundle" / "manifest.json"));
  EXPECT_EQ(m["sections"][0]["id"], "summary");
  EXPECT_NE(std::find(r.files.begin(), r.files.end(), "summary.md"), r.files.end());
}

TEST(Report, SummarySaysWhatIsNotInTheInputs) {
  TempDir t;
  makeToyResults(t.path / "quick", {"heatmap"}, 7, false, {{"command", {"amos", "run", "heatmap", "--quick"}}});
  std::ostringstream log;
  makeReport(options({t.path / "quick"}, t.path / "bundle"), log);
  const std::string sum = readText(t.path / "bundle" / "summary.md");
  EXPECT_NE(sum.find("quick run (amos run heatmap --quick), not the study's protocol"), std::string::npos) << sum;
  for (const char* item : {"Learned weight ρ1* per (height, gait) cell (Fig. 9): not in these inputs",
                           "Convergence times of experiment 1 (Fig. 8): not in these inputs",
                           "Table 1: energy of a 1 m trial, with p-values: not in these inputs"})
    EXPECT_NE(sum.find(item), std::string::npos) << item << "\n" << sum;
  EXPECT_EQ(sum.find("Highest height climbed per gait and configuration (Fig. 12): not in these inputs"), std::string::npos);
}

// Fig. 8's second figure: each run's convergence time of experiment 1, mean ± SD, n stated.
TEST(Report, Fig8ShowsTheDistributionOfConvergenceTimes) {
  TempDir t;
  makeConvergence(t.path / "conv", {1000, 1200, 1400});
  const fs::path& real = realRuns();
  std::ostringstream log;
  makeReport(options({t.path / "conv", real / "learn"}, t.path / "bundle"), log);
  const auto csv = readCsvText(t.path / "bundle" / "figures" / "fig8_times.csv");
  ASSERT_EQ(csv.size(), 4u);  // header + 3 runs
  std::vector<double> times;
  for (std::size_t i = 1; i < csv.size(); ++i) times.push_back(std::stod(csv[i][2]));
  EXPECT_EQ(times, (std::vector<double>{1000, 1200, 1400}));
  const std::string gp = readText(t.path / "bundle" / "figures" / "fig8_times.gp");
  EXPECT_NE(gp.find("n = 3 converged of 3 runs"), std::string::npos) << gp;
  EXPECT_NE(gp.find("MEAN = 1200"), std::string::npos) << gp;
  EXPECT_NE(gp.find("SD = 200"), std::string::npos) << gp;
  EXPECT_TRUE(fs::is_regular_file(t.path / "bundle" / "figures" / "fig8_times.png"));
  const std::string md = readText(t.path / "bundle" / "README.md");
  EXPECT_NE(md.find("1200 ± 200 s, n = 3 converged of 3 runs; not --quick."), std::string::npos) << md;
  EXPECT_NE(md.find("figures/fig8_times.png"), std::string::npos);
  // Without convergence records, Fig. 8 is the time series alone.
  makeReport(options({real / "learn"}, t.path / "bundle2"), log);
  EXPECT_FALSE(fs::exists(t.path / "bundle2" / "figures" / "fig8_times.csv"));
  EXPECT_TRUE(fs::exists(t.path / "bundle2" / "figures" / "fig8.csv"));
}

// Experiment 5: success rate, distance and link per height on the emulated robot, next to
// Fig. 12 A's wave column; a bundle without transfer records has no such section.
TEST(Report, TransferSectionCountsSuccessesPerHeightBesideTheModelsWaveColumn) {
  TempDir t;
  const Expected e = makeToyResults(t.path / "results", {"heatmap", "transfer"},
                                    7, false, {{"config", {{"control_rate_hz", 27}}}});
  std::ostringstream log;
  makeReport(options({t.path / "results"}, t.path / "bundle"), log);
  const auto csv = readCsvText(t.path / "bundle" / "figures" / "transfer.csv");
  ASSERT_EQ(csv.size(), 4u) << readText(t.path / "bundle" / "figures" / "transfer.csv");
  // h_cm, n, successes, success_rate, distance_mean_m, distance_sd_m, rho1, valid_cycle_fraction, model_success_rate
  EXPECT_EQ(csv[1][0], "6");
  EXPECT_EQ(csv[1][2], "3");
  EXPECT_EQ(csv[2][2], "2");
  EXPECT_NEAR(std::stod(csv[2][3]), 2.0 / 3, 1e-4);
  EXPECT_NEAR(std::stod(csv[2][4]), (1.3 + 1.3 + 0.8) / 3, 1e-4);
  EXPECT_NEAR(std::stod(csv[2][6]), 0.16, 1e-9);
  EXPECT_EQ(csv[3][2], "0");
  EXPECT_NEAR(std::stod(csv[3][7]), (98 + 98 + 50) / 300.0, 1e-4);
  EXPECT_EQ(csv[1][8], "NaN");  // the toy heatmap has no 6 cm row
  const auto [n8, ok8] = e.heat.at("learned/8/wave");
  EXPECT_NEAR(std::stod(csv[2][8]), static_cast<double>(ok8) / n8, 1e-4);
  const std::string md = readText(t.path / "bundle" / "README.md");
  EXPECT_NE(md.find("at 27 Hz over a serial link"), std::string::npos) << md;
  EXPECT_NE(md.find("not the real robot"), std::string::npos);
  EXPECT_NE(md.find("1 run(s) ended with a failed link"), std::string::npos);
  EXPECT_NE(md.find("1 run(s) left the lane"), std::string::npos);
  EXPECT_NE(md.find("without having left the lane"), std::string::npos);
  EXPECT_NE(md.find("n = 3 runs per height"), std::string::npos);
  EXPECT_TRUE(fs::is_regular_file(t.path / "bundle" / "figures" / "transfer.png"));
  makeToyResults(t.path / "heat", {"heatmap"});
  makeReport(options({t.path / "heat"}, t.path / "bundle3"), log);
  EXPECT_FALSE(fs::exists(t.path / "bundle3" / "figures" / "transfer.csv"));
  // (the findings still name experiment 5's claim, as not run)
  EXPECT_EQ(readText(t.path / "bundle3" / "README.md").find("## Experiment 5"), std::string::npos);
}

// Issue 30: the energy by phase, a stacked-bar figure per ω and phase and its table, from the
// records' phases; the table's means and SDs recomputed from the generated values.
TEST(Report, EnergyByPhaseGivesItsFigureAndTable) {
  TempDir t;
  const Expected e = makeToyResults(t.path / "results", {"energy"});
  std::ostringstream log;
  makeReport(options({t.path / "results"}, t.path / "bundle"), log);
  EXPECT_EQ(log.str().find("phase"), std::string::npos) << log.str();  // notices: only the experiments not given
  for (const char* ext : {".gp", ".svg", ".png", ".pdf"})
    EXPECT_TRUE(fs::is_regular_file(t.path / "bundle" / "figures" / (std::string("energy_phases") + ext))) << ext;
  const std::string gp = readText(t.path / "bundle" / "figures" / "energy_phases.gp");
  EXPECT_NE(gp.find("energy_phases.csv"), std::string::npos);
  EXPECT_NE(gp.find("stacked by phase"), std::string::npos);
  EXPECT_NE(gp.find("n = 3 trials per condition"), std::string::npos);
  EXPECT_NE(readText(t.path / "bundle" / "index.html").find("figures/energy_phases.png"), std::string::npos);
  const auto rows = readCsvText(t.path / "bundle" / "tables" / "energy_phases.csv");
  ASSERT_FALSE(rows.empty());
  ASSERT_EQ(rows[0][0], "condition");
  ASSERT_EQ(rows[0][7], "energy_mean_ws");
  ASSERT_EQ(rows[0][11], "middle_mean_ws");
  std::vector<std::string> got;  // condition/phase in the table's order
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const std::string om = rows[i][0] == "no obstacle" ? "none" : rows[i][0].substr(rows[i][0].find("= ") + 2);
    got.push_back(om + "/" + rows[i][1]);
    const std::vector<double>& v = e.phase.at(om).at(rows[i][1]);
    EXPECT_EQ(std::stoi(rows[i][2]), static_cast<int>(v.size())) << got.back();
    EXPECT_NEAR(std::stod(rows[i][7]), meanOf(v), 1e-3) << got.back();
    EXPECT_NEAR(std::stod(rows[i][8]), sdOf(v), 1e-3) << got.back();
    EXPECT_NEAR(std::stod(rows[i][11]), 0.45 * meanOf(v), 1e-3) << got.back();  // middle legs
  }
  const std::vector<std::string> order = {"approach", "front_legs_on", "trunk_over", "hind_legs_up", "walking_on"};
  std::vector<std::string> want;
  for (const char* om : {"0.1", "1", "10"})
    for (const std::string& p : order) want.push_back(std::string(om) + "/" + p);
  want.push_back("none/walking");
  EXPECT_EQ(got, want);
  EXPECT_NE(readText(t.path / "bundle" / "tables" / "energy_phases.md").find("| ω = 1 | trunk_over | 3 |"), std::string::npos);
}

// Records written before phases existed give the bundle they always gave: no phase section,
// no notice, the same Table 1.
TEST(Report, RecordsWithoutPhasesGiveNoPhaseSection) {
  TempDir t;
  makeToyResults(t.path / "with", {"energy"}, 7, false, json::object(), true);
  makeToyResults(t.path / "without", {"energy"}, 7, false, json::object(), false);
  ASSERT_EQ(readText(t.path / "without" / "records.jsonl").find("phases"), std::string::npos);
  std::ostringstream log;
  const ReportResult a = makeReport(options({t.path / "with"}, t.path / "a"), log);
  const ReportResult b = makeReport(options({t.path / "without"}, t.path / "b"), log);
  EXPECT_EQ(a.notices, b.notices);  // only the experiments not given
  EXPECT_TRUE(fs::exists(t.path / "a" / "figures" / "energy_phases.png"));
  EXPECT_FALSE(fs::exists(t.path / "b" / "figures" / "energy_phases.png"));
  EXPECT_FALSE(fs::exists(t.path / "b" / "tables" / "energy_phases.csv"));
  EXPECT_EQ(readText(t.path / "b" / "index.html").find("Energy by phase"), std::string::npos);
  EXPECT_EQ(readText(t.path / "a" / "tables" / "table1.csv"), readText(t.path / "b" / "tables" / "table1.csv"));
}
