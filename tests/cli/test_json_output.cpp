// `--json` makes stdout exactly one JSON document (the human lines go to stderr), so that
// `amos trial --json | jq` works; without it the human lines stay on stdout.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "Subprocess.h"

using namespace amos::clitest;

namespace {

void expectOneDocument(const std::vector<std::string>& args, const char* field) {
  TempDir d;
  const RunResult r = runAmos(args, 120.0, d.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json j;
  ASSERT_NO_THROW(j = nlohmann::json::parse(r.out)) << "stdout is not one JSON document:\n" << r.out;
  EXPECT_TRUE(j.is_object());
  EXPECT_TRUE(j.contains(field)) << r.out;
  EXPECT_FALSE(r.err.empty()) << "the human lines should be on stderr";
}

}  // namespace

TEST(JsonOutput, TrialStdoutIsOneDocument) { expectOneDocument({"trial", "--time-limit", "1", "--json"}, "outcome"); }

TEST(JsonOutput, LearnStdoutIsOneDocument) {
  expectOneDocument({"learn", "--max-time", "5", "--convergence-time", "2", "--json"}, "rho1");
}

TEST(JsonOutput, BenchStdoutIsOneDocument) {
  expectOneDocument({"bench", "--seconds", "1", "--learning-seconds", "0", "--json"}, "breakdown_us_per_step");
}

TEST(JsonOutput, WithoutJsonTheHumanLinesStayOnStdout) {
  TempDir d;
  const RunResult r = runAmos({"trial", "--time-limit", "1"}, 120.0, d.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("outcome ", 0), 0u) << r.out;
}
