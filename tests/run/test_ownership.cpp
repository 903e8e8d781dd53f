// One process owns a results directory, a trial's output directory, an emulator's link
// (docs/reliability.md, second round): a second process is refused naming the holder, the
// first finishes undisturbed; an emulator removes its link only while it is its own.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <thread>

#include "SameResults.h"
#include "tests/bridge/PtySkip.h"

using namespace amos::runtest;
using nlohmann::json;

namespace {

std::string linkTarget(const std::string& path) {
  std::error_code ec;
  const auto t = std::filesystem::read_symlink(path, ec);
  return ec ? "" : t.string();
}

}  // namespace

TEST(Ownership, SecondRunOnOneResultsDirectoryIsRefused) {
  TempDir t;
  const std::string out = t.path() + "/r";
  const pid_t first = spawnAmos(tinyRun(out), t.path() + "/first");
  ASSERT_TRUE(waitFor([&] { return readFile(out + "/.lock").find("pid ") == 0; }, 60));
  const Result second = runAmos(tinyRun(out), 60);
  EXPECT_EQ(second.exit_code, 1) << second.err;
  EXPECT_NE(second.err.find("results directory " + out + " is in use by pid " + std::to_string(first)), std::string::npos)
      << second.err;
  EXPECT_NE(second.err.find("amos run heatmap"), std::string::npos) << "the holder's command: " << second.err;
  const Result r = waitAmos(first, t.path() + "/first", 300);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(readFile(out + "/manifest.json"))["sessions"].size(), 1u);
  expectSameResults(out, tinyReference());
  // the lock went with the first process: a later run takes it and finds nothing to do
  const Result again = runAmos(tinyRun(out), 60);
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("8 already done, 0 to run"), std::string::npos) << again.err;
}

TEST(Ownership, SecondTrialOnOneOutputDirectoryIsRefused) {
  TempDir t;
  const std::string out = t.path() + "/trial";
  const std::vector<std::string> args = {"trial", "--time-limit", "12", "--energy-resolution", "period", "--out", out};
  const pid_t first = spawnAmos(args, t.path() + "/first");
  ASSERT_TRUE(waitFor([&] { return readFile(out + "/.lock").find("pid ") == 0; }, 60));
  const Result second = runAmos(args, 60);
  const Result r = waitAmos(first, t.path() + "/first", 120);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(second.exit_code, 1) << second.err;
  EXPECT_NE(second.err.find("--out " + out + " is in use by pid " + std::to_string(first)), std::string::npos)
      << second.err;
  EXPECT_TRUE(std::filesystem::exists(out + "/timeseries.csv"));
  EXPECT_TRUE(std::filesystem::exists(out + "/summary.json"));
  expectNoTemporaries(out);
}

TEST(Ownership, EmulatorRemovesOnlyItsOwnLink) {
  AMOS_SKIP_WITHOUT_PTY();
  TempDir t;
  const std::string link = t.path() + "/robot";
  const pid_t first = spawnAmos({"emulate", "--pacing", "lockstep", "--link", link}, t.path() + "/first");
  ASSERT_TRUE(waitFor([&] { return linkTarget(link).rfind("/dev/pts/", 0) == 0; }, 60));
  const std::string pty = linkTarget(link);
  // a second emulator on the same link is refused and leaves it alone
  const Result second = runAmos({"emulate", "--pacing", "lockstep", "--link", link}, 60);
  EXPECT_EQ(second.exit_code, 1) << second.err;
  EXPECT_NE(second.err.find("--link " + link + " is in use by pid " + std::to_string(first)), std::string::npos)
      << second.err;
  EXPECT_EQ(linkTarget(link), pty);
  ::kill(first, SIGTERM);
  Result r = waitAmos(first, t.path() + "/first", 60);
  EXPECT_EQ(r.signal, 0) << r.err;
  EXPECT_FALSE(std::filesystem::is_symlink(link)) << "its own link is removed at exit";
  // a link replaced while the emulator ran (by someone else) survives its exit
  const pid_t third = spawnAmos({"emulate", "--pacing", "lockstep", "--link", link}, t.path() + "/third");
  ASSERT_TRUE(waitFor([&] { return linkTarget(link).rfind("/dev/pts/", 0) == 0; }, 60));
  std::filesystem::remove(link);
  std::filesystem::create_symlink("/dev/null", link);
  ::kill(third, SIGTERM);
  r = waitAmos(third, t.path() + "/third", 60);
  EXPECT_EQ(r.signal, 0) << r.err;
  EXPECT_EQ(linkTarget(link), "/dev/null") << "another owner's link was removed";
}

// A link inside an output directory (planted, or left by a copy) would send amos's write
// wherever it points (issue 33, class 2): the output is refused naming the link, exit 1, and
// the file or directory it points to is left as it was.
TEST(Ownership, LinksInsideOutputDirectoriesAreRefusedAndNothingOutsideIsWritten) {
  namespace fs = std::filesystem;
  TempDir t;
  const std::vector<std::string> run = {"run", "heatmap", "--heights", "0.02", "--gaits", "wave", "--configs", "off",
                                        "--trials", "1", "--time-limit", "1", "--rho1", "0.1", "--energy-resolution",
                                        "period", "--series", "all"};
  const std::vector<std::string> trial = {"trial", "--time-limit", "1", "--energy-resolution", "period"};
  const struct {
    const char* name;
    const std::vector<std::string>& command;
    const char* link;  // inside the output directory
    bool to_dir;       // the link points to a directory (else to a file)
    bool results;      // in a results directory of this run, its records removed (they run again)
  } cases[] = {
      {"run_lock", run, ".lock", false, true},
      {"run_fresh_lock", run, ".lock", false, false},
      {"run_records", run, "records.jsonl", false, false},
      {"run_manifest", run, "manifest.json", false, false},
      {"run_tables", run, "tables", true, true},
      {"run_series", run, "series", true, true},
      {"trial_lock", trial, ".lock", false, false},
      {"trial_timeseries", trial, "timeseries.csv", false, false},
      {"trial_part", trial, "timeseries.csv.part", false, false},
      {"trial_summary", trial, "summary.json", false, false},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string out = t.path() + "/" + c.name, victim = t.path() + "/" + c.name + "_outside";
    std::vector<std::string> args = c.command;
    args.insert(args.end(), {"--out", out});
    fs::create_directories(out);
    if (c.results) {
      ASSERT_EQ(runAmos(args, 120).exit_code, 0);
      fs::remove(out + "/records.jsonl");
      fs::remove_all(out + "/" + c.link);
    }
    // records.jsonl: an empty file, which a directory without a manifest may have
    const std::string text = std::string(c.link) == "records.jsonl" ? "" : "the user's own file\n";
    if (c.to_dir) fs::create_directories(victim);
    else writeFile(victim, text);
    fs::create_symlink(victim, out + "/" + c.link);
    const Result r = runAmos(args, 120);
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find(out + "/" + c.link), std::string::npos) << r.err;
    if (std::string(c.link) != "manifest.json") {  // read as the manifest first: not one
      EXPECT_NE(r.err.find("is a symbolic link"), std::string::npos) << r.err;
    }
    EXPECT_TRUE(fs::is_symlink(out + "/" + c.link));
    if (c.to_dir) EXPECT_TRUE(fs::is_empty(victim)) << "written through the link";
    else EXPECT_EQ(readFile(victim), text) << "written through the link";
  }
}
