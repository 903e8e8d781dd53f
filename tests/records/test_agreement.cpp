// The run's tables (experiments/ExperimentTables: tables/weights.csv, weights.json) and the bundle's
// Fig. 9 (reports/) aggregate the same records the same way (records/LearnAggregate.h):
// before records/, a diverged run entered the bundle's mean but not the table's, and a
// one-run cell had SD 0 in the table and NaN in the bundle. Also: weights.json keeps being
// readable, old (sd 0) and new (sd null), the shipped table included; the transfer and energy
// tables read the trial record (records/TrialRecord.h), old spellings included.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "experiments/Experiment.h"
#include "experiments/ExperimentTables.h"
#include "experiments/Weights.h"
#include "reports/Report.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("amos_records_" + std::to_string(::getpid()));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

std::vector<std::vector<std::string>> csvRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::string cell;
    std::istringstream ls(line);
    while (std::getline(ls, cell, ',')) f.push_back(cell);
    if (!line.empty() && line.back() == ',') f.push_back("");
    rows.push_back(f);
  }
  return rows;
}
double value(const std::string& s) { return s.empty() || s == "NaN" ? NAN : std::stod(s); }
void expectSame(double a, double b, const std::string& what) {
  if (std::isnan(a) || std::isnan(b)) {
    EXPECT_TRUE(std::isnan(a) && std::isnan(b)) << what << ": " << a << " vs " << b;
  } else {
    EXPECT_NEAR(a, b, 1e-5 * std::max(1.0, std::abs(a))) << what;
  }
}

json learnRecord(const std::string& gait, double c, double h, int rep, const char* outcome, double rho1, double t = NAN) {
  json r = {{"key", "h=" + std::to_string(h) + "/gait=" + gait + "/rep=" + std::to_string(rep)},
            {"experiment", "weights"}, {"kind", "learn"},
            {"params", {{"h_m", h}, {"c", c}, {"gait", gait}, {"rep", rep}, {"obstacle", "step:h=" + std::to_string(h)}}},
            {"outcome", outcome}, {"converged", std::string(outcome) == "converged"}, {"rho1", rho1},
            {"convergence_time_s", std::isnan(t) ? json(nullptr) : json(t)},
            {"rho1_last_change_s", std::isnan(t) ? json(nullptr) : json(t - 900)}};
  return r;
}

}  // namespace

TEST(Agreement, RunTableAndBundleFig9AgreeOnTheSameRecords) {
  const std::vector<json> recs = {
      // wave 5 cm: two converged, one not converged, one diverged (with a wild rho1)
      learnRecord("wave", 0.03, 0.05, 0, "converged", 0.2, 100), learnRecord("wave", 0.03, 0.05, 1, "converged", 0.4, 300),
      learnRecord("wave", 0.03, 0.05, 2, "not-converged", 0.9), learnRecord("wave", 0.03, 0.05, 3, "diverged", 5.0),
      // wave 8 cm: none converged, one diverged
      learnRecord("wave", 0.03, 0.08, 0, "not-converged", 0.5), learnRecord("wave", 0.03, 0.08, 1, "diverged", 9.0),
      learnRecord("wave", 0.03, 0.08, 2, "not-converged", 0.7),
      // tetrapod 5 cm: one run
      learnRecord("tetrapod", 0.06, 0.05, 0, "not-converged", 0.25)};
  const amos::app::ExperimentConfig cfg = amos::app::loadExperiment(amos::app::experimentFilePath("weights"), true);
  std::string tableCsv, weightsJson;
  for (const auto& [rel, text] : amos::app::tableFiles(cfg, recs)) {
    if (rel == "tables/weights.csv") tableCsv = text;
    if (rel == "weights.json") weightsJson = text;
  }
  ASSERT_FALSE(tableCsv.empty());
  ASSERT_FALSE(weightsJson.empty());

  TempDir t;
  fs::create_directories(t.path / "r");
  {
    std::ofstream out(t.path / "r" / "records.jsonl");
    for (const json& r : recs) out << r.dump() << "\n";
    std::ofstream(t.path / "r" / "manifest.json") << "{\"experiment\": \"weights\"}\n";
  }
  amos::reports::ReportOptions o;
  o.inputs = {(t.path / "r").string()};
  o.out = (t.path / "bundle").string();
  o.description = std::string(AMOS_DATA_DIR) + "/amos2.json";
  std::ostringstream log;
  amos::reports::makeReport(o, log);
  std::ifstream f9in(t.path / "bundle" / "figures" / "fig9.csv");
  std::stringstream f9;
  f9 << f9in.rdbuf();

  // (gait, h in cm) -> n, converged_fraction, mean, sd
  std::map<std::pair<std::string, long>, std::array<double, 4>> table, fig;
  const auto tr = csvRows(tableCsv), fr = csvRows(f9.str());
  ASSERT_EQ(tr[0][0], "h_m");
  ASSERT_EQ(tr[0][8], "rho1_mean");
  for (std::size_t i = 1; i < tr.size(); ++i)
    table[{tr[i][1], std::lround(value(tr[i][0]) * 100)}] = {value(tr[i][3]), value(tr[i][5]), value(tr[i][8]), value(tr[i][9])};
  ASSERT_EQ(fr[0][5], "rho1_mean");
  for (std::size_t i = 1; i < fr.size(); ++i)
    fig[{fr[i][0], std::lround(value(fr[i][2]))}] = {value(fr[i][3]), value(fr[i][4]), value(fr[i][5]), value(fr[i][6])};
  ASSERT_EQ(table.size(), 3u);
  ASSERT_EQ(fig.size(), 3u);
  const char* names[] = {"n", "converged_fraction", "rho1_mean", "rho1_sd"};
  for (const auto& [k, v] : table) {
    ASSERT_TRUE(fig.count(k)) << k.first << " " << k.second;
    for (int q = 0; q < 4; ++q) expectSame(v[q], fig[k][q], k.first + " " + std::to_string(k.second) + " cm " + names[q]);
  }
  // Hand-computed: the diverged runs are in n but not in the mean; one run has no SD.
  const auto wave5 = table[{"wave", 5}], wave8 = table[{"wave", 8}], tetra5 = table[{"tetrapod", 5}];
  EXPECT_NEAR(wave5[2], 0.3, 1e-6);
  EXPECT_NEAR(wave8[2], 0.6, 1e-6);
  EXPECT_DOUBLE_EQ(wave8[0], 3);
  EXPECT_TRUE(std::isnan(tetra5[3]));

  // weights.json: the one-run cell's sd is null, and the table loads again.
  const json w = json::parse(weightsJson);
  bool sawNull = false;
  for (const json& c : w["cells"]) sawNull = sawNull || (c["gait"] == "tetrapod" && c["sd"].is_null());
  EXPECT_TRUE(sawNull);
  const amos::app::WeightsTable back = amos::app::WeightsTable::fromJson(w, "weights.json");
  ASSERT_EQ(back.cells.size(), 3u);
  for (const auto& c : back.cells) {
    if (c.gait == "tetrapod") {
      EXPECT_TRUE(std::isnan(c.sd));
    }
  }
}

// An older weights.json (sd 0 for a single run) and the shipped table still load.
TEST(Agreement, OldAndShippedWeightsTablesLoad) {
  const json old = {{"format", "amos-weights-1"}, {"mu", 0.01},
                    {"cells", {{{"h_m", 0.02}, {"c", 0.03}, {"gait", "wave"}, {"n", 1}, {"n_converged", 0}, {"mean", 0.0},
                                {"sd", 0.0}, {"basis", "all"}, {"converged_fraction", 0.0},
                                {"convergence_time_mean_s", nullptr}, {"convergence_time_sd_s", nullptr}}}}};
  const auto t = amos::app::WeightsTable::fromJson(old, "old.json");
  EXPECT_DOUBLE_EQ(t.cells.at(0).sd, 0.0);
  // Before issue 29 a table's convergence times were of rho1's last change; a new one says
  // its times are the declared ones, and writes so.
  EXPECT_EQ(t.convergence_time, amos::app::kLastChangeTimes);
  json now = old;
  now["convergence_time"] = "declared";
  const auto t2 = amos::app::WeightsTable::fromJson(now, "new.json");
  EXPECT_EQ(t2.convergence_time, amos::app::kDeclaredTimes);
  EXPECT_EQ(amos::app::WeightsTable{}.toJson()["convergence_time"], "declared");
  // A table says which harness learned it; before issue 29 there was only the fresh one.
  EXPECT_EQ(t.harness, "fresh");
  now["harness"] = "original";
  EXPECT_EQ(amos::app::WeightsTable::fromJson(now, "new.json").harness, "original");
  now["harness"] = "warm";
  EXPECT_THROW(amos::app::WeightsTable::fromJson(now, "bad.json"), std::runtime_error);
  now["harness"] = "original";
  now["convergence_time"] = "sometime";
  EXPECT_THROW(amos::app::WeightsTable::fromJson(now, "bad.json"), std::runtime_error);
  for (const char* file : {"/learned_weights.json", "/learned_weights_11cm_wave.json"}) {
    const auto shipped = amos::app::loadWeights(std::string(AMOS_DATA_DIR) + file);
    EXPECT_FALSE(shipped.cells.empty()) << file;
    EXPECT_GT(shipped.lookup(0.11, 0.03), 0.0) << file;
  }
}

// A condition of one trial has an undefined SD (records/Stats.h): the energy table says
// "(n = 1)" instead of a dangling "±" or a made-up "± 0".
TEST(Agreement, EnergyTableOfOneTrialShowsNoSd) {
  const json rec = {{"key", "obstacle=carpet/c=0.03/omega=1/rep=0"}, {"experiment", "energy"}, {"kind", "trial"},
                    {"params", {{"obstacle_name", "carpet"}, {"obstacle", "carpet:h=0.11"}, {"gait", "wave"}, {"c", 0.03},
                                {"omega", 1.0}, {"rho1", 0.28}, {"rep", 0}}},
                    {"outcome", "success"}, {"energy_ws", 2171.0}, {"specific_resistance", 38.2}, {"time_s", 41.0},
                    {"mean_power_w", 53.0}};
  const amos::app::ExperimentConfig cfg = amos::app::loadExperiment(amos::app::experimentFilePath("energy"), true);
  std::string md;
  for (const auto& [rel, text] : amos::app::tableFiles(cfg, {rec}))
    if (rel == "tables/energy.md") md = text;
  ASSERT_FALSE(md.empty());
  EXPECT_NE(md.find("2171 (n = 1)"), std::string::npos) << md;
  for (std::size_t at = md.find("±"); at != std::string::npos; at = md.find("±", at + 1)) {
    const std::size_t next = md.find_first_not_of(' ', at + std::string("±").size());
    EXPECT_TRUE(next != std::string::npos && md[next] != '|') << "a dangling ± in\n" << md;
  }
  EXPECT_EQ(md.find("± 0"), std::string::npos) << md;
}

// The run's transfer table reads the trial record (records/TrialRecord.h): the link counters,
// the energy figures, and nothing made up where a field is absent, null or mistyped.
TEST(Agreement, TransferTableReadsTheTrialRecord) {
  const json params = {{"h_m", 0.05}, {"gait", "wave"}, {"c", 0.03}, {"rho1", 0.3}, {"rep", 0}};
  const json ok = {{"key", "h=0.050/c=0.03/rep=0"}, {"experiment", "transfer"}, {"kind", "trial"}, {"params", params},
                   {"outcome", "ended"}, {"distance_m", 0.057}, {"lateral_m", 0.003}, {"time_s", 3.0},
                   {"link", {{"cycles", 81}, {"valid", 80}, {"skipped", 1}, {"bytes_received", 2673}}},
                   {"energy_ws", 163.5}, {"mean_current_a", 11.0}};
  const json odd = {{"key", "h=0.050/c=0.03/rep=1"}, {"experiment", "transfer"}, {"kind", "trial"}, {"params", params},
                    {"outcome", "link-failed"}, {"distance_m", "far"}, {"time_s", 3.0}, {"link", 7},
                    {"energy_ws", nullptr}};
  const amos::app::ExperimentConfig cfg = amos::app::loadExperiment(amos::app::experimentFilePath("transfer"), true);
  std::string csv;
  for (const auto& [rel, text] : amos::app::tableFiles(cfg, {odd, ok}))
    if (rel == "tables/transfer.csv") csv = text;
  EXPECT_EQ(csv,
            "key,outcome,h_m,gait,c,rho1,distance_m,lateral_m,time_s,cycles,valid,skipped,energy_ws,mean_current_a\n"
            "h=0.050/c=0.03/rep=0,ended,0.05,wave,0.03,0.3,0.057,0.003,3,81,80,1,163.5,11\n"
            "h=0.050/c=0.03/rep=1,link-failed,0.05,wave,0.03,0.3,,,3,0,0,0,,\n");
}

// The run's energy table reads a trial's energy under its old spelling too, as the bundle's
// Table 1 always did (one reader of the trial record for both).
TEST(Agreement, EnergyTableReadsTheOldSpelling) {
  const json rec = {{"key", "obstacle=carpet/c=0.03/omega=1/rep=0"}, {"experiment", "energy"}, {"kind", "trial"},
                    {"params", {{"obstacle_name", "carpet"}, {"obstacle", "carpet:h=0.11"}, {"gait", "wave"}, {"c", 0.03},
                                {"omega", 1.0}, {"rho1", 0.28}, {"rep", 0}}},
                    {"outcome", "success"}, {"energy_Ws", 2171.0}, {"reflex_periods", 3}};
  const amos::app::ExperimentConfig cfg = amos::app::loadExperiment(amos::app::experimentFilePath("energy"), true);
  std::string csv;
  for (const auto& [rel, text] : amos::app::tableFiles(cfg, {rec}))
    if (rel == "tables/energy.csv") csv = text;
  EXPECT_NE(csv.find("carpet,\"carpet:h=0.11\",wave,0.03,1,0.28,1,1,1,2171,"), std::string::npos) << csv;
}
