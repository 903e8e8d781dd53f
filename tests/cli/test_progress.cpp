// Long commands report progress on stderr when it is not a terminal: one plain line per
// interval of wall time ($AMOS_PROGRESS_INTERVAL, shortened here), with simulated and wall
// times named as such; stdout stays clean (one JSON document under --json).
#include <gtest/gtest.h>
#include <stdlib.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "Subprocess.h"

using namespace amos::clitest;

namespace {

std::vector<std::string> linesStartingWith(const std::string& text, const std::string& prefix) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (l.rfind(prefix, 0) == 0) out.push_back(l);
  return out;
}

struct ProgressEnv {
  explicit ProgressEnv(const char* v) { setenv("AMOS_PROGRESS_INTERVAL", v, 1); }
  ~ProgressEnv() { unsetenv("AMOS_PROGRESS_INTERVAL"); }
};

}  // namespace

TEST(Progress, LearnPrintsLinesWithSimulatedAndWallTime) {
  ProgressEnv env("0.05");
  TempDir d;
  const RunResult r = runAmos({"learn", "--max-time", "40", "--json"}, 300.0, d.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json j;
  EXPECT_NO_THROW(j = nlohmann::json::parse(r.out)) << r.out;
  const auto lines = linesStartingWith(r.err, "learn: ");
  ASSERT_GE(lines.size(), 2u) << r.err;
  for (const std::string& l : lines) {
    EXPECT_NE(l.find(" s simulated of 40.0"), std::string::npos) << l;
    EXPECT_NE(l.find(" approach"), std::string::npos) << l;
    EXPECT_NE(l.find("rho1 "), std::string::npos) << l;
    EXPECT_NE(l.find(" wall"), std::string::npos) << l;
    EXPECT_EQ(l.find('\r'), std::string::npos) << "no live line when stderr is a pipe";
  }
  // The closing line says which time is which.
  EXPECT_NE(r.err.find("s simulated, "), std::string::npos) << r.err;
}

TEST(Progress, TrialPrintsLinesAgainstItsTimeLimit) {
  ProgressEnv env("0.05");
  TempDir d;
  const RunResult r = runAmos({"trial", "--time-limit", "20"}, 300.0, d.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = linesStartingWith(r.err, "trial: ");
  ASSERT_GE(lines.size(), 2u) << r.err;
  EXPECT_NE(lines.front().find(" s simulated of 20.0 ("), std::string::npos) << lines.front();
  EXPECT_NE(lines.front().find("advanced "), std::string::npos) << lines.front();
  EXPECT_EQ(r.out.rfind("outcome ", 0), 0u) << "the result line stays on stdout: " << r.out;
}

TEST(Progress, ZeroIntervalTurnsTheLinesOff) {
  ProgressEnv env("0");
  TempDir d;
  const RunResult r = runAmos({"trial", "--time-limit", "5"}, 300.0, d.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(linesStartingWith(r.err, "trial: ").empty()) << r.err;
}

TEST(Progress, ShortCommandsStaySilentAtTheDefaultInterval) {
  unsetenv("AMOS_PROGRESS_INTERVAL");
  TempDir d;
  const RunResult r = runAmos({"trial", "--time-limit", "1"}, 300.0, d.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(linesStartingWith(r.err, "trial: ").empty()) << r.err;
}
