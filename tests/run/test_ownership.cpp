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
