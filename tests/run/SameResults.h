// A tiny real experiment and the comparison of two results directories of it, for the tests
// that interrupt `amos run` (signals, a full disk) and resume: the resumed directory must
// hold what an uninterrupted run writes.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "RunHelpers.h"

namespace amos::runtest {

// Polls cond every 5 ms until it holds (true) or seconds have passed (false).
inline bool waitFor(const std::function<bool()>& cond, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!cond()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

// 8 trials of 3 simulated seconds (a few seconds in all), one job by default.
inline std::vector<std::string> tinyRun(const std::string& out, std::vector<std::string> extra = {}) {
  std::vector<std::string> a = {"run",     "heatmap", "--heights", "0.02",        "--gaits",   "wave,tetrapod",
                                "--configs", "learned,off",         "--trials",    "2",         "--time-limit",
                                "3",       "--rho1",  "0.1",       "--energy-resolution",       "period", "--out", out};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

// The uninterrupted run of tinyRun, made once per test process.
inline const std::string& tinyReference() {
  static TempDir dir;
  static std::string out;
  if (out.empty()) {
    out = dir.path() + "/reference";
    const Result r = runAmos(tinyRun(out, {"--jobs", "2"}));
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }
  return out;
}

// Deterministic (docs/results.md): every record field but the wall-clock ones, by key (the
// order of lines depends on the jobs), and the tables byte for byte.
inline void expectSameResults(const std::string& dir, const std::string& reference) {
  auto byKey = [](const std::string& d) {
    std::map<std::string, nlohmann::json> m;
    for (nlohmann::json r : records(d)) {
      r.erase("wall_s");
      r.erase("cpu_s");
      EXPECT_FALSE(m.count(r["key"])) << "duplicate record " << r["key"] << " in " << d;
      m[r["key"]] = r;
    }
    return m;
  };
  EXPECT_EQ(byKey(dir), byKey(reference));
  EXPECT_EQ(lineCount(dir + "/records.jsonl"), lineCount(reference + "/records.jsonl"));
  for (const auto& e : std::filesystem::directory_iterator(reference + "/tables")) {
    const std::string rel = "tables/" + e.path().filename().string();
    EXPECT_EQ(readFile(dir + "/" + rel), readFile(reference + "/" + rel)) << rel;
  }
}

// records.jsonl is whole lines of JSON objects (no fragment, no glued records).
inline void expectCompleteRecords(const std::string& dir) {
  const std::string s = readFile(dir + "/records.jsonl");
  if (s.empty()) return;
  EXPECT_EQ(s.back(), '\n') << "records.jsonl ends in a partial line";
  for (size_t pos = 0, nl; (nl = s.find('\n', pos)) != std::string::npos; pos = nl + 1)
    EXPECT_NO_THROW(nlohmann::json::parse(s.substr(pos, nl - pos))) << "line: " << s.substr(pos, nl - pos);
}

// No temporary (NAME.tmp<pid>-<n>, .part) anywhere in dir.
inline void expectNoTemporaries(const std::string& dir) {
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    const std::string f = e.path().filename().string();
    EXPECT_TRUE(f.find(".tmp") == std::string::npos && f.find(".part") == std::string::npos) << "left " << e.path();
  }
}

}  // namespace amos::runtest
