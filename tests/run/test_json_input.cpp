// Issue 33, classes 6, 10 and 11: every JSON amos reads is bounded in depth and has each key
// once in an object (common/ParseJson.h); a manifest's config must be the one of its hash
// (experiments/ManifestConfig.h). In-process: the helper, every reader, and the committed data.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "bridge/Config.h"
#include "common/DataDir.h"
#include "common/ParseJson.h"
#include "control/Controller.h"
#include "control/StateIO.h"
#include "energetics/ServoElectrical.h"
#include "experiments/Experiment.h"
#include "experiments/ManifestConfig.h"
#include "experiments/ResultsStore.h"
#include "experiments/Weights.h"
#include "model/Description.h"
#include "plot/InputFile.h"
#include "reports/InputList.h"
#include "reports/Inputs.h"

using namespace amos;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class Scratch {
 public:
  Scratch() : dir_(fs::temp_directory_path() / ("amos_json_input_" + std::to_string(::getpid()))) {
    fs::create_directories(dir_);
  }
  ~Scratch() { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

 private:
  fs::path dir_;
};

std::string deep(int levels) { return std::string(levels, '[') + std::string(levels, ']'); }

// TEXT with `"KEY": VALUE, ` inserted twice after its first '{' (a key repeated at the top).
std::string withKeyTwice(std::string text, const std::string& member) {
  text.insert(text.find('{') + 1, member + ", " + member + ", ");
  return text;
}

}  // namespace

TEST(ParseJson, NestingDeeperThanTheLimitIsRefusedNamingTheLine) {
  EXPECT_NO_THROW(parseJson(deep(kJsonDepthLimit), "f.json"));
  const std::string e = errorOf([] { parseJson(deep(kJsonDepthLimit + 1), "f.json"); });
  EXPECT_EQ(e, "f.json: nested deeper than 512 levels (the limit for JSON input)");
  // Several lines: the line where the limit is crossed; 100 000 levels are refused as fast.
  const std::string text = "{\n  \"a\": 1,\n  \"b\": " + deep(100000) + "\n}\n";
  EXPECT_EQ(errorOf([&] { parseJson(text, "f.json"); }), "f.json:3: nested deeper than 512 levels (the limit for JSON input)");
  // Brackets inside strings (escaped quotes too) are text, not nesting.
  const json j = parseJson("{\"s\": \"\\\"" + std::string(100000, '[') + "\"}", "f.json");
  EXPECT_EQ(j["s"].get<std::string>().size(), 100001u);
  // A syntax error stays nlohmann's, which the readers name as before.
  EXPECT_THROW(parseJson("{\"x\": [1, 2", "f.json"), nlohmann::json::parse_error);
}

TEST(ParseJson, AKeyTwiceInOneObjectIsRefusedNamingItsPath) {
  EXPECT_EQ(errorOf([] { parseJson(R"({"trials": 1, "trials": 2})", "e.json"); }),
            "e.json: duplicate key \"trials\" (a key may appear only once in an object)");
  EXPECT_NE(errorOf([] { parseJson(R"({"trunk": {"mass": 1.5, "length": 0.4, "mass": 300}})", "d.json"); })
                .find("d.json: duplicate key \"trunk.mass\""),
            std::string::npos);
  EXPECT_NE(errorOf([] { parseJson(R"({"cells": [{"h_m": 1}, {"h_m": 1, "c": 2, "h_m": 3}]})", "w.json"); })
                .find("duplicate key \"cells[1].h_m\""),
            std::string::npos);
  EXPECT_NE(errorOf([] { parseJson(R"([[1, [2]], [{"x": 1}, {"y": {"x": 1, "x": 2}}]])", "a.json"); })
                .find("duplicate key \"[1][1].y.x\""),
            std::string::npos);
  // The same key in different objects, and equal values in an array, are fine.
  const json ok = parseJson(R"({"a": {"k": 1}, "b": {"k": 2}, "k": [{"k": 3}, {"k": 3}], "l": ["k", "k"]})", "ok.json");
  EXPECT_EQ(ok["k"][1]["k"], 3);
  EXPECT_EQ(ok, json::parse(ok.dump())) << "parsed as nlohmann parses it";
}

// Every reader of a JSON file or line amos takes from outside goes through parseJson: a
// value 100 000 levels deep and a key twice are refused naming the file (and line).
TEST(ParseJson, EveryReaderRefusesDeepNestingAndKeysTwice) {
  const Scratch s;
  const std::string data = amos::dataDir();
  const std::string deepText = "{\"x\":\n" + deep(100000) + "}\n";
  struct Reader {
    const char* what;
    std::string example;  // a real file of the kind, for the key twice
    std::function<void(const std::string&)> read;
  };
  const std::vector<Reader> readers = {
      {"description", data + "/amos2.json", [](const std::string& p) { model::loadDescription(p); }},
      {"electrical", energetics::defaultParameterFile(), [](const std::string& p) { energetics::loadElectricalParams(p); }},
      {"serial config", bridge::defaultSerialConfigPath(), [](const std::string& p) { bridge::loadSerialConfig(p); }},
      {"experiment", app::experimentFilePath("weights"), [](const std::string& p) { app::loadExperiment(p, false); }},
      {"weights", data + "/learned_weights.json", [](const std::string& p) { app::loadWeights(p); }},
      {"rho1", "", [](const std::string& p) { control::loadRho1(p); }},
      {"controller state", "", [](const std::string& p) { control::loadState(p, control::ControllerConfig::original()); }},
      {"manifest", "", [](const std::string& p) { app::readManifest(p); }},
      {"report input (summary, manifest)", "", [](const std::string& p) { reports::readJsonFile(p); }},
  };
  for (const Reader& r : readers) {
    SCOPED_TRACE(r.what);
    const std::string d = s.write("deep.json", deepText);
    EXPECT_NE(errorOf([&] { r.read(d); }).find(d + ":2: nested deeper than 512 levels"), std::string::npos)
        << errorOf([&] { r.read(d); });
    const std::string base = r.example.empty() ? "{\"rho1_right\": 0.5, \"rho1_left\": 0.5}" : readText(r.example);
    ASSERT_FALSE(base.empty());
    const std::string t = s.write("twice.json", withKeyTwice(base, "\"_dup\": 1"));
    EXPECT_NE(errorOf([&] { r.read(t); }).find(t + ": duplicate key \"_dup\""), std::string::npos) << errorOf([&] { r.read(t); });
  }
  // records.jsonl: amos run and merge (readRecords), amos report (readInputs); the line named.
  const std::string rec = R"({"key": "h=0.050/c=0.03/rep=0", "experiment": "weights", "kind": "learn", "params": {}})";
  const std::vector<std::string> bads = {
      "{\"key\": \"k\", \"p\": " + deep(100000) + "}",
      R"({"key": "k2", "experiment": "weights", "kind": "learn", "outcome": "a", "outcome": "b"})"};
  for (const std::string& bad : bads) {
    const std::string dir = s.path("res");
    const std::string p = s.write("res/records.jsonl", rec + "\n" + bad + "\n");
    const std::string what = bad.size() > 1000 ? ":2: nested deeper than 512 levels" : ":2: duplicate key \"outcome\"";
    EXPECT_NE(errorOf([&] { app::readRecords(p, false); }).find(p + what), std::string::npos)
        << errorOf([&] { app::readRecords(p, false); });
    EXPECT_NE(errorOf([&] { reports::readInputs({dir}); }).find(p + what), std::string::npos)
        << errorOf([&] { reports::readInputs({dir}); });
    EXPECT_THROW(reports::readInputs({dir}), reports::InputError);
  }
  // report_inputs.json with "inputs" twice: which list is meant?
  const std::string list = s.write("study/report_inputs.json", R"({"inputs": ["a"], "inputs": ["b"]})");
  EXPECT_NE(errorOf([&] { reports::expandInputLists({s.path("study")}); }).find(list + ": duplicate key \"inputs\""),
            std::string::npos);
}

// The committed data and results read under the rule: no file has a key twice or is nested
// beyond the limit (a duplicate here would be a fact to report, not to edit away).
TEST(ParseJson, CommittedDataAndResultsHaveEachKeyOnce) {
  const fs::path data = amos::dataDir(), results = data.parent_path() / "results";
  long files = 0;
  for (const fs::path& root : {data, results}) {
    if (!fs::is_directory(root)) continue;
    for (const auto& e : fs::recursive_directory_iterator(root)) {
      const std::string ext = e.path().extension().string();
      if (!e.is_regular_file() || (ext != ".json" && ext != ".jsonl")) continue;
      ++files;
      const std::string text = readText(e.path().string());
      if (ext == ".json") {
        EXPECT_NO_THROW(parseJson(text, e.path().string())) << errorOf([&] { parseJson(text, e.path().string()); });
        continue;
      }
      std::istringstream lines(text);
      int n = 0;
      for (std::string l; std::getline(lines, l);) {
        ++n;
        if (l.empty()) continue;
        EXPECT_NO_THROW(parseJson(l, e.path().string() + ":" + std::to_string(n)));
      }
    }
  }
  EXPECT_GT(files, 20);
}

// Class 10: a manifest's config is checked against its own hash, with its data fingerprints;
// an edited field is named when a configuration of that hash is known.
TEST(ManifestConfig, TheStoredConfigMustGiveItsHash) {
  const app::ExperimentConfig cfg = app::loadExperiment(app::experimentFilePath("weights"), true);
  json m = {{"experiment", "weights"},
            {"config", cfg.toJson()},
            {"config_hash", app::configHashOf(cfg, "d1", "e1")},
            {"data", {{"description", {{"fnv1a", "d1"}}}, {"electrical", {{"fnv1a", "e1"}}}}}};
  EXPECT_EQ(app::storedConfig(m, "M").hash(), cfg.hash());
  m["config"]["weights_file"] = "elsewhere.json";  // where the table was found is not hashed
  EXPECT_NO_THROW(app::storedConfig(m, "M"));

  json edited = m;
  edited["config"]["mu"] = 0.5;
  const std::string plain = errorOf([&] { app::storedConfig(edited, "R/manifest.json"); });
  EXPECT_EQ(plain.rfind("R/manifest.json: config: not the configuration its config_hash was made from", 0), 0u) << plain;
  const std::string named = errorOf([&] { app::storedConfig(edited, "R/manifest.json", &m); });
  EXPECT_NE(named.find("mu is 0.5 here but " + json(cfg.mu).dump() + " in the configuration of the hash"), std::string::npos)
      << named;
  json fingerprint = m;
  fingerprint["data"]["electrical"]["fnv1a"] = "e2";
  EXPECT_NE(errorOf([&] { app::storedConfig(fingerprint, "R/manifest.json", &m); }).find("data.electrical.fnv1a is \"e2\""),
            std::string::npos);
  // Values that do not read, or are not valid, are named as such, whatever the hash.
  json huge = m;
  huge["config"]["trials"] = 1e308;
  EXPECT_NE(errorOf([&] { app::storedConfig(huge, "R/manifest.json"); }).find("R/manifest.json: config.trials: must be a whole number"),
            std::string::npos);
  json zero = m;
  zero["config"]["trials"] = 0;
  EXPECT_NE(errorOf([&] { app::storedConfig(zero, "R/manifest.json"); }).find("R/manifest.json: config: trials"),
            std::string::npos);
}

// Every committed results directory's manifest passes the check that resume and merge make.
TEST(ManifestConfig, CommittedResultsGiveTheirHashes) {
  const fs::path results = fs::path(amos::dataDir()).parent_path() / "results";
  if (!fs::is_directory(results)) GTEST_SKIP() << "no results/ beside the data directory";
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(results)) {
    if (e.path().filename() != "manifest.json") continue;
    const json m = reports::readJsonFile(e.path().string());
    if (m.value("format", "") == "amos-report-1") continue;  // a report bundle's
    ++n;
    EXPECT_NO_THROW(app::storedConfig(app::readManifest(e.path().string()), e.path().string()))
        << errorOf([&] { app::storedConfig(app::readManifest(e.path().string()), e.path().string()); });
  }
  EXPECT_GT(n, 0);
}
