// amos report counts each run once (reports/RunDedup.h, docs/reports.md): the same
// directory twice, a merged directory with one of its shards, conflicting records of one
// run, records.jsonl that is not a file, a report bundle given as an input; and a
// directory that names its inputs in report_inputs.json (reports/InputList.h).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "reports/InputList.h"
#include "reports/Inputs.h"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace amos::reports;

namespace {

struct Scratch {
  fs::path path;
  Scratch() {
    std::string t = (fs::temp_directory_path() / "amos-dedup-test-XXXXXX").string();
    path = mkdtemp(t.data());
  }
  ~Scratch() { fs::remove_all(path); }
};

json record(const std::string& key, double rho1) {
  return {{"key", key}, {"experiment", "weights"}, {"kind", "learn"}, {"rho1", rho1},
          {"params", {{"h_m", 0.05}, {"c", 0.03}, {"gait", "wave"}}}};
}

// A results directory with these records (one line each) and a manifest.
fs::path resultsDir(const fs::path& root, const std::string& name, const std::vector<json>& records) {
  const fs::path d = root / name;
  fs::create_directories(d);
  std::ofstream(d / "manifest.json") << json{{"experiment", "weights"}, {"config_hash", "x"}}.dump();
  std::ofstream out(d / "records.jsonl");
  for (const json& r : records) out << r.dump() << "\n";
  return d;
}

size_t recordCount(const Inputs& in) {
  size_t n = 0;
  for (const ResultsDir& r : in.results) n += r.records.size();
  return n;
}

std::string errorOf(const std::vector<std::string>& paths) {
  try {
    readInputs(paths);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RunDedup, SameDirectoryTwiceIsReadOnce) {
  Scratch s;
  const fs::path a = resultsDir(s.path, "a", {record("k0", 0.1), record("k1", 0.2)});
  const Inputs in = readInputs({a.string(), (s.path / "." / "a").string() + "/"});
  EXPECT_EQ(in.results.size(), 1u);
  EXPECT_EQ(recordCount(in), 2u);
  ASSERT_EQ(in.notes.size(), 1u);
  EXPECT_NE(in.notes[0].find("the same directory as " + a.string() + "; read once"), std::string::npos) << in.notes[0];
}

TEST(RunDedup, MergedDirectoryAndItsShardCountEachRunOnce) {
  Scratch s;
  const fs::path shard0 = resultsDir(s.path, "shard-0", {record("k0", 0.1), record("k2", 0.3)});
  const fs::path shard1 = resultsDir(s.path, "shard-1", {record("k1", 0.2)});
  const fs::path merged = resultsDir(s.path, "merged", {record("k0", 0.1), record("k1", 0.2), record("k2", 0.3)});
  // As `amos report RESULTS/*` lists them: merged before shard-*.
  const Inputs in = readInputs({merged.string(), shard0.string(), shard1.string()});
  EXPECT_EQ(recordCount(in), 3u);
  EXPECT_EQ(in.results[0].records.size(), 3u);
  EXPECT_TRUE(in.results[1].records.empty());
  ASSERT_EQ(in.notes.size(), 2u);
  EXPECT_NE(in.notes[0].find(shard0.string() + ": 2 records are also in " + (merged / "records.jsonl").string()),
            std::string::npos)
      << in.notes[0];
  // Different experiments may share keys: not duplicates.
  json other = record("k0", 0.1);
  other["experiment"] = "convergence";
  const fs::path conv = resultsDir(s.path, "conv", {other});
  EXPECT_EQ(recordCount(readInputs({merged.string(), conv.string()})), 4u);
}

TEST(RunDedup, ConflictingRecordsOfOneRunAreAnErrorNamingBothFiles) {
  Scratch s;
  const fs::path a = resultsDir(s.path, "a", {record("k0", 0.1)});
  const fs::path b = resultsDir(s.path, "b", {record("k1", 0.2), record("k0", 0.7)});
  const std::string e = errorOf({a.string(), b.string()});
  EXPECT_NE(e.find((b / "records.jsonl").string() + ":2: run 'k0' of experiment weights is recorded differently in " +
                   (a / "records.jsonl").string() + ":1"),
            std::string::npos)
      << e;
}

TEST(RunDedup, ARunComputedTwiceCountsOnceWhateverItsTimings) {
  Scratch s;
  json first = record("k0", 0.1), again = record("k0", 0.1);
  first["wall_s"] = 391.8, first["cpu_s"] = 240.2;
  again["wall_s"] = 1200.5, again["cpu_s"] = 310.0;  // the same run in another session
  const fs::path a = resultsDir(s.path, "a", {first});
  const fs::path b = resultsDir(s.path, "b", {again, record("k1", 0.2)});
  const Inputs in = readInputs({a.string(), b.string()});
  EXPECT_EQ(recordCount(in), 2u);
  ASSERT_EQ(in.results[0].records.size(), 1u);
  EXPECT_EQ(in.results[0].records[0].j["wall_s"], 391.8);  // the first one read is kept
  ASSERT_EQ(in.notes.size(), 1u);
  EXPECT_NE(in.notes[0].find(b.string() + ": 1 record is also in " + (a / "records.jsonl").string()), std::string::npos)
      << in.notes[0];
}

TEST(RunDedup, RepeatedKeyInOneFileCountsTheFirst) {
  Scratch s;
  const fs::path a = resultsDir(s.path, "a", {record("k0", 0.1), record("k0", 0.9)});
  const Inputs in = readInputs({a.string()});
  ASSERT_EQ(recordCount(in), 1u);
  EXPECT_EQ(in.results[0].records[0].j["rho1"], 0.1);
  ASSERT_EQ(in.notes.size(), 1u);
}

TEST(RunDedup, RecordsThatAreNotAFileAreAnError) {
  Scratch s;
  const fs::path a = s.path / "a";
  fs::create_directories(a / "records.jsonl");
  std::ofstream(a / "manifest.json") << json{{"experiment", "weights"}}.dump();
  EXPECT_NE(errorOf({a.string()}).find((a / "records.jsonl").string() + ": not a regular file"), std::string::npos);
  const fs::path dev = s.path / "dev";
  fs::create_directories(dev);
  fs::create_symlink("/dev/null", dev / "records.jsonl");  // no manifest: recognised by records.jsonl alone
  EXPECT_NE(errorOf({dev.string()}).find("records.jsonl: not a regular file"), std::string::npos);
}

TEST(RunDedup, ReportBundleIsNotAnInput) {
  Scratch s;
  const fs::path b = s.path / "bundle";
  fs::create_directories(b);
  std::ofstream(b / "manifest.json") << json{{"format", "amos-report-1"}}.dump();
  EXPECT_NE(errorOf({b.string()}).find(b.string() + ": is a report bundle"), std::string::npos);
}

// results/study's layout: a directory naming the subdirectories that make its bundle.
TEST(InputList, DirectoryNamingItsInputsStandsForThemInItsOrder) {
  Scratch s;
  resultsDir(s.path, "weights", {record("k0", 0.1)});
  resultsDir(s.path, "energy", {record("k1", 0.2)});
  resultsDir(s.path, "weights_wave", {record("k0", 0.5)});  // a sub-grid the list leaves out
  std::ofstream(s.path / "report_inputs.json") << json{{"_note", "the study"}, {"inputs", {"weights", "energy"}}}.dump();
  const std::string top = s.path.string();
  const std::vector<std::string> want = {top + "/weights", top + "/energy"};
  EXPECT_EQ(expandInputLists({top}), want);
  EXPECT_EQ(expandInputLists({top + "/"}), want);  // spelled as the explicit command spells them
  std::ofstream(s.path / "report_inputs.json") << json{{"inputs", {"weights/", "energy"}}}.dump();
  EXPECT_EQ(expandInputLists({top}), want);
  const fs::path other = resultsDir(s.path, "other", {record("k2", 0.3)});
  EXPECT_EQ(expandInputLists({other.string(), top}),
            (std::vector<std::string>{other.string(), top + "/weights", top + "/energy"}));
  const Inputs in = readInputs(expandInputLists({top}));  // no conflict with weights_wave's k0
  EXPECT_EQ(recordCount(in), 2u);
}

std::string listError(const fs::path& dir, const std::string& text) {
  std::ofstream(dir / "report_inputs.json") << text;
  try {
    expandInputLists({dir.string()});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(InputList, MalformedListsNameTheFileAndTheEntry) {
  Scratch s;
  resultsDir(s.path, "weights", {record("k0", 0.1)});
  const std::string file = (s.path / "report_inputs.json").string();
  EXPECT_NE(listError(s.path, "{\"inputs\": [\"weights\",\n").find(file + ":"), std::string::npos);  // syntax
  EXPECT_NE(listError(s.path, R"({"inputs": []})").find(file + ": expected an object with a non-empty"), std::string::npos);
  EXPECT_NE(listError(s.path, R"(["weights"])").find(file + ": expected an object"), std::string::npos);
  for (const char* bad : {R"("../weights")", R"("/etc")", R"(".")", R"("weights/.")", R"("a//b")", R"(7)", R"("")"})
    EXPECT_NE(listError(s.path, std::string(R"({"inputs": [)") + bad + "]}").find(file + ": inputs entry " + bad +
                                                                                  " is not a subdirectory"),
              std::string::npos)
        << bad;
  const std::string top = s.path.string();
  EXPECT_NE(listError(s.path, R"({"inputs": ["weights", "heatmap"]})")
                .find(file + ": inputs entry \"heatmap\": " + top + "/heatmap: no such file or directory"),
            std::string::npos);
  std::ofstream(s.path / "notes") << "a file";
  EXPECT_NE(listError(s.path, R"({"inputs": ["notes"]})").find(top + "/notes is not a directory"), std::string::npos);
  std::ofstream(s.path / "weights" / "report_inputs.json") << R"({"inputs": ["x"]})";
  EXPECT_NE(listError(s.path, R"({"inputs": ["weights"]})").find("lists do not nest"), std::string::npos);
}

TEST(InputList, ListThatIsNotAFileIsAnError) {
  Scratch s;
  fs::create_directories(s.path / "report_inputs.json");
  try {
    expandInputLists({s.path.string()});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find((s.path / "report_inputs.json").string() + ": not a regular file"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(expandInputLists({(s.path / "report_inputs.json").string()}),  // a directory without a list: kept
            (std::vector<std::string>{(s.path / "report_inputs.json").string()}));
}

}  // namespace
