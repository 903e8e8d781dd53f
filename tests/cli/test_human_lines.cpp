// What a person reads after a command: the trial's outcome in one clear word and the rho1 it
// used with where it came from; counts in the singular where they are one; numbers without
// std::to_string's six zeros; and no .lock left in an --out directory by a clean exit.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "tests/cli/Subprocess.h"

namespace amos::clitest {
namespace {

TEST(HumanLines, ATrialWithoutAGoalCompletesAndNamesItsRho1) {
  TempDir d;
  const std::string out = d.path() + "/t";
  const RunResult r = runAmos({"trial", "--obstacle", "step:h=0.08", "--time-limit", "1", "--out", out}, 120.0, d.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("outcome completed after 1.000 s simulated", 0), 0u) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("\nrho1 [0-9.]+ from [^\n]*learned_weights.json at h = 0.08 m, c = 0.03\n")))
      << r.out;
  EXPECT_EQ(nlohmann::json::parse(readFile(out + "/summary.json"))["outcome"], "completed");
  EXPECT_EQ(listFiles(out), (std::vector<std::string>{"summary.json", "timeseries.csv"})) << "a .lock left behind?";
}

TEST(HumanLines, AGivenRho1IsNamedAsGiven) {
  TempDir d;
  const RunResult r = runAmos({"trial", "--rho1", "0.5", "--omega", "5", "--time-limit", "0.5"}, 120.0, d.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\nrho1 0.5 x omega 5 (given with --rho1)\n"), std::string::npos) << r.out;
  const RunResult off = runAmos({"trial", "--bjc", "off", "--time-limit", "0.5"}, 120.0, d.path());
  ASSERT_EQ(off.exit_code, 0) << off.err;
  EXPECT_EQ(off.out.find("rho1"), std::string::npos) << "no rho1 without BJC: " << off.out;
}

TEST(HumanLines, LearnCountsAndSecondsReadAsWords) {
  TempDir d;
  const RunResult r = runAmos({"learn", "--max-time", "3", "--convergence-time", "10", "--out", d.path() + "/l"}, 120.0, d.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("(time budget of 3 s used up before convergence)"), std::string::npos) << r.out;
  EXPECT_FALSE(std::regex_search(r.out, std::regex("\\b1 (approaches|reflexes|successes)\\b"))) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("[0-9]+ approach(es)? \\([0-9]+ reflex(es)?, [0-9]+ success(es)?\\)")))
      << r.out;
  EXPECT_EQ((r.out + r.err).find("000000"), std::string::npos) << r.out << r.err;
  EXPECT_EQ(listFiles(d.path() + "/l"), (std::vector<std::string>{"learning.csv", "rho1.json", "summary.json"}));
}

}  // namespace
}  // namespace amos::clitest
