// amos run building blocks in-process: keys, shards, seeds, configuration checks, the
// learned-weights table, the records store.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include "common/DataDir.h"
#include "common/WholeNumber.h"
#include "experiments/Experiment.h"
#include "experiments/ExperimentTables.h"
#include "experiments/ResultsStore.h"
#include "experiments/TrunkTravel.h"
#include "experiments/Weights.h"
#include "model/Description.h"
#include "records/AtomicFile.h"
#include "records/NoFollow.h"

using namespace amos::app;

namespace {

ExperimentConfig fileConfig(const std::string& name, bool quick = false) {
  return loadExperiment(experimentFilePath(name), quick);
}

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("amos_run_unit_" + std::to_string(::getpid()) + "_" + name)).string();
}

}  // namespace

TEST(Experiments, EveryFileAndItsQuickBlockIsValid) {
  for (const std::string& n : experimentNames()) {
    for (bool quick : {false, true}) {
      const ExperimentConfig c = fileConfig(n, quick);
      EXPECT_EQ(c.experiment, n);
      EXPECT_NO_THROW(validate(c)) << n;
      EXPECT_FALSE(makeRuns(c, 0.215).empty()) << n;
    }
  }
}

TEST(Experiments, FullScaleGridsHaveThePaperSizes) {
  EXPECT_EQ(makeRuns(fileConfig("weights"), 0.215).size(), 15u * 6 * 20);
  EXPECT_EQ(makeRuns(fileConfig("heatmap"), 0.215).size(), 15u * 6 * 3 * 20);
  EXPECT_EQ(makeRuns(fileConfig("complex"), 0.215).size(), 5u * 5);
  EXPECT_EQ(makeRuns(fileConfig("energy"), 0.215).size(), 3u * 10 + 10);  // carpet x 3 omegas x 10 + none x 10
  EXPECT_EQ(makeRuns(fileConfig("convergence"), 0.215).size(), 1u);
  const ExperimentConfig c = fileConfig("complex");
  EXPECT_DOUBLE_EQ(c.mu, 0.1);
  EXPECT_DOUBLE_EQ(fileConfig("weights").mu, 0.01);
}

// A run's typed parameters are its record's "params" object, field for field: the fields
// each experiment has, with their JSON types, and nothing else; fromJson reads them back.
TEST(RunParams, JsonIsTheRecordsParamsAndRoundTrips) {
  for (const char* n : {"weights", "heatmap", "complex", "energy", "convergence", "transfer"}) {
    for (const RunSpec& r : makeRuns(fileConfig(n, true), 0.215)) {
      const nlohmann::json j = r.params.toJson();
      EXPECT_EQ(RunParams::fromJson(j).toJson(), j) << n << " " << r.key;
      EXPECT_TRUE(j["seed"].is_number_unsigned()) << n;
      EXPECT_TRUE(j["rep"].is_number_integer()) << n;
      EXPECT_TRUE(j["h_m"].is_number_float()) << n;
      EXPECT_TRUE(j["gait"].is_string() || j["gait"].is_null()) << n;
      EXPECT_EQ(j.contains("mu"), r.kind == "learn") << n;
      EXPECT_EQ(j.contains("omega"), j.contains("config")) << n;
    }
  }
  const auto heat = makeRuns(fileConfig("heatmap"), 0.215);
  const nlohmann::json h = heat.front().params.toJson();
  EXPECT_EQ(h["config"], "learned");
  EXPECT_EQ(h["omega"], 1.0);
  EXPECT_FALSE(h.contains("obstacle_name"));
  const nlohmann::json e = makeRuns(fileConfig("energy"), 0.215).front().params.toJson();
  EXPECT_EQ(e["config"], "omega");
  EXPECT_TRUE(e.contains("obstacle_name"));
}

TEST(Keys, UniqueDeterministicAndReadable) {
  const ExperimentConfig c = fileConfig("heatmap");
  const auto a = makeRuns(c, 0.215), b = makeRuns(c, 0.215);
  std::set<std::string> keys;
  std::set<std::uint64_t> seeds;
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].key, b[i].key);
    EXPECT_EQ(a[i].seed, b[i].seed);
    keys.insert(a[i].key);
    seeds.insert(a[i].seed);
  }
  EXPECT_EQ(keys.size(), a.size());
  EXPECT_GT(seeds.size(), a.size() - 3);  // 31-bit seeds: collisions are possible, but rare
  EXPECT_TRUE(keys.count("h=0.080/c=0.03/config=learned/rep=3"));
  EXPECT_TRUE(keys.count("h=0.150/c=0.18/config=off/rep=19"));
  // the heatmap's step 0.75 m ahead of the front, as in the learning runs
  EXPECT_EQ(a.front().params.obstacle, "step:h=0.01,d=0.75");
  // a template with {d}: the face obstacle_face_m ahead of the trunk centre, d = that - front offset
  ExperimentConfig faced = c;
  faced.obstacle = "step:h={h},d={d}";
  faced.obstacle_face_m = 0.5;
  EXPECT_EQ(makeRuns(faced, 0.215).front().params.obstacle, "step:h=0.01,d=0.285");
  EXPECT_EQ(a.front().params.seed, a.front().seed);
}

TEST(Seeds, DependOnExperimentSeedAndKeyOnly) {
  EXPECT_EQ(runSeed(1, "heatmap", "h=0.080/c=0.03/config=learned/rep=3"),
            runSeed(1, "heatmap", "h=0.080/c=0.03/config=learned/rep=3"));
  EXPECT_NE(runSeed(1, "heatmap", "h=0.080/c=0.03/config=learned/rep=3"),
            runSeed(2, "heatmap", "h=0.080/c=0.03/config=learned/rep=3"));
  EXPECT_NE(runSeed(1, "heatmap", "h=0.080/c=0.03/config=learned/rep=3"),
            runSeed(1, "heatmap", "h=0.080/c=0.03/config=learned/rep=4"));
  // narrowing the grid does not change the seed of a run that stays in it
  ExperimentConfig c = fileConfig("heatmap");
  const auto full = makeRuns(c, 0.215);
  c.heights_m = {0.08};
  c.gaits = {"wave"};
  c.trials = 4;
  for (const RunSpec& r : makeRuns(c, 0.215)) {
    const auto it = std::find_if(full.begin(), full.end(), [&](const RunSpec& f) { return f.key == r.key; });
    ASSERT_NE(it, full.end()) << r.key;
    EXPECT_EQ(it->seed, r.seed);
  }
}

TEST(Shards, DisjointCompleteAndBalanced) {
  const auto runs = makeRuns(fileConfig("heatmap"), 0.215);
  for (int n : {1, 2, 3, 7, 64}) {
    std::multiset<std::string> seen;
    size_t smallest = runs.size(), largest = 0;
    for (int k = 0; k < n; ++k) {
      const auto s = shardOf(runs, k, n);
      smallest = std::min(smallest, s.size());
      largest = std::max(largest, s.size());
      for (const RunSpec& r : s) seen.insert(r.key);
    }
    EXPECT_EQ(seen.size(), runs.size()) << n;
    for (const RunSpec& r : runs) EXPECT_EQ(seen.count(r.key), 1u) << r.key;
    EXPECT_LE(largest - smallest, 1u);
  }
  EXPECT_EQ(parseShard("0/2"), std::make_pair(0, 2));
  EXPECT_EQ(parseShard("6/7"), std::make_pair(6, 7));
  for (const char* bad : {"2/2", "-1/2", "1", "a/b", "1/0", "1/2x", "/2"}) EXPECT_THROW(parseShard(bad), std::invalid_argument) << bad;
}

TEST(Config, BadValuesAreNamed) {
  auto expectError = [](ExperimentConfig c, const std::string& what) {
    try {
      validate(c);
      ADD_FAILURE() << "no error for " << what;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  const ExperimentConfig base = fileConfig("heatmap");
  ExperimentConfig c = base;
  c.heights_m = {8};  // centimetres by mistake
  expectError(c, "metres");
  c = base;
  c.gaits = {"gallop"};
  expectError(c, "gallop");
  c = base;
  c.configs = {"learned", "x5"};
  expectError(c, "x5");
  c = base;
  c.trials = 0;
  expectError(c, "trials");
  c = base;
  c.gaits = {"wave", "0.03"};
  expectError(c, "twice");
  // unknown field in a file
  const std::string p = tempPath("bad.json");
  std::ofstream(p) << R"({"experiment": "heatmap", "heigths_m": [0.02]})";
  try {
    loadExperiment(p, false);
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("heigths_m"), std::string::npos) << e.what();
  }
  std::ofstream(p) << R"({"experiment": "heatmap", "trials": "many"})";
  EXPECT_THROW(loadExperiment(p, false), std::runtime_error);
  std::remove(p.c_str());
}

TEST(Config, HashCoversEveryValueButNotTheWeightsPath) {
  ExperimentConfig a = fileConfig("heatmap"), b = a;
  EXPECT_EQ(a.hash(), b.hash());
  b.weights_file = "/elsewhere/weights.json";
  EXPECT_EQ(a.hash(), b.hash());
  b.weights_fingerprint = "0123";
  EXPECT_NE(a.hash(), b.hash());
  b = a;
  b.time_limit_s = 120;
  EXPECT_NE(a.hash(), b.hash());
  // JSON round trip (the manifest) keeps it
  EXPECT_EQ(ExperimentConfig::fromJson(a.toJson(), "m").hash(), a.hash());
}

// Manifests name the shipped data files as data/REL, not by this checkout's directories, so
// that committed records carry no machine's paths; other files keep the path they were given.
TEST(Manifest, DataFilesAreRecordedRelativeToTheDataDirectory) {
  const std::string dir = amos::dataDir();
  EXPECT_EQ(amos::recordedDataPath(dir + "/amos2.json"), "data/amos2.json");
  EXPECT_EQ(amos::recordedDataPath(dir + "/experiments/../learned_weights.json"), "data/learned_weights.json");
  EXPECT_EQ(amos::recordedDataPath(dir + "/calibration/energy_fit.json"), "data/calibration/energy_fit.json");
  EXPECT_EQ(amos::recordedDataPath("/tmp/my/weights.json"), "/tmp/my/weights.json");
  EXPECT_EQ(amos::recordedDataPath(dir + "/../README.md"), dir + "/../README.md");
  EXPECT_EQ(amos::recordedDataPath(""), "");
  EXPECT_EQ(amos::recordedDataPath(dir), "data");
  // In a data directory of one's own ($AMOS_DATA_DIR), a file that is a symlink to elsewhere
  // is still named by where it is.
  const std::string own = tempPath("own_data");
  std::filesystem::create_directories(own);
  const std::string link = own + "/amos2.json";
  std::filesystem::remove(link);
  std::filesystem::create_symlink(dir + "/amos2.json", link);
  const char* before = std::getenv("AMOS_DATA_DIR");
  const std::string saved = before ? before : "";
  setenv("AMOS_DATA_DIR", own.c_str(), 1);
  EXPECT_EQ(amos::recordedDataPath(link), "data/amos2.json");
  EXPECT_EQ(amos::recordedDataPath(dir + "/amos2.json"), dir + "/amos2.json");  // not the data directory now
  if (before) setenv("AMOS_DATA_DIR", saved.c_str(), 1); else unsetenv("AMOS_DATA_DIR");
  std::filesystem::remove_all(own);
}

TEST(Config, RelativeWeightsFileIsBesideTheExperimentFile) {
  const std::string dir = tempPath("wdir");
  std::filesystem::create_directories(dir + "/experiments");
  const std::string p = dir + "/experiments/energy.json";
  std::ofstream(p) << R"({"experiment": "energy", "weights_file": "../table.json"})";
  EXPECT_EQ(loadExperiment(p, false).weights_file, dir + "/table.json");
  std::ofstream(p) << R"({"experiment": "energy", "weights_file": "/abs/table.json"})";
  EXPECT_EQ(loadExperiment(p, false).weights_file, "/abs/table.json");
  // The shipped experiment 6 names a table that exists and has the (11 cm, wave) cell.
  const ExperimentConfig e = fileConfig("energy");
  ASSERT_FALSE(e.weights_file.empty());
  const WeightsTable t = loadWeights(e.weights_file);
  const double rho1 = t.lookup(0.11, 0.03);
  EXPECT_GT(rho1, 0.05);
  EXPECT_LT(rho1, 2.0);
  EXPECT_EQ(fileConfig("energy_carpet_sweep").weights_file, e.weights_file);
  std::filesystem::remove_all(dir);
}

TEST(Weights, SaysWhenALookupLiesOutsideTheCells) {
  WeightsTable t;
  for (double h : {0.05, 0.11}) {
    WeightsCell c;
    c.h_m = h, c.c = 0.03, c.mean = 0.2;
    t.cells.push_back(c);
  }
  EXPECT_EQ(t.outsideCells(0.11, 0.03), "");
  EXPECT_EQ(t.outsideCells(0.08, 0.03), "");
  EXPECT_EQ(t.outsideCells(0.15, 0.03), "outside the table's cells, h 0.05..0.11 m, c 0.03..0.03");
  EXPECT_NE(t.outsideCells(0.08, 0.18), "");
  // No obstacle: no climb to match, no cell needed (below the table's h range and beyond its c's).
  EXPECT_EQ(t.outsideCells(0.0, 0.18), "");
  EXPECT_EQ(WeightsTable().outsideCells(0.0, 0.03), "");
  EXPECT_EQ(WeightsTable().outsideCells(0.05, 0.03), "the table has no cells");
  // A grid being filled: every gait at 5 cm, wave alone at 11 cm. Inside the table's ranges,
  // a c that a row around h lacks is named, as the lookup clamps it to that row's wave cell.
  WeightsCell fast;
  fast.h_m = 0.05, fast.c = 0.18, fast.mean = 0.0;
  t.cells.push_back(fast);
  EXPECT_EQ(t.outsideCells(0.05, 0.18), "");
  EXPECT_EQ(t.outsideCells(0.05, 0.10), "");
  EXPECT_EQ(t.outsideCells(0.11, 0.03), "");
  EXPECT_EQ(t.outsideCells(0.08, 0.03), "");
  EXPECT_EQ(t.outsideCells(0.11, 0.18), "the table's row h = 0.11 m holds c 0.03..0.03 only");
  EXPECT_EQ(t.outsideCells(0.08, 0.18), "the table's row h = 0.11 m holds c 0.03..0.03 only");
  EXPECT_EQ(t.outsideCells(0.15, 0.18), "outside the table's cells, h 0.05..0.11 m, c 0.03..0.18");
  // A row half filled: 5 cm holds 0.03, 0.06 and 0.18; 11 cm holds 0.03 and 0.18. Between
  // 0.03 and 0.18 the 11 cm row interpolates across the 0.06 it lacks: named; beyond 0.06
  // (no c of the table between the row's 0.03 and 0.18 but 0.06) too.
  WeightsCell mid;
  mid.h_m = 0.05, mid.c = 0.06, mid.mean = 0.1;
  t.cells.push_back(mid);
  WeightsCell fast11;
  fast11.h_m = 0.11, fast11.c = 0.18, fast11.mean = 0.9;
  t.cells.push_back(fast11);
  const std::string gap = "the table's row h = 0.11 m lacks c 0.06 (it interpolates between c 0.03 and 0.18)";
  EXPECT_EQ(t.outsideCells(0.05, 0.06), "");
  EXPECT_EQ(t.outsideCells(0.05, 0.12), "");
  EXPECT_EQ(t.outsideCells(0.11, 0.06), gap);
  EXPECT_EQ(t.outsideCells(0.11, 0.045), gap);
  EXPECT_EQ(t.outsideCells(0.08, 0.12), gap);
  EXPECT_EQ(t.outsideCells(0.11, 0.18), "");
  EXPECT_EQ(t.outsideCells(0.11, 0.03), "");
  // Over a grid: distinct points with h > 0 only, the first uncovered one named.
  const WeightsTable::Coverage cov =
      t.coverage({{0.0, 0.06}, {0.05, 0.06}, {0.11, 0.06}, {0.11, 0.06}, {0.11, 0.12}, {0.11, 0.18}});
  EXPECT_EQ(cov.points, 4u);
  EXPECT_EQ(cov.uncovered, 2u);
  EXPECT_EQ(cov.first, "h = 0.11 m, c = 0.06: " + gap);
}

TEST(Weights, InterpolatesLinearlyInHAndCAndClampsOutside) {
  WeightsTable t;
  auto cell = [](double h, double c, double mean) {
    WeightsCell x;
    x.h_m = h, x.c = c, x.mean = mean, x.n = 1;
    return x;
  };
  t.cells = {cell(0.02, 0.03, 0.1), cell(0.02, 0.09, 0.3), cell(0.08, 0.03, 0.4), cell(0.08, 0.09, 0.8)};
  EXPECT_NEAR(t.lookup(0.02, 0.03), 0.1, 1e-12);
  EXPECT_NEAR(t.lookup(0.02, 0.06), 0.2, 1e-12);
  EXPECT_NEAR(t.lookup(0.05, 0.03), 0.25, 1e-12);
  EXPECT_NEAR(t.lookup(0.05, 0.06), 0.5 * (0.2 + 0.6), 1e-12);
  EXPECT_NEAR(t.lookup(0.00, 0.03), 0.1, 1e-12);   // below the grid: nearest height
  EXPECT_NEAR(t.lookup(0.15, 0.18), 0.8, 1e-12);   // above both: the corner
  EXPECT_NEAR(t.lookup(0.08, 0.01), 0.4, 1e-12);
  // an irregular grid: a row with one cell is constant in c
  t.cells.push_back(cell(0.11, 0.06, 1.0));
  EXPECT_NEAR(t.lookup(0.11, 0.18), 1.0, 1e-12);
  EXPECT_NEAR(t.lookup(0.095, 0.03), 0.5 * (0.4 + 1.0), 1e-12);

  const std::string p = tempPath("w.json");
  saveWeights(p, t);
  const WeightsTable back = loadWeights(p);
  EXPECT_EQ(back.cells.size(), t.cells.size());
  EXPECT_NEAR(back.lookup(0.05, 0.06), t.lookup(0.05, 0.06), 1e-15);
  std::ofstream(p) << R"({"format": "amos-weights-1", "mu": 0.01, "cells": [{"h_m": 0.02, "c": 0.5, "mean": 0.1}]})";
  EXPECT_THROW(loadWeights(p), std::runtime_error);
  std::ofstream(p) << R"({"format": "other", "mu": 0.01, "cells": []})";
  EXPECT_THROW(loadWeights(p), std::runtime_error);
  std::remove(p.c_str());
  EXPECT_THROW(WeightsTable{}.lookup(0.1, 0.1), std::runtime_error);
}

TEST(Weights, ObstacleHeights) {
  EXPECT_DOUBLE_EQ(obstacleHeight("step:h=0.08,d=0.5"), 0.08);
  EXPECT_DOUBLE_EQ(obstacleHeight("ramp:h=0.11,length=0.3,d=0.5"), 0.11);
  EXPECT_DOUBLE_EQ(obstacleHeight("hetero:left=0.05,right=0.08"), 0.08);
  EXPECT_DOUBLE_EQ(obstacleHeight("stairs:h=0.06,lengths=0.1/0.2"), 0.06);
  EXPECT_DOUBLE_EQ(obstacleHeight("none"), 0.0);
}

TEST(Weights, TableFromLearningRecords) {
  ExperimentConfig c = fileConfig("weights");
  c.heights_m = {0.04};
  c.gaits = {"wave"};
  std::vector<nlohmann::json> recs;
  auto rec = [](int rep, const char* outcome, double rho, double t) {
    return nlohmann::json{{"key", "h=0.040/c=0.03/rep=" + std::to_string(rep)},
                          {"params", {{"h_m", 0.04}, {"c", 0.03}, {"gait", "wave"}}},
                          {"outcome", outcome},
                          {"rho1", rho},
                          {"convergence_time_s", t},
                          {"rho1_last_change_s", t > 0 ? nlohmann::json(t / 2) : nlohmann::json(nullptr)}};
  };
  recs = {rec(0, "converged", 0.1, 100), rec(1, "converged", 0.3, 300), rec(2, "not-converged", 5, 0), rec(3, "diverged", 9, 0)};
  const WeightsTable t = weightsFromRecords(c, recs);
  ASSERT_EQ(t.cells.size(), 1u);
  EXPECT_EQ(t.cells[0].n, 4);
  EXPECT_EQ(t.cells[0].n_converged, 2);
  EXPECT_NEAR(t.cells[0].mean, 0.2, 1e-12);
  EXPECT_NEAR(t.cells[0].sd, std::sqrt(0.02), 1e-12);
  EXPECT_NEAR(t.cells[0].converged_fraction, 0.5, 1e-12);
  EXPECT_NEAR(*t.cells[0].convergence_time_mean_s, 200, 1e-9);
  EXPECT_EQ(t.cells[0].gait, "wave");
}

TEST(Records, PartialLastLineIsSkippedAndCutOff) {
  const std::string p = tempPath("records.jsonl");
  std::remove(p.c_str());
  {
    RecordWriter w(p);
    w.append({{"key", "a"}, {"x", 1}});
    w.append({{"key", "b"}, {"x", 2}});
  }
  { std::ofstream(p, std::ios::app) << R"({"key": "c", "x")"; }  // killed mid-write
  RecordsFile r = readRecords(p, false);
  EXPECT_EQ(r.records.size(), 2u);
  EXPECT_TRUE(r.had_partial_line);
  r = readRecords(p, true);
  EXPECT_TRUE(r.had_partial_line);
  r = readRecords(p, false);
  EXPECT_FALSE(r.had_partial_line);
  EXPECT_EQ(r.records.size(), 2u);
  {
    RecordWriter w(p);
    w.append({{"key", "a"}, {"x", 3}});
  }
  r = readRecords(p, false);
  ASSERT_EQ(r.duplicates.size(), 1u);
  EXPECT_EQ(r.duplicates[0], "a");
  { std::ofstream(p, std::ios::app) << "not json\n"; }
  EXPECT_THROW(readRecords(p, false), std::runtime_error);
  std::remove(p.c_str());
}

// Damaged files found while fuzzing the readers (tests/fuzz/regressions has the inputs).
namespace {
std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string p = tempPath(name);
  std::ofstream(p) << text;
  return p;
}
}  // namespace

TEST(Records, DamagedRecordsAreNamedOrLeftOutOfTheTables) {
  const std::string p = writeTemp("damaged.jsonl", "{\"key\": \"a\", \"params\": 5}\n");
  EXPECT_NE(errorOf([&] { readRecords(p, false); }).find(p + ":1: \"params\" must be an object"), std::string::npos);
  writeTemp("damaged.jsonl", "{\"key\": \"a\", \"outcome\": 1}\n");
  EXPECT_NE(errorOf([&] { readRecords(p, false); }).find(p + ":1: \"outcome\""), std::string::npos);
  // Fields of other types, or absent params: empty table cells, no exception.
  writeTemp("damaged.jsonl",
            "{\"key\": \"h=0.050/c=0.03/rep=0\", \"params\": {\"h_m\": \"high\", \"gait\": [1]}, \"trials\": 1e300, "
            "\"converged\": \"yes\", \"rho1\": \"x\"}\n{\"key\": \"h=0.050/c=0.03/rep=1\", \"outcome\": \"converged\"}\n");
  const RecordsFile rf = readRecords(p, false);
  ExperimentConfig cfg = loadExperiment(experimentFilePath("weights"), true);
  EXPECT_NO_THROW(tableFiles(cfg, rf.records));
  // A rho1 no learned-weights table may hold is refused, naming the cell.
  writeTemp("damaged.jsonl", "{\"key\": \"h=0.050/c=0.03/rep=0\", \"params\": {\"h_m\": 0.05, \"c\": 0.03}, "
                             "\"outcome\": \"converged\", \"rho1\": 1e308}\n");
  EXPECT_NE(errorOf([&] { tableFiles(cfg, readRecords(p, false).records); }).find("records of h=0.050/c=0.03"),
            std::string::npos);
  std::remove(p.c_str());
}

TEST(Manifest, FieldsAreCheckedAndNamed) {
  const std::string p = writeTemp("manifest.json", R"({"experiment": "weights", "config": {}})");
  EXPECT_NE(errorOf([&] { readManifest(p); }).find(p + ": config_hash"), std::string::npos);
  writeTemp("manifest.json", R"({"experiment": "weights", "config_hash": "x", "config": {}, "started": null})");
  EXPECT_NE(errorOf([&] { readManifest(p); }).find(p + ": started"), std::string::npos);
  writeTemp("manifest.json", R"({"experiment": "weights", "config_hash": "x", "config": {}, "shard": null})");
  EXPECT_NO_THROW(readManifest(p));
  std::remove(p.c_str());
}

TEST(Experiments, NumbersBeyondTheirTypeAreNamed) {
  const std::string p = writeTemp("exp.json", R"({"experiment": "weights", "trials": 1e300})");
  EXPECT_NE(errorOf([&] { loadExperiment(p, false); }).find(p + ".trials: "), std::string::npos);
  writeTemp("exp.json", R"({"experiment": "weights", "seed": -1})");
  EXPECT_NE(errorOf([&] { loadExperiment(p, false); }).find(p + ".seed: "), std::string::npos);
  std::remove(p.c_str());
}

TEST(Weights, CountsMustBeWholeNumbers) {
  const std::string p =
      writeTemp("w.json", R"({"format": "amos-weights-1", "mu": 0.01, "cells": [{"h_m": 0.05, "c": 0.03, "mean": 0.1, "n": 1e300}]})");
  EXPECT_NE(errorOf([&] { loadWeights(p); }).find("cells[0].n: "), std::string::npos);
  std::remove(p.c_str());
}

// Issue 33, class 14: a cell must hold together (gait and c, counts, fraction, spreads); the
// committed tables do.
TEST(Weights, CellsThatContradictThemselvesAreRefused) {
  const std::string ok = R"("h_m": 0.05, "c": 0.03, "mean": 0.1)";
  const std::pair<std::string, std::string> cases[] = {
      {R"("gait": "tetrapod")", "cells[0].gait: \"tetrapod\" is c = 0.06, but the cell's c is 0.03"},
      {R"("gait": "gallop")", "cells[0].gait: unknown gait \"gallop\""},
      {R"("gait": 3)", "cells[0].gait: expected a string"},
      {R"("n": 5, "n_converged": 6)", "cells[0].n_converged: 6 converged runs of n = 5 (at most n)"},
      {R"("n_converged": 1)", "cells[0].n_converged: 1 converged runs of n = 0"},
      {R"("n": 5, "n_converged": 5, "converged_fraction": 0.4)", "cells[0].converged_fraction: 0.4 is not n_converged/n = 5/5"},
      {R"("converged_fraction": 1.5)", "cells[0].converged_fraction: must be in [0, 1]"},
      {R"("sd": -0.1)", "cells[0].sd: must be >= 0"},
      {R"("basis": "some")", "cells[0].basis: must be \"converged\" or \"all\""},
      {R"("convergence_time_mean_s": -5)", "cells[0].convergence_time_mean_s: must be in [0, 1e9] s"},
      {R"("convergence_time_sd_s": "long")", "cells[0].convergence_time_sd_s: expected a number"},
  };
  const std::string p = writeTemp("w.json", "");
  for (const auto& [extra, message] : cases) {
    writeTemp("w.json", R"({"format": "amos-weights-1", "mu": 0.01, "cells": [{)" + ok + ", " + extra + "}]}");
    const std::string e = errorOf([&] { loadWeights(p); });
    EXPECT_NE(e.find(p + ": " + message), std::string::npos) << extra << ": " << e;
  }
  writeTemp("w.json", R"({"format": "amos-weights-1", "mu": 1e300, "cells": [{)" + ok + "}]}");
  EXPECT_NE(errorOf([&] { loadWeights(p); }).find("mu: must be in [0, 10]"), std::string::npos);
  // A custom c has no gait; a named gait at its own c, with counts that agree, is fine.
  writeTemp("w.json", R"({"format": "amos-weights-1", "mu": 0.01, "cells": [{"h_m": 0.05, "c": 0.1, "mean": 0.1, "gait": ""},
      {"h_m": 0.05, "c": 0.18, "mean": 0.1, "gait": "fast-tripod", "n": 4, "n_converged": 3, "converged_fraction": 0.75}]})");
  EXPECT_EQ(errorOf([&] { loadWeights(p); }), "");
  for (const char* f : {"learned_weights.json", "learned_weights_11cm_wave.json"})
    EXPECT_EQ(errorOf([&] { loadWeights(amos::dataDir() + "/" + f); }), "") << f;
  std::remove(p.c_str());
}

// Issue 33, class 14: the quick block is read without --quick too (an unknown key or a
// wrong type in it is found at once); a "quick" inside it is unknown.
TEST(Experiments, TheQuickBlockIsCheckedWithoutQuick) {
  const std::string base = R"("experiment": "weights", "heights_m": [0.05], "gaits": ["wave"], "obstacle": "step:h={h}")";
  const std::string p = writeTemp("exp.json", "{" + base + R"(, "quick": {"trails": 1}})");
  EXPECT_NE(errorOf([&] { loadExperiment(p, false); }).find(p + ".quick: unknown field 'trails'"), std::string::npos);
  EXPECT_NE(errorOf([&] { loadExperiment(p, true); }).find(p + ".quick: unknown field 'trails'"), std::string::npos);
  writeTemp("exp.json", "{" + base + R"(, "quick": {"quick": {"trials": 1}}})");
  EXPECT_NE(errorOf([&] { loadExperiment(p, false); }).find(p + ".quick: unknown field 'quick'"), std::string::npos);
  writeTemp("exp.json", "{" + base + R"(, "trials": 7, "quick": {"trials": 2}})");
  EXPECT_EQ(loadExperiment(p, false).trials, 7);  // read, not applied
  EXPECT_EQ(loadExperiment(p, true).trials, 2);
  for (const std::string& name : experimentNames()) EXPECT_EQ(errorOf([&] { loadExperiment(experimentFilePath(name), false); }), "") << name;
  std::remove(p.c_str());
}

// Issue 33, class 15: 20.0 is the whole number 20 (a JSON writer may make any number a
// double); 20.5, 1e300 and -1.0 for a seed are still refused, naming the field.
TEST(Experiments, WholeNumbersWrittenAsDoublesAreWholeNumbers) {
  const std::string base = R"("experiment": "weights", "heights_m": [0.05], "gaits": ["wave"], "obstacle": "step:h={h}")";
  const std::string p = writeTemp("exp.json", "{" + base + R"(, "trials": 20.0, "seed": 7.0})");
  const ExperimentConfig c = loadExperiment(p, false);
  EXPECT_EQ(c.trials, 20);
  EXPECT_EQ(c.seed, 7u);
  writeTemp("exp.json", "{" + base + R"(, "trials": 20, "seed": 7})");
  EXPECT_EQ(loadExperiment(p, false).hash(), c.hash());  // the same configuration
  for (const auto& [field, text] : {std::pair<const char*, const char*>{"trials", R"("trials": 20.5)"},
                                    {"trials", R"("trials": 1e300)"},
                                    {"seed", R"("seed": -1.0)"},
                                    {"seed", R"("seed": 1.5)"}}) {
    writeTemp("exp.json", "{" + base + ", " + text + "}");
    EXPECT_NE(errorOf([&] { loadExperiment(p, false); }).find(p + "." + field + ": "), std::string::npos) << text;
  }
  EXPECT_EQ(amos::wholeNumber(nlohmann::json(20.0)), 20);
  EXPECT_EQ(amos::wholeNumber(nlohmann::json(-3.0)), -3);
  EXPECT_FALSE(amos::wholeNumber(nlohmann::json(20.5)));
  EXPECT_FALSE(amos::wholeNumber(nlohmann::json(1e300)));
  EXPECT_FALSE(amos::wholeNumber(nlohmann::json("20")));
  EXPECT_FALSE(amos::wholeUnsignedNumber(nlohmann::json(-1.0)));
  std::remove(p.c_str());
}

// Issue 16, class 3: every reader caps what it reads, naming the file and the limit; a
// sparse file over the limit is refused without being read.
TEST(Readers, FilesOverTheirLimitAreTooLarge) {
  const std::string big = tempPath("big");
  std::ofstream(big) << "";
  ASSERT_EQ(::truncate(big.c_str(), 2ll << 30), 0);  // 2 GiB, sparse
  const std::string records = errorOf([&] { readRecords(big, false); });
  EXPECT_NE(records.find(big + ": too large (more than 1 GiB, the limit for this file)"), std::string::npos) << records;
  for (const auto& [what, read] : std::vector<std::pair<std::string, std::function<void()>>>{
           {"manifest", [&] { readManifest(big); }},
           {"experiment", [&] { loadExperiment(big, false); }},
           {"weights", [&] { loadWeights(big); }},
           {"description", [&] { amos::model::loadDescription(big); }}}) {
    const std::string e = errorOf(read);
    EXPECT_NE(e.find(big + ": too large (more than 16 MiB"), std::string::npos) << what << ": " << e;
  }
  // Not a regular file: /dev/zero is read up to the limit only.
  EXPECT_NE(errorOf([&] { readManifest("/dev/zero"); }).find("/dev/zero: too large (more than 16 MiB"), std::string::npos);
  // records.jsonl must be a regular file (/dev/null would read as no records).
  EXPECT_NE(errorOf([&] { readRecords("/dev/null", false); }).find("/dev/null: not a regular file"), std::string::npos);
  std::remove(big.c_str());
}

// Issue 16, classes 3 and 5: the grid's size is checked before it is built, and a height
// sweep must reach the obstacle.
TEST(Config, GridSizeAndHeightTemplateAreChecked) {
  ExperimentConfig c = fileConfig("heatmap");
  c.trials = 100000;
  try {
    validate(c);
    ADD_FAILURE() << "a grid of 27 million runs was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("15 heights x 6 gaits x 3 configs x 100000 trials = 2.7e+07 runs, more than "
                                         "the limit of 1e+06"),
              std::string::npos)
        << e.what();
  }
  c.trials = 1000000 / (15 * 6 * 3);  // just under the limit
  EXPECT_NO_THROW(validate(c));
  c = fileConfig("energy");  // per obstacle: its own omegas or the experiment's
  c.omegas = {0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100};
  c.trials = 100000;
  EXPECT_THROW(validate(c), std::invalid_argument);
  c = fileConfig("weights");
  c.obstacle = "step:h=0.15,d={d}";
  try {
    validate(c);
    ADD_FAILURE() << "a height sweep over a fixed obstacle was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("obstacle: 'step:h=0.15,d={d}' has no {h}"), std::string::npos) << e.what();
  }
}

// Experiment 5's judge: the goal distance reached, and the largest sideways offset until then.
TEST(TrunkTravel, GoalAndLaneFromTheEmulatorsLog) {
  const std::string p = tempPath("emulator.csv");
  std::ofstream(p) << "request,x_m,y_m,z_m\n1,0.10,0.20,0.1\n2,0.60,0.50,0.1\n3,1.35,0.10,0.2\n4,2.00,-1.80,0.2\n";
  TrunkTravel t = trunkTravel(p, 1.2);
  EXPECT_TRUE(t.reached);
  EXPECT_NEAR(t.distance_m, 1.90, 1e-12);
  EXPECT_NEAR(t.lateral_m, -2.00, 1e-12);
  EXPECT_NEAR(t.max_lateral_m, 0.30, 1e-12);  // until the goal: the later 2 m sideways do not count
  t = trunkTravel(p, 5.0);
  EXPECT_FALSE(t.reached);
  EXPECT_NEAR(t.max_lateral_m, 2.00, 1e-12);  // never reached: over the whole log
  std::ofstream(p) << "request,x_m\n1,0.1\n";
  EXPECT_THROW(trunkTravel(p, 1.2), std::runtime_error);
  // Errors name the file and line.
  const auto errorOf = [&](const std::string& text) {
    std::ofstream(p) << text;
    try {
      trunkTravel(p, 1.2);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(errorOf("request,x_m,y_m\n1,0.1,0.0\n2,0.2,abc\n"), p + ":3: column y_m: 'abc' is not a number");
  EXPECT_EQ(errorOf("request,x_m,y_m\n1,0.1,0.0\n2,nan,0.1\n"), p + ":3: x_m or y_m is not a finite number");
  EXPECT_EQ(errorOf("request,x_m,y_m\n1,0.1\n"), p + ":2: 2 fields, the header has 3");
  EXPECT_EQ(errorOf("request,x_m,y_m\n"), p + ": the emulator logged no request");
  EXPECT_EQ(errorOf("request,y_m\n1,0.1\n"), p + ":1: missing column x_m");
  // A last line cut off by a killed emulator is left out, not misread.
  std::ofstream(p) << "request,x_m,y_m\n1,0.0,0.0\n2,1.3,0.1\n3,0.";
  t = trunkTravel(p, 1.2);
  EXPECT_TRUE(t.reached);
  EXPECT_NEAR(t.distance_m, 1.3, 1e-12);
  std::filesystem::remove(p);
}

// Outputs are never written through a link (issue 33, class 2): each way amos creates an
// output refuses one, dangling or not, naming it, and leaves what it points to alone.
TEST(NoFollow, EveryWayOfWritingRefusesALinkAndLeavesItsTarget) {
  namespace fs = std::filesystem;
  namespace rec = amos::records;
  const std::string d = tempPath("nofollow");
  fs::remove_all(d);
  fs::create_directories(d + "/root/real");
  const std::string victim = d + "/victim";
  std::ofstream(victim) << "kept\n";
  fs::create_symlink(victim, d + "/root/file");
  fs::create_symlink(d + "/nowhere", d + "/root/dangling");
  fs::create_symlink(d, d + "/root/dir");
  auto refused = [&](const std::function<void()>& f, const std::string& path) {
    try {
      f();
      ADD_FAILURE() << "accepted " << path;
    } catch (const rec::LinkRefused& e) {
      EXPECT_NE(std::string(e.what()).find(path + ": is a symbolic link"), std::string::npos) << e.what();
    }
  };
  for (const std::string l : {"file", "dangling"}) {
    const std::string p = d + "/root/" + l;
    refused([&] { rec::writeFileAtomic(p, "x"); }, p);
    refused([&] { rec::PartFile f(p); }, p);
    refused([&] { rec::openNoFollow(p, O_WRONLY | O_CREAT); }, p);
    refused([&] { std::ofstream s; rec::openOutput(s, p); }, p);
    refused([&] { RecordWriter w(p); }, p);
    refused([&] { readRecords(p, true); }, p);
  }
  refused([&] { rec::makeDirectoriesInside(d + "/root", "dir/series/x"); }, d + "/root/dir");
  EXPECT_THROW(rec::makeDirectoriesInside(d + "/root", "real/../../x"), std::runtime_error);
  EXPECT_FALSE(fs::exists(d + "/nowhere"));
  EXPECT_FALSE(fs::exists(d + "/series"));
  std::ifstream in(victim);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "kept\n");
  // the user's own directory may be a link; what is made inside it is real
  EXPECT_NO_THROW(rec::makeDirectoriesInside(d + "/root/dir/root/real", "series/a"));
  EXPECT_TRUE(fs::is_directory(d + "/root/real/series/a"));
  fs::remove_all(d);
}
