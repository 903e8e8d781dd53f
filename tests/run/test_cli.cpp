// amos run / amos merge through the executable, on tiny real runs (a few seconds each):
// resume after SIGKILL, shard + merge equals a single run, refusals, tables from records,
// the learned-weights table used by later trials; Quick.*: --quick end to end (long).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "RunHelpers.h"
#include "records/Hash.h"
#include "experiments/Weights.h"

using namespace amos::runtest;
using nlohmann::json;

namespace {

// 16 trials of 5 simulated seconds.
std::vector<std::string> tinyHeatmap(const std::string& out, std::vector<std::string> extra = {}) {
  std::vector<std::string> a = {"run",     "heatmap", "--heights", "0.02,0.05",   "--gaits",
                                "wave,tetrapod",      "--configs", "learned,off", "--trials",
                                "2",       "--time-limit",         "5",           "--rho1",
                                "0.1",     "--energy-resolution",  "period",      "--out",
                                out};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

// Records by key without the wall-clock fields.
std::map<std::string, json> byKey(const std::vector<json>& rs) {
  std::map<std::string, json> m;
  for (json r : rs) {
    r.erase("wall_s");
    r.erase("cpu_s");
    const std::string k = r["key"];
    EXPECT_FALSE(m.count(k)) << "duplicate " << k;
    m[k] = r;
  }
  return m;
}

// The uninterrupted reference run, made once.
const std::string& reference() {
  static TempDir dir;
  static std::string out;
  if (out.empty()) {
    out = dir.path() + "/single";
    const Result r = runAmos(tinyHeatmap(out, {"--jobs", "2"}));
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }
  return out;
}

}  // namespace

TEST(Run, RecordsManifestAndTablesOfATinyRealRun) {
  const std::string& out = reference();
  const auto rs = records(out);
  ASSERT_EQ(rs.size(), 16u);
  const json m = json::parse(readFile(out + "/manifest.json"));
  EXPECT_EQ(m["experiment"], "heatmap");
  EXPECT_EQ(m["complete"], true);
  EXPECT_TRUE(m["shard"].is_null());
  EXPECT_EQ(m["runs_total"], 16);
  EXPECT_EQ(m["config"]["trials"], 2);
  EXPECT_EQ(m["seeds"]["runs"].size(), 16u);
  EXPECT_TRUE(m["machine"].contains("hostname"));
  EXPECT_TRUE(m["git_commit"].is_string());
  EXPECT_TRUE(m["started"].is_string() && m["finished"].is_string());
  for (const json& r : rs) {
    EXPECT_EQ(r["experiment"], "heatmap");
    EXPECT_EQ(r["kind"], "trial");
    EXPECT_EQ(r["params"]["seed"], m["seeds"]["runs"][r["key"].get<std::string>()]);
    EXPECT_TRUE(r.contains("outcome") && r.contains("time_s") && r.contains("energy_ws"));
    EXPECT_EQ(r["outcome"], "timeout");  // 5 s are not enough for 1 m
  }
  // tables/heatmap.csv from the records: n and the outcome counts per cell
  std::map<std::string, std::map<std::string, int>> cells;
  for (const json& r : rs) {
    const json& p = r["params"];
    std::ostringstream id;
    id << p["config"].get<std::string>() << "," << p["h_m"].get<double>() << "," << p["c"].get<double>();
    ++cells[id.str()]["n"];
    ++cells[id.str()][r["outcome"].get<std::string>()];
  }
  std::istringstream csv(readFile(out + "/tables/heatmap.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("config,h_m,gait,c,n,successes,success_rate,reflex,timeout", 0), 0u) << line;
  int rows = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
    ASSERT_GE(f.size(), 9u);
    const std::string id = f[0] + "," + f[1] + "," + f[3];
    ASSERT_TRUE(cells.count(id)) << id;
    EXPECT_EQ(std::stoi(f[4]), cells[id]["n"]);
    EXPECT_EQ(std::stoi(f[5]), cells[id]["success"]);
    EXPECT_EQ(std::stoi(f[8]), cells[id]["timeout"]);
    ++rows;
  }
  EXPECT_EQ(rows, 8);
  EXPECT_TRUE(std::filesystem::exists(out + "/tables/heatmap_learned.csv"));
  EXPECT_TRUE(std::filesystem::exists(out + "/tables/heatmap.md"));
}

TEST(Run, ResumeAfterSigkillGivesTheRecordsOfAnUninterruptedRun) {
  TempDir t;
  const std::string out = t.path() + "/killed";
  const pid_t pid = spawnAmos(tinyHeatmap(out, {"--jobs", "1"}), t.path() + "/log");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(300);
  while (lineCount(out + "/records.jsonl") < 3 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "finished before the kill";
  const long before = lineCount(out + "/records.jsonl");
  EXPECT_GE(before, 3);
  EXPECT_LT(before, 16);
  // as if killed in the middle of a write: a partial last line
  { std::ofstream(out + "/records.jsonl", std::ios::app) << R"({"key":"h=0.050/c=0.06/con)"; }
  const Result r = runAmos(tinyHeatmap(out, {"--jobs", "2"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("partial last line"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(std::to_string(before) + " already done"), std::string::npos) << r.err;
  const auto resumed = byKey(records(out));
  const auto single = byKey(records(reference()));
  EXPECT_EQ(lineCount(out + "/records.jsonl"), 16);
  ASSERT_EQ(resumed.size(), single.size());
  for (const auto& [k, rec] : single) {
    ASSERT_TRUE(resumed.count(k)) << k;
    EXPECT_EQ(resumed.at(k), rec) << k;
  }
  // once more: nothing to do, nothing duplicated
  const Result again = runAmos(tinyHeatmap(out, {"--jobs", "2"}));
  EXPECT_EQ(again.exit_code, 0);
  EXPECT_NE(again.err.find("16 already done, 0 to run"), std::string::npos) << again.err;
  EXPECT_EQ(lineCount(out + "/records.jsonl"), 16);
  const json m = json::parse(readFile(out + "/manifest.json"));
  EXPECT_EQ(m["sessions"].size(), 3u);
  EXPECT_EQ(m["complete"], true);
}

TEST(Run, ResumeRefusesAnotherConfiguration) {
  TempDir t;
  const std::string out = t.path() + "/r";
  ASSERT_EQ(runAmos(tinyHeatmap(out, {"--jobs", "2", "--shard", "0/8"})).exit_code, 0);
  Result r = runAmos(tinyHeatmap(out, {"--shard", "0/8", "--noise", "0.03"}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("different configuration"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("noise"), std::string::npos) << r.err;
  r = runAmos(tinyHeatmap(out, {"--shard", "1/8"}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("shard 0/8"), std::string::npos) << r.err;
}

// --description: the run uses that robot, the manifest says which file and which physics,
// and a resume with another description is refused (its hash is part of the config's).
TEST(Run, ADescriptionFileIsUsedRecordedAndGuardsTheResume) {
  TempDir t;
  json d = json::parse(readFile(std::string(AMOS_DATA_DIR) + "/amos2.json"));
  d["simulation"]["max_step_s"] = 0.003;
  d["simulation"]["contact_normal"] = "implicit";
  const std::string desc = t.path() + "/robot.json", out = t.path() + "/r";
  writeFile(desc, d.dump(2));
  Result r = runAmos(tinyHeatmap(out, {"--shard", "0/8", "--description", desc}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json m = json::parse(readFile(out + "/manifest.json"));
  EXPECT_EQ(m["physics"]["contact_normal"], "implicit");
  EXPECT_DOUBLE_EQ(m["physics"]["max_step_s"].get<double>(), 0.003);
  EXPECT_NE(m["data"]["description"]["path"].get<std::string>().find("robot.json"), std::string::npos) << m.dump();
  r = runAmos(tinyHeatmap(out, {"--shard", "0/8"}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("different configuration"), std::string::npos) << r.err;
  r = runAmos(tinyHeatmap(t.path() + "/none", {"--description", t.path() + "/missing.json"}));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("missing.json"), std::string::npos) << r.err;
}

// Issue 33, class 1: an --out (or merge OUT) that holds files and is not amos's is refused
// before anything is written (a user's tables/heatmap.csv was overwritten); an empty one, or
// one a run began (only its lock), is used.
TEST(Run, AnOutThatIsNotAmossIsRefusedAndLeftAsItWas) {
  namespace fs = std::filesystem;
  TempDir t;
  auto tiny = [](const std::string& out, std::vector<std::string> extra = {}) {
    std::vector<std::string> a = {"run", "heatmap", "--heights", "0.02", "--gaits", "wave", "--configs", "off",
                                  "--trials", "1", "--time-limit", "1", "--rho1", "0.1", "--energy-resolution",
                                  "period", "--out", out};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  const std::string mine = t.path() + "/mine";
  fs::create_directories(mine + "/tables");
  writeFile(mine + "/tables/heatmap.csv", "my own table\n");
  writeFile(mine + "/notes.txt", "notes\n");
  auto unchanged = [&] {
    std::set<std::string> entries;
    for (const auto& e : fs::recursive_directory_iterator(mine)) entries.insert(fs::relative(e.path(), mine).string());
    EXPECT_EQ(entries, (std::set<std::string>{"notes.txt", "tables", "tables/heatmap.csv"}));
    EXPECT_EQ(readFile(mine + "/tables/heatmap.csv"), "my own table\n");
  };
  for (const std::vector<std::string>& extra : {std::vector<std::string>{}, {"--list"}}) {
    const Result r = runAmos(tiny(mine, extra));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("--out " + mine + " is not empty and not an amos results directory (it holds notes.txt, "
                         "tables but no manifest.json)"),
              std::string::npos)
        << r.err;
    unchanged();
  }
  // merge: the same refusal, the directory as it was
  const std::string res = t.path() + "/res";
  ASSERT_EQ(runAmos(tiny(res)).exit_code, 0);
  Result r = runAmos({"merge", mine, res});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("merge: " + mine + " is not empty (it holds notes.txt and 1 more entry)"), std::string::npos)
      << r.err;
  unchanged();
  // an empty directory, and one with only the lock of a run stopped before its manifest
  fs::create_directories(t.path() + "/empty");
  r = runAmos(tiny(t.path() + "/empty"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  fs::create_directories(t.path() + "/begun");
  writeFile(t.path() + "/begun/.lock", "");
  r = runAmos(tiny(t.path() + "/begun"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  fs::create_directories(t.path() + "/merged");
  EXPECT_EQ(runAmos({"merge", t.path() + "/merged", res}).exit_code, 0);
  EXPECT_EQ(readFile(t.path() + "/merged/records.jsonl"), readFile(res + "/records.jsonl"));
}

// Issue 33: resume and merge refuse a manifest whose config is not the one of its
// config_hash (an edited rho1 ran at the old value and was recorded as the new one) and
// records or manifests nested too deep or with a key twice, before anything is written: the
// directory stays as it was, byte for byte, and merge makes no output.
TEST(Run, DamagedManifestsAndRecordsAreRefusedAndLeftAsTheyWere) {
  namespace fs = std::filesystem;
  TempDir t;
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  struct Damage {
    const char* name;
    std::function<void(json& manifest, std::string& records)> edit;
    const char* mentions;
    const char* merge_mentions = nullptr;  // if other than mentions
  };
  const std::vector<Damage> damages = {
      {"rho1", [](json& m, std::string&) { m["config"]["rho1"] = 0.3; },
       "manifest.json: config: not the configuration its config_hash was made from (rho1 is 0.3 here but 0.1 in the "
       "configuration of the hash",
       // merge knows no configuration of that hash (no other input has it)
       "manifest.json: config: not the configuration its config_hash was made from (the manifest was edited"},
      {"trials", [](json& m, std::string&) { m["config"]["trials"] = 1e308; }, "manifest.json: config.trials: must be a whole number"},
      {"deep", [&](json&, std::string& r) { r += "{\"key\": \"k\", \"x\": " + deep + "}\n"; },
       "records.jsonl:17: nested deeper than 512 levels (the limit for JSON input)"},
      {"twice", [](json&, std::string& r) { r.insert(1, "\"time_s\": 0, \"time_s\": 1, "); },
       "records.jsonl:1: duplicate key \"time_s\""},
  };
  auto snapshot = [](const std::string& dir) {
    std::map<std::string, std::string> files;
    for (const auto& e : fs::recursive_directory_iterator(dir))
      if (e.is_regular_file()) files[e.path().string()] = readFile(e.path().string());
    return files;
  };
  for (const Damage& d : damages) {
    SCOPED_TRACE(d.name);
    const std::string dir = t.path() + "/" + d.name;
    fs::copy(reference(), dir, fs::copy_options::recursive);
    json m = json::parse(readFile(dir + "/manifest.json"));
    std::string recs = readFile(dir + "/records.jsonl");
    d.edit(m, recs);
    writeFile(dir + "/manifest.json", m.dump(2) + "\n");
    writeFile(dir + "/records.jsonl", recs);
    const auto before = snapshot(dir);
    Result r = runAmos(tinyHeatmap(dir));
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find(dir + "/" + d.mentions), std::string::npos) << r.err;
    EXPECT_EQ(snapshot(dir), before) << "the refused resume changed the directory";
    const std::string merged = t.path() + "/merged_" + d.name;
    r = runAmos({"merge", merged, dir});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find(dir + "/" + (d.merge_mentions ? d.merge_mentions : d.mentions)), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(merged)) << "the refused merge left its output";
    EXPECT_EQ(snapshot(dir), before);
  }
}

TEST(Merge, ShardsMergeIntoTheSingleRun) {
  TempDir t;
  std::vector<std::string> dirs;
  for (int k = 0; k < 3; ++k) {
    dirs.push_back(t.path() + "/shard" + std::to_string(k));
    const Result r = runAmos(tinyHeatmap(dirs.back(), {"--jobs", "1", "--shard", std::to_string(k) + "/3"}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const std::string merged = t.path() + "/merged";
  Result r = runAmos({"merge", merged, dirs[0], dirs[1], dirs[2]});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(byKey(records(merged)), byKey(records(reference())));
  for (const char* table : {"tables/heatmap.csv", "tables/heatmap_learned.csv", "tables/heatmap_off.csv", "tables/heatmap.md"})
    EXPECT_EQ(readFile(merged + "/" + table), readFile(reference() + "/" + table)) << table;
  const json m = json::parse(readFile(merged + "/manifest.json"));
  EXPECT_EQ(m["complete"], true);
  EXPECT_EQ(m["merged_from"].size(), 3u);
  EXPECT_EQ(m["config_hash"], json::parse(readFile(reference() + "/manifest.json"))["config_hash"]);
  // the --out form
  r = runAmos({"merge", dirs[0], dirs[1], dirs[2], "--out", t.path() + "/merged2"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // a shard given twice is read once (issue 16: each run counted once)
  r = runAmos({"merge", t.path() + "/m3", dirs[0], dirs[0], dirs[1], dirs[2]});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("is the same directory as " + dirs[0] + "; read once"), std::string::npos) << r.err;
  EXPECT_EQ(byKey(records(t.path() + "/m3")), byKey(records(reference())));
  // refusals: a missing shard, an existing OUT, another configuration
  r = runAmos({"merge", t.path() + "/m4", dirs[0], dirs[1]});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing"), std::string::npos) << r.err;
  EXPECT_EQ(runAmos({"merge", t.path() + "/m5", dirs[0], dirs[1], "--allow-incomplete"}).exit_code, 0);
  r = runAmos({"merge", merged, dirs[0], dirs[1], dirs[2]});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("already holds results"), std::string::npos) << r.err;
  const std::string other = t.path() + "/other";
  ASSERT_EQ(runAmos(tinyHeatmap(other, {"--shard", "2/3", "--seed", "2"})).exit_code, 0);
  r = runAmos({"merge", t.path() + "/m6", dirs[0], dirs[1], other});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("different configuration"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("seed"), std::string::npos) << r.err;
}

// A column of the grid run first (--heights/--gaits) and fewer --trials are sub-grids: they
// merge into the grid's directory, which then resumes with only the runs left, ending with
// the records of one uninterrupted run.
TEST(Merge, SubGridsMergeIntoTheGridAndItResumes) {
  TempDir t;
  auto heatmap = [](const std::string& out, const std::string& heights, const std::string& gaits,
                    const std::string& configs, const std::string& trials, std::vector<std::string> extra = {}) {
    std::vector<std::string> a = {"run", "heatmap", "--heights", heights, "--gaits", gaits, "--configs", configs,
                                  "--trials", trials, "--time-limit", "5", "--rho1", "0.1", "--energy-resolution",
                                  "period", "--jobs", "2", "--out", out};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  // the grid's directory: its shard 0/8 (h = 2 and 5 cm, wave, learned, rep 0)
  const std::string grid = t.path() + "/grid", column = t.path() + "/column", fewer = t.path() + "/fewer";
  ASSERT_EQ(runAmos(tinyHeatmap(grid, {"--jobs", "1", "--shard", "0/8"})).exit_code, 0);
  ASSERT_EQ(runAmos(heatmap(column, "0.05", "tetrapod", "learned,off", "2")).exit_code, 0);  // 4 runs
  ASSERT_EQ(runAmos(heatmap(fewer, "0.02", "wave,tetrapod", "off", "1")).exit_code, 0);      // 2 runs
  const std::string merged = t.path() + "/merged";
  Result r = runAmos({"merge", merged, column, grid, fewer});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("8 of 16 runs are missing"), std::string::npos) << r.err;
  r = runAmos({"merge", merged, column, grid, fewer, "--allow-incomplete"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  json m = json::parse(readFile(merged + "/manifest.json"));
  EXPECT_EQ(m["config_hash"], json::parse(readFile(grid + "/manifest.json"))["config_hash"]) << "the grid's, whatever the order";
  EXPECT_EQ(m["records"], 8);
  EXPECT_EQ(m["merged_from"][0]["subgrid"], true);
  EXPECT_EQ(m["merged_from"][1]["subgrid"], false);
  r = runAmos(tinyHeatmap(merged, {"--jobs", "2"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("8 already done, 8 to run"), std::string::npos) << r.err;
  EXPECT_EQ(byKey(records(merged)), byKey(records(reference())));
  EXPECT_EQ(json::parse(readFile(merged + "/manifest.json"))["complete"], true);

  // refused: a sub-grid of another configuration, one with a cell outside the grid, a record
  // whose parameters are not the grid's run
  const std::string noisy = t.path() + "/noisy", outside = t.path() + "/outside";
  ASSERT_EQ(runAmos(heatmap(noisy, "0.05", "tetrapod", "off", "1", {"--noise", "0.03"})).exit_code, 0);
  r = runAmos({"merge", t.path() + "/m2", grid, noisy, "--allow-incomplete"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("different configuration"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("noise"), std::string::npos) << r.err;
  ASSERT_EQ(runAmos(heatmap(outside, "0.08", "wave", "off", "1")).exit_code, 0);
  r = runAmos({"merge", t.path() + "/m3", grid, outside, "--allow-incomplete"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("records 'h=0.080/c=0.03/config=off/rep=0', which is not a run of the grid of " + grid),
            std::string::npos) << r.err;
  std::string text = readFile(fewer + "/records.jsonl");
  const size_t at = text.find("\"seed\":");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 7, "\"seed\":1,\"x\":");
  writeFile(fewer + "/records.jsonl", text);
  r = runAmos({"merge", t.path() + "/m4", grid, fewer, "--allow-incomplete"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("with other parameters than that run of the grid of " + grid), std::string::npos) << r.err;
  // a record without parameters: refused with a message, not an abort
  text = readFile(outside + "/records.jsonl");
  json rec = json::parse(text.substr(0, text.find('\n')));
  rec.erase("params");
  rec["key"] = "h=0.050/c=0.03/config=off/rep=0";
  writeFile(outside + "/records.jsonl", rec.dump() + "\n");
  r = runAmos({"merge", t.path() + "/m5", grid, outside, "--allow-incomplete"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("with other parameters than that run of the grid of " + grid), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" vs absent)"), std::string::npos) << r.err;

  // an obstacle with {d} (the face's distance from the trunk's front, which merge does not load)
  const std::string dgrid = t.path() + "/dgrid", dcol = t.path() + "/dcol";
  ASSERT_EQ(runAmos(heatmap(dgrid, "0.02,0.03", "wave", "off", "1", {"--shard", "0/2", "--obstacle", "step:h={h},d={d}"}))
                .exit_code, 0);
  ASSERT_EQ(runAmos(heatmap(dcol, "0.03", "wave", "off", "1", {"--obstacle", "step:h={h},d={d}"})).exit_code, 0);
  r = runAmos({"merge", t.path() + "/m6", dgrid, dcol});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// A learning grid run at a budget of 60 s simulated joins the grid at 120 s (merge --time-limit):
// its run that converged before 60 s is taken, the one that used the 60 s up left out; the
// merged directory resumes at 120 s running only that one, and ends with the records,
// learning curves and tables of one uninterrupted run at 120 s. A budget is never reduced.
TEST(Merge, SmallerLearningBudgetJoinsWithoutItsRunsThatUsedItUp) {
  TempDir t;
  auto weights = [](const std::string& out, const std::string& heights, const std::string& budget,
                    std::vector<std::string> extra = {}) {
    std::vector<std::string> a = {"run", "weights", "--heights", heights, "--gaits", "fast-tripod", "--trials", "1",
                                  "--convergence-time", "30", "--episode-limit", "30", "--obstacle",
                                  "step:h={h},d=0.3", "--series", "all", "--jobs", "2", "--time-limit", budget,
                                  "--harness", "fresh", "--out", out};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  // h = 2 cm: no reflex, converged after 30 s; 7 cm: rho1 still changing at 60 s, converged at 88 s
  // (with the fresh harness: these times are what the test is built on)
  const std::string small = t.path() + "/b60", ref = t.path() + "/b120", merged = t.path() + "/merged";
  const std::string low = "h=0.020/c=0.18/rep=0", high = "h=0.070/c=0.18/rep=0";
  ASSERT_EQ(runAmos(weights(small, "0.02,0.07", "60")).exit_code, 0);
  ASSERT_EQ(runAmos(weights(ref, "0.02,0.07", "120")).exit_code, 0);
  std::map<std::string, json> at60 = byKey(records(small)), at120 = byKey(records(ref));
  ASSERT_EQ(at60[low]["outcome"], "converged");
  ASSERT_EQ(at60[high]["outcome"], "not-converged");
  ASSERT_EQ(at120[high]["outcome"], "converged") << "the 7 cm run must profit from the larger budget";
  ASSERT_LT(at60[low]["time_s"].get<double>(), 60.0);

  Result r = runAmos({"merge", merged, small, "--time-limit", "120"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("1 of 2 runs is missing (first: " + high + ")"), std::string::npos) << r.err;
  r = runAmos({"merge", merged, small, "--time-limit", "120", "--allow-incomplete"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("amos merge: took 1 record of " + small + ", left out 1 that used up its 60 s budget: it runs "
                       "again at 120 s when " + merged + " resumes"),
            std::string::npos) << r.err;
  const json m = json::parse(readFile(merged + "/manifest.json"));
  EXPECT_EQ(m["config"]["time_limit_s"], 120.0);
  EXPECT_EQ(m["config_hash"], json::parse(readFile(ref + "/manifest.json"))["config_hash"]);
  EXPECT_EQ(m["records"], 1);
  EXPECT_EQ(m["merged_from"][0]["time_limit_s"], 60.0);
  EXPECT_EQ(m["merged_from"][0]["left_out"], 1);
  EXPECT_EQ(m["merged_from"][0]["subgrid"], false);
  EXPECT_FALSE(std::filesystem::exists(merged + "/series/" + high)) << "the left-out run's curve is written again";
  r = runAmos(weights(merged, "0.02,0.07", "120"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("1 already done, 1 to run"), std::string::npos) << r.err;
  EXPECT_EQ(byKey(records(merged)), at120);
  for (const std::string& f : {"series/" + low + "/learning.csv", "series/" + high + "/learning.csv",
                               std::string("weights.json"), std::string("tables/weights.csv")})
    EXPECT_EQ(readFile(merged + "/" + f), readFile(ref + "/" + f)) << f;
  EXPECT_EQ(json::parse(readFile(merged + "/manifest.json"))["complete"], true);

  // Without --time-limit, of two equal grids the larger budget's is the grid: the 120 s
  // directory holding only the 7 cm run, and the 60 s one giving the 2 cm run.
  const std::string part = t.path() + "/b120part";
  std::filesystem::copy(ref, part, std::filesystem::copy_options::recursive);
  std::filesystem::remove(part + "/records.jsonl");
  for (const json& rec : records(ref))
    if (rec["key"] == high) writeFile(part + "/records.jsonl", rec.dump() + "\n");
  r = runAmos({"merge", t.path() + "/m2", small, part});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("left out 1 that used up its 60 s budget"), std::string::npos) << r.err;
  EXPECT_EQ(byKey(records(t.path() + "/m2")), at120);

  // refused: a budget below the grid's, an input above the merge's budget, a budget with
  // another difference, --time-limit for trials
  r = runAmos({"merge", t.path() + "/m3", ref, "--time-limit", "60"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--time-limit 60 is below the budget of " + ref + " (120 s): a learning budget is never reduced"),
            std::string::npos) << r.err;
  const std::string column = t.path() + "/col120", noisy = t.path() + "/noisy60";
  ASSERT_EQ(runAmos(weights(column, "0.02", "120")).exit_code, 0);
  r = runAmos({"merge", t.path() + "/m4", column, small, "--allow-incomplete"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(column + " was run with a learning budget of 120 s, more than the merge's 60 s (the budget of "
                       "the grid, " + small + "): a budget is never reduced"),
            std::string::npos) << r.err;
  r = runAmos({"merge", t.path() + "/m4", column, small, "--allow-incomplete", "--time-limit", "90"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("more than the merge's 90 s (--time-limit)"), std::string::npos) << r.err;
  ASSERT_EQ(runAmos(weights(noisy, "0.02", "60", {"--noise", "0.03"})).exit_code, 0);
  r = runAmos({"merge", t.path() + "/m5", ref, noisy, "--allow-incomplete"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(noisy + " was made with a different configuration than " + ref + " (noise: 0.02 vs 0.03)"),
            std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(t.path() + "/m3") || std::filesystem::exists(t.path() + "/m4") ||
               std::filesystem::exists(t.path() + "/m5"));
  const std::string trials = t.path() + "/heatmap";
  ASSERT_EQ(runAmos({"run", "heatmap", "--heights", "0.02", "--gaits", "wave", "--configs", "off", "--trials", "1",
                     "--time-limit", "2", "--rho1", "0.1", "--energy-resolution", "period", "--out", trials})
                .exit_code, 0);
  r = runAmos({"merge", t.path() + "/m6", trials, "--time-limit", "4"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--time-limit raises the budget of learning runs"), std::string::npos) << r.err;
}

TEST(Run, BadExperimentFileOrGridGetsAClearError) {
  TempDir t;
  auto expect2 = [&](std::vector<std::string> args, const std::string& what) {
    args.push_back("--out");
    args.push_back(t.path() + "/x");
    const Result r = runAmos(args, 60);
    EXPECT_EQ(r.exit_code, 2) << what << ": " << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
  };
  writeFile(t.path() + "/bad.json", R"({"experiment": "heatmap", "heigths_m": [0.02]})");
  expect2({"run", "--experiment-file", t.path() + "/bad.json"}, "heigths_m");
  writeFile(t.path() + "/bad2.json", "{\"experiment\": ");
  expect2({"run", "--experiment-file", t.path() + "/bad2.json"}, "not valid JSON");
  expect2({"run", "heatmap", "--heights", "8", "--rho1", "0.1"}, "metres");
  expect2({"run", "heatmap", "--gaits", "wave,gallop", "--rho1", "0.1"}, "gallop");
  expect2({"run", "heatmap", "--heights", "0.02,,0.05", "--rho1", "0.1"}, "empty entry");
  expect2({"run", "heatmap", "--shard", "2/2", "--rho1", "0.1"}, "--shard");
  expect2({"run", "complex", "--obstacles", "step8,cliff"}, "cliff");
  expect2({"run", "dance"}, "unknown experiment");
  expect2({"run", "heatmap", "--weights", t.path() + "/none.json"}, "learned-weights table");
  expect2({"run", "weights", "--experiment-file", t.path() + "/bad.json"}, "heigths_m");
}

TEST(Weights, LearnedTableIsUsedByLaterTrials) {
  TempDir t;
  const std::string w = t.path() + "/weights";
  // 2 cells x 2 runs of short learning (real runs; rho1 grows when the reflex fires)
  Result r = runAmos({"run", "weights", "--heights", "0.06,0.10", "--gaits", "wave", "--trials", "2", "--convergence-time",
                   "20", "--time-limit", "60", "--episode-limit", "30", "--jobs", "2", "--out", w});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(std::filesystem::exists(w + "/weights.json"));
  const amos::app::WeightsTable table = amos::app::loadWeights(w + "/weights.json");
  ASSERT_EQ(table.cells.size(), 2u);
  EXPECT_EQ(table.cells[0].n, 2);
  // the table's cell values are the statistics of its records
  for (const amos::app::WeightsCell& c : table.cells) {
    std::vector<double> v;
    for (const json& rec : records(w))
      if (std::abs(rec["params"]["h_m"].get<double>() - c.h_m) < 1e-9 &&
          (c.basis == "all" || rec["outcome"] == "converged"))
        v.push_back(rec["rho1"].get<double>());
    ASSERT_FALSE(v.empty());
    double mean = 0;
    for (double x : v) mean += x / double(v.size());
    EXPECT_NEAR(c.mean, mean, 1e-12);
  }
  // amos trial --bjc ico without --rho1: the table at the obstacle's h and the gait's c
  r = runAmos({"trial", "--weights", w + "/weights.json", "--obstacle", "step:h=0.08,d=0.3", "--time-limit", "1",
            "--energy-resolution", "period", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string last = r.out.substr(r.out.rfind('\n', r.out.size() - 2) + 1);
  const json s = json::parse(last);
  EXPECT_NEAR(s["rho1"].get<double>(), table.lookup(0.08, 0.03), 1e-12);
  EXPECT_NE(s["rho1_source"].get<std::string>().find("weights.json"), std::string::npos);
  // an explicit --rho1 wins
  r = runAmos({"trial", "--rho1", "0.5", "--time-limit", "1", "--energy-resolution", "period", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out.substr(r.out.rfind('\n', r.out.size() - 2) + 1))["rho1"], 0.5);
  // the heatmap takes the learned rho1 (x5 for learned-x5) from the table
  const std::string h = t.path() + "/heatmap";
  r = runAmos({"run", "heatmap", "--heights", "0.08", "--gaits", "wave", "--configs", "learned,learned-x5", "--trials", "1",
            "--time-limit", "1", "--energy-resolution", "period", "--weights", w + "/weights.json", "--out", h});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const json& rec : records(h)) {
    EXPECT_NEAR(rec["params"]["rho1"].get<double>(), table.lookup(0.08, 0.03), 1e-12);
    EXPECT_EQ(rec["params"]["omega"], rec["params"]["config"] == "learned" ? 1.0 : 5.0);
  }
  const json m = json::parse(readFile(h + "/manifest.json"));
  EXPECT_EQ(m["data"]["weights"]["fnv1a"], amos::records::fileHash(w + "/weights.json"));
  EXPECT_EQ(m["data"]["weights"]["path"], "../weights/weights.json");  // outside the data directory: relative to it
  EXPECT_EQ(m["data"]["description"]["path"], "data/amos2.json");
  EXPECT_EQ(m["data"]["electrical"]["path"], "data/servo_electrical.json");
  EXPECT_EQ(r.err.find("does not cover"), std::string::npos) << r.err;
  // a grid (or a trial) the table does not cover says so: the lookup takes the nearest cells
  r = runAmos({"run", "heatmap", "--heights", "0.08", "--gaits", "wave,fast-tripod", "--configs", "learned", "--trials",
               "1", "--weights", w + "/weights.json", "--list"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("does not cover 1 of the 2 (h, c) points of this grid"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("c = 0.18: outside the table's cells"), std::string::npos) << r.err;
  r = runAmos({"trial", "--weights", w + "/weights.json", "--gait", "fast-tripod", "--obstacle", "step:h=0.08,d=0.3",
               "--time-limit", "0.5", "--energy-resolution", "period", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("amos trial: warning: rho1 from"), std::string::npos) << r.err;
  EXPECT_NE(json::parse(r.out.substr(r.out.rfind('\n', r.out.size() - 2) + 1))["rho1_source"].get<std::string>().find(
                amos::app::kUncoveredNote),
            std::string::npos);
}

// The shipped table (issue #14) is the default: the README's example climbs the 8 cm step.
TEST(ShippedTable, IsTheDefaultAndTheReadmeExampleClimbs8cm) {
  const std::string shipped = std::string(AMOS_DATA_DIR) + "/learned_weights.json";
  const amos::app::WeightsTable table = amos::app::loadWeights(shipped);
  EXPECT_EQ(table.outsideCells(0.08, 0.03), "");
  const Result r = runAmos(
      {"trial", "--gait", "wave", "--obstacle", "step:h=0.08", "--time-limit", "180", "--energy-resolution", "period", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json s = json::parse(r.out.substr(r.out.rfind('\n', r.out.size() - 2) + 1));
  EXPECT_NE(s["rho1_source"].get<std::string>().find("learned_weights.json at h = 0.08 m, c = 0.03"), std::string::npos)
      << s["rho1_source"];
  EXPECT_DOUBLE_EQ(s["rho1"].get<double>(), table.lookup(0.08, 0.03));
  EXPECT_GT(s["rho1"].get<double>(), 0.05);
  EXPECT_EQ(s["at_obstacle"], "climbed") << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
}

// --quick end to end (label long): the weights experiment's small grid.
TEST(Quick, WeightsEndToEnd) {
  TempDir t;
  const std::string out = t.path() + "/q";
  const Result r = runAmos({"run", "weights", "--quick", "--jobs", "2", "--out", out}, 1700);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(records(out).size(), 4u);
  const amos::app::WeightsTable table = amos::app::loadWeights(out + "/weights.json");
  EXPECT_EQ(table.cells.size(), 4u);
  EXPECT_TRUE(std::filesystem::exists(out + "/tables/weights.csv"));
  EXPECT_TRUE(std::filesystem::exists(out + "/tables/weights.md"));
}
