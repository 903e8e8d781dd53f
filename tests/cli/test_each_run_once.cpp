// Issue 16, classes 6 and 8 through the built amos: merge reads a directory given twice once
// and counts a run found in a merged directory and in its shard once; report says so in its
// notices; validate skips a cut last line of a robot log with a warning, as run and report
// skip a partial last line of records.jsonl (docs/reliability.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/cli/Subprocess.h"

namespace amos::clitest {
namespace {

long lines(const std::string& text) { return std::count(text.begin(), text.end(), '\n'); }

TEST(EachRunOnce, MergeAndReportCountARunOnceWhateverTheyAreGiven) {
  TempDir t;
  const std::string d = t.path();
  for (const char* shard : {"0/2", "1/2"}) {
    const RunResult r = runAmos({"run", "weights", "--quick", "--heights", "0.05,0.08", "--gaits", "wave", "--trials",
                                 "1", "--time-limit", "2", "--jobs", "1", "--shard", shard, "--out",
                                 d + "/shard-" + std::string(1, shard[0])},
                                120.0);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  // The same shard twice: read once.
  RunResult m = runAmos({"merge", d + "/merged", d + "/shard-0", d + "/shard-1", d + "/shard-0/"}, 60.0);
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_NE(m.err.find("amos merge: note: " + d + "/shard-0/ is the same directory as " + d + "/shard-0; read once"),
            std::string::npos)
      << m.err;
  EXPECT_EQ(lines(readFile(d + "/merged/records.jsonl")), 2);
  // A merged directory with one of its shards (as RESULTS/* lists the Slurm layout).
  m = runAmos({"merge", d + "/again", d + "/merged", d + "/shard-0", d + "/shard-1"}, 60.0);
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_NE(m.err.find("amos merge: note: 1 record of " + d + "/shard-0 is also in " + d + "/merged (identical)"),
            std::string::npos)
      << m.err;
  EXPECT_EQ(readFile(d + "/again/records.jsonl"), readFile(d + "/merged/records.jsonl"));
  EXPECT_EQ(nlohmann::json::parse(readFile(d + "/again/manifest.json"))["records"], 2);

  // amos report over all of them: each run once, said in the notices.
  const RunResult r = runAmos({"report", d + "/merged", d + "/shard-0", d + "/shard-1", d + "/merged", "--out", d + "/b"}, 120.0);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json bm = nlohmann::json::parse(readFile(d + "/b/manifest.json"));
  std::string notices;
  for (const auto& n : bm["notices"]) notices += n.get<std::string>() + "\n";
  // The bundle names the inputs relative to the directory holding them (no absolute path in a
  // bundle); stderr names them as given.
  EXPECT_NE(notices.find("shard-0: 1 record is also in merged/records.jsonl"), std::string::npos) << notices;
  EXPECT_NE(notices.find("shard-1: 1 record is also in merged/records.jsonl"), std::string::npos) << notices;
  EXPECT_NE(notices.find("merged: the same directory as merged; read once"), std::string::npos) << notices;
  EXPECT_EQ(notices.find(d + "/"), std::string::npos) << notices;
  EXPECT_NE(r.err.find("amos report: notice: " + d + "/shard-0: 1 record is also in"), std::string::npos) << r.err;
  // The same bundle as from the merged directory alone, but for the notices and inputs.
  const RunResult alone = runAmos({"report", d + "/merged", "--out", d + "/b1"}, 120.0);
  ASSERT_EQ(alone.exit_code, 0) << alone.err;
  for (const char* f : {"figures/fig9.csv", "figures/fig10.csv"}) {
    if (exists(d + "/b1/" + f)) {
      EXPECT_EQ(readFile(d + "/b/" + f), readFile(d + "/b1/" + f)) << f;
    }
  }
}

// The same run computed in two sessions (a 5-trial directory and the 20-trial run that
// repeats its first runs) has other timings but the same results: counted once, the first
// kept (records/SameRun.h).
TEST(EachRunOnce, ARunComputedTwiceMergesOnceWhateverItsTimings) {
  TempDir t;
  const std::string d = t.path();
  for (const char* dir : {"/first", "/again"}) {
    const RunResult r = runAmos({"run", "weights", "--quick", "--heights", "0.05", "--gaits", "wave", "--trials", "1",
                                 "--time-limit", "2", "--jobs", "1", "--out", d + dir},
                                120.0);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const RunResult m = runAmos({"merge", d + "/merged", d + "/first", d + "/again"}, 60.0);
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_NE(m.err.find("amos merge: note: 1 record of " + d + "/again is also in " + d + "/first (identical)"),
            std::string::npos)
      << m.err;
  EXPECT_EQ(readFile(d + "/merged/records.jsonl"), readFile(d + "/first/records.jsonl"));
  // A changed result is still a conflict.
  std::string changed = readFile(d + "/again/records.jsonl");
  const size_t at = changed.find("\"rho1\":");
  ASSERT_NE(at, std::string::npos);
  changed.insert(at + 7, "1");
  writeFile(d + "/again/records.jsonl", changed);
  const RunResult c = runAmos({"merge", d + "/conflict", d + "/first", d + "/again"}, 60.0);
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_NE(c.err.find("recorded differently"), std::string::npos) << c.err;
}

TEST(PartialLastLine, ValidateSkipsACutLastRecordWithAWarning) {
  TempDir t;
  const std::string ok = readFile(std::string(AMOS_DATA_DIR) + "/../tests/fuzz/corpus/robot_log/robot_wave.csv");
  ASSERT_FALSE(ok.empty());
  writeFile(t.path() + "/ok.csv", ok);
  const std::string cut = ok.substr(ok.rfind('\n', ok.size() - 2) + 1, 17);  // a record cut after 17 bytes
  writeFile(t.path() + "/cut.csv", ok + cut);
  const RunResult full = runAmos({"validate", t.path() + "/ok.csv"}, 60.0);
  ASSERT_EQ(full.exit_code, 0) << full.err;
  const RunResult r = runAmos({"validate", t.path() + "/cut.csv"}, 60.0);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("amos validate: warning: " + t.path() + "/cut.csv: skipped a partial last line (17 bytes"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(full.err.find("partial"), std::string::npos) << full.err;
  auto withoutPath = [](std::string s, const std::string& path) {
    for (size_t p; (p = s.find(path)) != std::string::npos;) s.replace(p, path.size(), "LOG");
    return s;
  };
  // The cut record changes nothing.
  EXPECT_EQ(withoutPath(r.out, t.path() + "/cut.csv"), withoutPath(full.out, t.path() + "/ok.csv"));
}

}  // namespace
}  // namespace amos::clitest
