// SIGTERM, SIGINT and SIGHUP stop `amos run` cleanly (docs/reliability.md, second and third
// rounds): no new run
// starts, runs in flight are dropped, records.jsonl holds whole records, the manifest says
// incomplete, stderr gives the count and the resume command, the exit code is 128 + signo;
// resuming gives the results of an uninterrupted run. `amos report` leaves no temporary.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <thread>

#include "SameResults.h"
#include "tests/bridge/PtySkip.h"

using namespace amos::runtest;
using nlohmann::json;

namespace {

const char* nameOf(int signo) { return signo == SIGINT ? "SIGINT" : signo == SIGHUP ? "SIGHUP" : "SIGTERM"; }

std::string linkTarget(const std::string& path) {
  std::error_code ec;
  const auto t = std::filesystem::read_symlink(path, ec);
  return ec ? "" : t.string();
}

std::string joined(const std::vector<std::string>& args) {
  std::string s = AMOS_EXE;
  for (const std::string& a : args) s += " " + a;
  return s;
}

}  // namespace

// One directory stopped three times (before the first record, after 2, after 5; SIGTERM,
// SIGINT, SIGHUP: a lost terminal stops as SIGTERM does), then resumed to the end.
TEST(Signals, StoppedRunsResumeToTheUninterruptedResults) {
  TempDir t;
  const std::string out = t.path() + "/stopped";
  const std::vector<std::string> args = tinyRun(out, {"--jobs", "1"});
  const struct {
    long after_records;
    int signo;
  } points[] = {{0, SIGTERM}, {2, SIGINT}, {5, SIGHUP}};
  long before = 0;
  size_t sessions = 0;
  for (const auto& p : points) {
    ++sessions;
    SCOPED_TRACE("signal " + std::to_string(p.signo) + " after " + std::to_string(p.after_records) + " records");
    const std::string log = t.path() + "/log" + std::to_string(p.after_records);
    const pid_t pid = spawnAmos(args, log);
    // the session has started (signal handlers installed) when the manifest has its entry
    ASSERT_TRUE(waitFor(
        [&] {
          try {
            const json m = json::parse(readFile(out + "/manifest.json"));
            return m["sessions"].size() == sessions && lineCount(out + "/records.jsonl") >= p.after_records;
          } catch (const std::exception&) {
            return false;
          }
        },
        120));
    ::kill(pid, p.signo);
    const Result r = waitAmos(pid, log, 120);
    EXPECT_EQ(r.exit_code, 128 + p.signo) << r.err;
    EXPECT_NE(r.err.find(std::string("stopped by ") + nameOf(p.signo)), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("resume with:\n  " + joined(args)), std::string::npos) << r.err;
    expectCompleteRecords(out);
    expectNoTemporaries(out);
    const long n = lineCount(out + "/records.jsonl");
    EXPECT_GE(n, std::max(before, p.after_records));
    EXPECT_LT(n, 8) << "finished before the signal";
    EXPECT_NE(r.err.find(std::to_string(n) + "/8 runs recorded"), std::string::npos) << r.err;
    const json m = json::parse(readFile(out + "/manifest.json"));
    EXPECT_EQ(m["complete"], false);
    EXPECT_TRUE(m["finished"].is_null());
    EXPECT_EQ(m["records"], n);
    EXPECT_EQ(m["sessions"].back()["stopped"], nameOf(p.signo));
    before = n;
  }
  const Result r = runAmos(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find(std::to_string(before) + " already done"), std::string::npos) << r.err;
  const json m = json::parse(readFile(out + "/manifest.json"));
  EXPECT_EQ(m["complete"], true);
  EXPECT_EQ(m["sessions"].size(), 4u);
  expectSameResults(out, tinyReference());
}

// amos report stopped while it writes its bundle: no bundle, no temporary, exit 143.
TEST(Signals, InterruptedReportLeavesNoTemporaryBundle) {
  const std::string& results = tinyReference();
  TempDir t;
  const std::string bundle = t.path() + "/bundle";
  const std::string log = t.path() + "/report";
  const pid_t pid = spawnAmos({"report", results, "--out", bundle}, log);
  auto tempExists = [&] {
    for (const auto& e : std::filesystem::directory_iterator(t.path()))
      if (e.path().filename().string().rfind("bundle.tmp-", 0) == 0) return true;
    return false;
  };
  const bool started = waitFor(tempExists, 60);
  ::kill(pid, SIGTERM);
  const Result r = waitAmos(pid, log, 60);
  if (!started || r.exit_code == 0) GTEST_SKIP() << "the report finished before the signal";
  EXPECT_EQ(r.exit_code, 143) << r.err;
  EXPECT_NE(r.err.find("stopped by SIGTERM"), std::string::npos) << r.err;
  EXPECT_FALSE(tempExists());
  EXPECT_FALSE(std::filesystem::exists(bundle));
}

// SIGHUP (its terminal or ssh session lost) stops amos emulate as SIGTERM does: exit 0, its
// link removed (the default action left it dangling).
TEST(Signals, HangupStopsTheEmulatorAndRemovesItsLink) {
  AMOS_SKIP_WITHOUT_PTY();
  TempDir t;
  const std::string link = t.path() + "/robot";
  const pid_t pid = spawnAmos({"emulate", "--pacing", "lockstep", "--link", link}, t.path() + "/emu");
  ASSERT_TRUE(waitFor([&] { return linkTarget(link).rfind("/dev/pts/", 0) == 0; }, 60));
  ::kill(pid, SIGHUP);
  const Result r = waitAmos(pid, t.path() + "/emu", 60);
  EXPECT_EQ(r.signal, 0) << r.err;
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("stopped by signal"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::is_symlink(link)) << "the link was left behind";
}
