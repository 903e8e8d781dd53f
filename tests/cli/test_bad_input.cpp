// Bad input to every option of every amos subcommand (table below): each case must exit
// with 2 (usage) or 1 (runtime), print one line on stderr that names the problem, and
// never crash, abort, print a stack trace, hang, or leave a result file behind.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <iostream>
#include <map>
#include <sstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/cli/Subprocess.h"

namespace amos::clitest {
namespace {

struct BadInput {
  const char* name;               // test name
  std::vector<std::string> args;  // {tmp}: the suite's file dir, {case}: this case's dir
  int exit_code;                  // 2 usage, 1 runtime
  const char* mentions;           // the first stderr line must contain this
  bool one_line = true;           // false: a usage listing may follow (unknown command)
  // "cmd" or "cmd --option": skip the case while that subcommand or option does not exist
  // (subcommands and options still being added by others).
  const char* needs = nullptr;
};

void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

std::string repeat(const std::string& s, int n, const char* sep) {
  std::string out;
  for (int i = 0; i < n; ++i) out += (i ? sep : "") + s;
  return out;
}

const std::vector<BadInput>& cases() {
  static const std::vector<BadInput> kCases = {
      // ---- amos (no subcommand)
      {"NoCommand", {}, 2, "missing command", false},
      {"UnknownCommand", {"fly"}, 2, "'fly'", false},
      {"UnknownTopOption", {"--bogus"}, 2, "'--bogus'", false},
      // ---- amos trial: controller and gait
      {"TrialUnknownController", {"trial", "--controller", "bogus"}, 2, "--controller"},
      {"TrialUnknownGait", {"trial", "--gait", "gallop"}, 2, "gallop"},
      {"TrialCZero", {"trial", "--c", "0"}, 2, "(0, 0.19]"},
      {"TrialCNegative", {"trial", "--c", "-0.1"}, 2, "(0, 0.19]"},
      {"TrialCAbove", {"trial", "--c", "0.2"}, 2, "(0, 0.19]"},
      {"TrialCNaN", {"trial", "--c", "nan"}, 2, "(0, 0.19]"},
      {"TrialCInf", {"trial", "--c", "inf"}, 2, "(0, 0.19]"},
      {"TrialCText", {"trial", "--c", "fast"}, 2, "--c"},
      {"TrialCEmpty", {"trial", "--c", ""}, 2, "--c"},
      {"TrialGaitAndC", {"trial", "--gait", "wave", "--c", "0.05"}, 2, "--gait or --c"},
      {"TrialOpenLoopWithGait", {"trial", "--controller", "open-loop", "--gait", "wave"}, 2, "--gait"},
      {"TrialOpenLoopWithRho1File", {"trial", "--controller", "open-loop", "--rho1-file", "{tmp}/rho1_ok.json"}, 2, "--rho1-file"},
      {"TrialUnknownBjc", {"trial", "--bjc", "on"}, 2, "--bjc"},
      {"TrialRho1Negative", {"trial", "--rho1", "-1"}, 2, "--rho1"},
      {"TrialRho1Huge", {"trial", "--rho1", "1e9"}, 2, "--rho1"},
      {"TrialRho1NaN", {"trial", "--rho1", "nan"}, 2, "--rho1"},
      {"TrialRho1AndFile", {"trial", "--rho1", "1", "--rho1-file", "{tmp}/rho1_ok.json"}, 2, "--rho1-file"},
      {"TrialOmegaNegative", {"trial", "--omega", "-1"}, 2, "--omega"},
      {"TrialOmegaHuge", {"trial", "--omega", "1e6"}, 2, "--omega"},
      {"TrialMuNegative", {"trial", "--learning", "--mu", "-0.01"}, 2, "--mu"},
      {"TrialMuHuge", {"trial", "--learning", "--mu", "100"}, 2, "--mu"},
      {"TrialMuNaN", {"trial", "--learning", "--mu", "nan"}, 2, "--mu"},
      {"TrialControlRateZero", {"trial", "--control-rate", "0"}, 2, "--control-rate"},
      {"TrialControlRateHuge", {"trial", "--control-rate", "1e6"}, 2, "--control-rate"},
      {"TrialControlRateOpenLoop", {"trial", "--controller", "open-loop", "--control-rate", "-5"}, 2, "--control-rate"},
      // ---- amos trial: trial limits and simulation
      {"TrialTimeLimitZero", {"trial", "--time-limit", "0"}, 2, "--time-limit"},
      {"TrialTimeLimitNegative", {"trial", "--time-limit", "-5"}, 2, "--time-limit"},
      {"TrialTimeLimitNaN", {"trial", "--time-limit", "nan"}, 2, "--time-limit"},
      {"TrialTimeLimitHuge", {"trial", "--time-limit", "1e9"}, 2, "--time-limit"},
      {"TrialTimeLimitOverflow", {"trial", "--time-limit", "1e400"}, 2, "--time-limit"},
      {"TrialDistanceNegative", {"trial", "--distance", "-1"}, 2, "--distance"},
      {"TrialDistanceHuge", {"trial", "--distance", "1e6"}, 2, "--distance"},
      {"TrialSeedNegative", {"trial", "--seed", "-1"}, 2, "--seed"},
      {"TrialSeedText", {"trial", "--seed", "abc"}, 2, "--seed"},
      {"TrialSeedOverflow", {"trial", "--seed", "99999999999999999999999"}, 2, "--seed"},
      {"TrialNoiseNegative", {"trial", "--noise", "-0.1"}, 2, "--noise"},
      {"TrialNoiseHuge", {"trial", "--noise", "2"}, 2, "--noise"},
      {"TrialMaxStepZero", {"trial", "--max-step", "0"}, 2, "--max-step"},
      {"TrialMaxStepHuge", {"trial", "--max-step", "1"}, 2, "--max-step"},
      {"TrialMaxStepNegative", {"trial", "--max-step", "-0.001"}, 2, "--max-step"},
      // ---- amos trial: obstacle specs
      {"ObstacleUnknownKind", {"trial", "--obstacle", "wall:h=0.1"}, 2, "'wall'"},
      {"ObstacleNegativeHeight", {"trial", "--obstacle", "step:h=-0.08"}, 2, "h=-0.08"},
      {"ObstacleZeroHeight", {"trial", "--obstacle", "step:h=0"}, 2, "h=0"},
      {"ObstacleAbsurdHeight", {"trial", "--obstacle", "step:h=5"}, 2, "h=5"},
      {"ObstacleOverflowHeight", {"trial", "--obstacle", "step:h=1e400"}, 2, "1e400"},
      {"ObstacleNaNHeight", {"trial", "--obstacle", "step:h=nan"}, 2, "nan"},
      {"ObstacleTextHeight", {"trial", "--obstacle", "step:h=high"}, 2, "high"},
      {"ObstacleUnknownKey", {"trial", "--obstacle", "step:h=0.08,width=2"}, 2, "'width'"},
      {"ObstacleMissingHeight", {"trial", "--obstacle", "step:d=0.5"}, 2, "'h'"},
      {"ObstacleEmptyValue", {"trial", "--obstacle", "step:h="}, 2, "key=value"},
      {"ObstacleDuplicateKey", {"trial", "--obstacle", "step:h=0.1,h=0.2"}, 2, "twice"},
      {"ObstacleNegativeDistance", {"trial", "--obstacle", "step:h=0.08,d=-1"}, 2, "d=-1"},
      {"ObstacleGarbage", {"trial", "--obstacle", ":::"}, 2, "key=value"},
      {"PenNoThickness", {"trial", "--obstacle", "pen:h=0.1,thickness=0"}, 2, "thickness"},
      {"HeteroBothZero", {"trial", "--obstacle", "hetero:left=0,right=0"}, 2, "left or right"},
      {"HeteroNegative", {"trial", "--obstacle", "hetero:left=-0.1,right=0.05"}, 2, "left=-0.1"},
      {"SlantedRightAngle", {"trial", "--obstacle", "slanted:h=0.08,angle=90"}, 2, "angle"},
      {"ValleyCentreAboveSides", {"trial", "--obstacle", "valley:h=0.05,centre=0.1"}, 2, "centre"},
      {"ValleyTooWide", {"trial", "--obstacle", "valley:h=0.1,centre=0.05,centre_width=1.5,slope_width=1"}, 2, "half lane"},
      {"StairsNoLengths", {"trial", "--obstacle", "stairs:h=0.06"}, 2, "lengths"},
      {"StairsEmptyLength", {"trial", "--obstacle", "stairs:h=0.06,lengths=0.4//0.1"}, 2, "lengths"},
      {"StairsTooMany", {"trial", "--obstacle", "stairs:h=0.01,lengths=" + repeat("0.1", 13, "/")}, 2, "12"},
      {"RampLongerThanDistance", {"trial", "--obstacle", "ramp:h=0.1,length=1,d=0.5"}, 2, "ramp length"},
      // ---- amos trial: command-line syntax
      {"TrialUnknownOption", {"trial", "--bogus"}, 2, "--bogus"},
      {"TrialUnknownShortOption", {"trial", "-x"}, 2, "-x"},
      {"TrialPositionalArgument", {"trial", "extra"}, 2, "positional"},
      {"TrialMissingValueAtEnd", {"trial", "--c"}, 2, "--c"},
      {"TrialMissingValueBeforeOption", {"trial", "--obstacle", "--json"}, 2, "--obstacle"},
      {"TrialOutMissingValue", {"trial", "--out"}, 2, "--out"},
      {"TrialOutSwallowsOption", {"trial", "--out", "--time-limit", "1"}, 2, "--out"},
      {"TrialDescriptionMissingValue", {"trial", "--description"}, 2, "--description"},
      {"TrialDescriptionEmpty", {"trial", "--description", ""}, 2, "--description"},
      {"TrialOutEmpty", {"trial", "--out", ""}, 2, "--out"},
      {"TrialOptionTwice", {"trial", "--seed", "1", "--seed", "2"}, 2, "--seed"},
      {"TrialJsonWithValue", {"trial", "--json=1"}, 2, "--json"},
      {"TrialLearningWithValue", {"trial", "--learning=yes"}, 2, "--learning"},
      // ---- amos trial: files
      {"DescriptionMissingFile", {"trial", "--description", "{tmp}/nope.json"}, 1, "nope.json"},
      {"DescriptionIsDirectory", {"trial", "--description", "{tmp}/adir"}, 1, "adir"},
      {"DescriptionMalformed", {"trial", "--description", "{tmp}/malformed.json"}, 1, "malformed.json"},
      {"DescriptionEmptyFile", {"trial", "--description", "{tmp}/empty.json"}, 1, "empty.json"},
      {"DescriptionNotAnObject", {"trial", "--description", "{tmp}/array.json"}, 1, "array.json"},
      {"DescriptionNumberOverflow", {"trial", "--description", "{tmp}/desc_overflow.json"}, 1, "desc_overflow.json"},
      {"DescriptionMissingField", {"trial", "--description", "{tmp}/desc_missing.json"}, 1, "trunk.mass"},
      {"DescriptionWrongType", {"trial", "--description", "{tmp}/desc_type.json"}, 1, "trunk.mass"},
      {"DescriptionNegativeTorque", {"trial", "--description", "{tmp}/desc_negative.json"}, 1, "servo.stall_torque_nm"},
      {"DescriptionTextInPosition", {"trial", "--description", "{tmp}/desc_position.json"}, 1, "position"},
      {"DescriptionBadRange", {"trial", "--description", "{tmp}/desc_range.json"}, 1, "joints.CTr"},
      {"Rho1FileMissing", {"trial", "--rho1-file", "{tmp}/nope.json"}, 1, "nope.json"},
      {"Rho1FileIsDirectory", {"trial", "--rho1-file", "{tmp}/adir"}, 1, "adir"},
      {"Rho1FileMalformed", {"trial", "--rho1-file", "{tmp}/malformed.json"}, 1, "malformed.json"},
      {"Rho1FileMissingField", {"trial", "--rho1-file", "{tmp}/rho1_missing.json"}, 1, "rho1_left"},
      {"Rho1FileWrongType", {"trial", "--rho1-file", "{tmp}/rho1_type.json"}, 1, "rho1_right"},
      {"Rho1FileOutOfRange", {"trial", "--rho1-file", "{tmp}/rho1_range.json"}, 1, "rho1_range.json"},
      {"OutUnderRegularFile", {"trial", "--out", "{tmp}/afile/x"}, 1, "afile"},
      {"OutIsRegularFile", {"trial", "--out", "{tmp}/afile"}, 1, "afile"},
      {"OutUnderDevNull", {"trial", "--out", "/dev/null/x"}, 1, "/dev/null/x"},
      // ---- amos trial: learned-weights table
      {"WeightsMissingFile", {"trial", "--weights", "{tmp}/nope.json"}, 1, "nope.json", true, "trial --weights"},
      {"WeightsIsDirectory", {"trial", "--weights", "{tmp}/adir"}, 1, "adir", true, "trial --weights"},
      {"WeightsMalformed", {"trial", "--weights", "{tmp}/malformed.json"}, 1, "malformed.json", true, "trial --weights"},
      {"WeightsNotATable", {"trial", "--weights", "{tmp}/rho1_ok.json"}, 1, "rho1_ok.json", true, "trial --weights"},
      {"WeightsWithRho1", {"trial", "--weights", "{tmp}/rho1_ok.json", "--rho1", "1"}, 2, "--weights", true, "trial --weights"},
      {"WeightsOpenLoop", {"trial", "--controller", "open-loop", "--weights", "{tmp}/rho1_ok.json"}, 2, "--weights", true, "trial --weights"},
      // ---- amos trial: energetics
      {"ElectricalMissingFile", {"trial", "--electrical", "{tmp}/nope.json"}, 1, "nope.json", true, "trial --electrical"},
      {"ElectricalIsDirectory", {"trial", "--electrical", "{tmp}/adir"}, 1, "adir", true, "trial --electrical"},
      {"ElectricalMalformed", {"trial", "--electrical", "{tmp}/malformed.json"}, 1, "malformed.json", true, "trial --electrical"},
      {"ElectricalNotParameters", {"trial", "--electrical", "{tmp}/rho1_ok.json"}, 1, "rho1_ok.json", true, "trial --electrical"},
      {"EnergyResolutionUnknown", {"trial", "--energy-resolution", "fine"}, 2, "--energy-resolution", true, "trial --energy-resolution"},
      // ---- amos learn
      {"LearnUnknownGait", {"learn", "--gait", "gallop"}, 2, "gallop", true, "learn"},
      {"LearnCAbove", {"learn", "--c", "0.3"}, 2, "(0, 0.19]", true, "learn"},
      {"LearnCZero", {"learn", "--c", "0"}, 2, "(0, 0.19]", true, "learn"},
      {"LearnMuNegative", {"learn", "--mu", "-0.01"}, 2, "--mu", true, "learn"},
      {"LearnMuNaN", {"learn", "--mu", "nan"}, 2, "--mu", true, "learn"},
      {"LearnRho1Negative", {"learn", "--rho1", "-1"}, 2, "--rho1", true, "learn"},
      {"LearnMaxTimeZero", {"learn", "--max-time", "0"}, 2, "--max-time", true, "learn"},
      {"LearnMaxTimeHuge", {"learn", "--max-time", "1e9"}, 2, "--max-time", true, "learn"},
      {"LearnEpisodeLimitZero", {"learn", "--episode-limit", "0"}, 2, "--episode-limit", true, "learn"},
      {"LearnDistanceZero", {"learn", "--distance", "0"}, 2, "--distance", true, "learn"},
      {"LearnDistanceHuge", {"learn", "--distance", "1e6"}, 2, "--distance", true, "learn"},
      {"LearnConvergenceTimeNegative", {"learn", "--convergence-time", "-1"}, 2, "--convergence-time", true, "learn"},
      {"LearnControlRateZero", {"learn", "--control-rate", "0"}, 2, "--control-rate", true, "learn"},
      {"LearnSeedNegative", {"learn", "--seed", "-3"}, 2, "--seed", true, "learn"},
      {"LearnNoiseNegative", {"learn", "--noise", "-0.1"}, 2, "--noise", true, "learn"},
      {"LearnObstacleUnknown", {"learn", "--obstacle", "wall:h=0.1"}, 2, "'wall'", true, "learn"},
      {"LearnObstacleAbsurdHeight", {"learn", "--obstacle", "step:h=3"}, 2, "h=3", true, "learn"},
      {"LearnAutonomousWithValue", {"learn", "--autonomous=1"}, 2, "--autonomous", true, "learn"},
      {"LearnJsonWithValue", {"learn", "--json=1"}, 2, "--json", true, "learn"},
      {"LearnUnknownOption", {"learn", "--bjc", "off"}, 2, "--bjc", true, "learn"},
      {"LearnPositionalArgument", {"learn", "step"}, 2, "positional", true, "learn"},
      {"LearnMissingValue", {"learn", "--max-time"}, 2, "--max-time", true, "learn"},
      {"LearnOutUnderDevNull", {"learn", "--out", "/dev/null/x"}, 1, "/dev/null/x", true, "learn"},
      {"LearnOutIsRegularFile", {"learn", "--out", "{tmp}/afile"}, 1, "afile", true, "learn"},
      // ---- amos bench
      {"BenchSecondsZero", {"bench", "--seconds", "0"}, 2, "--seconds"},
      {"BenchSecondsNegative", {"bench", "--seconds", "-1"}, 2, "--seconds"},
      {"BenchSecondsNaN", {"bench", "--seconds", "nan"}, 2, "--seconds"},
      {"BenchSecondsHuge", {"bench", "--seconds", "1e9"}, 2, "--seconds"},
      {"BenchSecondsText", {"bench", "--seconds", "long"}, 2, "--seconds"},
      {"BenchObstacleUnknown", {"bench", "--seconds", "1", "--obstacle", "wall:h=0.1"}, 2, "'wall'"},
      {"BenchObstacleNegative", {"bench", "--seconds", "1", "--obstacle", "step:h=-1"}, 2, "h=-1"},
      {"BenchUnknownOption", {"bench", "--bogus"}, 2, "--bogus"},
      {"BenchPositionalArgument", {"bench", "60"}, 2, "positional"},
      {"BenchMissingValue", {"bench", "--seconds"}, 2, "--seconds"},
      {"BenchJsonWithValue", {"bench", "--json=yes"}, 2, "--json"},
      {"BenchAccuracyWithValue", {"bench", "--accuracy=2"}, 2, "--accuracy"},
  };
  return kCases;
}

// `amos CMD --help` (cached); empty when CMD is not a subcommand.
const std::string& helpOf(const std::string& cmd) {
  static std::map<std::string, std::string> cache;
  auto it = cache.find(cmd);
  if (it == cache.end()) {
    const RunResult r = runAmos({cmd, "--help"}, 30.0);
    it = cache.emplace(cmd, r.exit_code == 0 ? r.out : std::string()).first;
  }
  return it->second;
}

bool available(const char* needs) {
  if (!needs) return true;
  const std::string n = needs;
  const std::string cmd = n.substr(0, n.find(' '));
  const std::string& help = helpOf(cmd);
  if (help.empty()) return false;
  return n.find(' ') == std::string::npos || help.find("  " + n.substr(n.find(' ') + 1) + " ") != std::string::npos;
}

// Files the cases refer to, made once in a directory shared by the suite.
class BadInputTest : public ::testing::TestWithParam<BadInput> {
 public:
  static void SetUpTestSuite() {
    files_ = new TempDir();
    const std::string d = files_->path();
    writeFile(d + "/malformed.json", "{\"name\": \"amos2\", \"trunk\": {");
    writeFile(d + "/empty.json", "");
    writeFile(d + "/array.json", "[1, 2, 3]\n");
    writeFile(d + "/afile", "a regular file\n");
    ASSERT_EQ(::mkdir((d + "/adir").c_str(), 0755), 0);
    const nlohmann::json desc = nlohmann::json::parse(readFile(std::string(AMOS_DATA_DIR) + "/amos2.json"));
    auto variant = [&](const char* name, auto&& edit) {
      nlohmann::json j = desc;
      edit(j);
      writeFile(d + "/" + name, j.dump(1));
    };
    variant("desc_missing.json", [](nlohmann::json& j) { j["trunk"].erase("mass"); });
    variant("desc_type.json", [](nlohmann::json& j) { j["trunk"]["mass"] = "heavy"; });
    variant("desc_negative.json", [](nlohmann::json& j) { j["servo"]["stall_torque_nm"] = -2.9; });
    variant("desc_position.json", [](nlohmann::json& j) { j["sensors"]["us"]["mounts"][0]["position"] = {"a", 0, 0}; });
    variant("desc_range.json", [](nlohmann::json& j) { j["joints"]["CTr"] = {75, -75}; });
    {  // a number no double holds: nlohmann throws out_of_range, not parse_error
      std::string text = desc.dump(1);
      const std::string key = "\"stall_torque_nm\": ";
      const size_t at = text.find(key) + key.size();
      text.replace(at, text.find(',', at) - at, "1e999");
      writeFile(d + "/desc_overflow.json", text);
    }
    writeFile(d + "/rho1_ok.json", R"({"rho1_right": 0.5, "rho1_left": 0.5})");
    writeFile(d + "/rho1_missing.json", R"({"rho1_right": 0.5})");
    writeFile(d + "/rho1_type.json", R"({"rho1_right": "high", "rho1_left": 0.5})");
    writeFile(d + "/rho1_range.json", R"({"rho1_right": 1e300, "rho1_left": -1e300})");
  }
  static void TearDownTestSuite() {
    delete files_;
    files_ = nullptr;
  }

 protected:
  static TempDir* files_;
};
TempDir* BadInputTest::files_ = nullptr;

std::string substitute(std::string s, const std::string& tmp, const std::string& dir) {
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"{tmp}", tmp}, {"{case}", dir}})
    for (size_t p; (p = s.find(key)) != std::string::npos;) s.replace(p, key.size(), value);
  return s;
}

TEST_P(BadInputTest, ExitsCleanlyWithOneLineNamingTheProblem) {
  const BadInput& c = GetParam();
  if (!available(c.needs)) GTEST_SKIP() << "no " << c.needs << " yet";
  TempDir work;
  std::vector<std::string> args;
  for (const std::string& a : c.args) args.push_back(substitute(a, files_->path(), work.path()));
  // Trials also get an output directory (unless the case is about --out): a failing
  // trial must not leave a summary or a time series there.
  bool hasOut = false;
  for (const std::string& a : args) hasOut = hasOut || a.rfind("--out", 0) == 0;
  if (!args.empty() && (args[0] == "trial" || args[0] == "learn") && !hasOut) args.insert(args.begin() + 1, {"--out", work.path() + "/out"});

  const RunResult r = runAmos(args, 60.0, work.path());
  std::string cmdline = "amos";
  for (const std::string& a : args) cmdline += " '" + a + "'";
  SCOPED_TRACE(cmdline + "\nstdout: " + r.out + "\nstderr: " + r.err);
  ASSERT_FALSE(r.timed_out) << "hung (killed after 60 s)";
  ASSERT_EQ(r.signal, 0) << "killed by signal " << r.signal;
  EXPECT_EQ(r.exit_code, c.exit_code);

  ASSERT_FALSE(r.err.empty()) << "no message on stderr";
  const std::string first = r.err.substr(0, r.err.find('\n'));
  EXPECT_EQ(first.rfind("amos", 0), 0u) << "the message starts with the program name";
  EXPECT_NE(first.find(c.mentions), std::string::npos) << "the message should mention " << c.mentions;
  if (c.one_line) {
    EXPECT_EQ(r.err.back(), '\n');
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line on stderr";
  }
  for (const char* bad : {"terminate called", "Aborted", "Sanitizer", "runtime error", "SimTK Exception",
                          "Assertion", "what():", "#0 ", "Segmentation"})
    EXPECT_EQ(r.err.find(bad), std::string::npos) << "stderr has '" << bad << "'";

  // Nothing that looks like a finished result is left anywhere (a .part file is allowed).
  for (const std::string& dir : {work.path(), files_->path()})
    for (const std::string& f : listFiles(dir))
      for (const char* result : {"summary.json", "timeseries.csv", "learning.csv", "rho1.json"})
        EXPECT_FALSE(f == result || (f.size() > std::strlen(result) &&
                                     f.compare(f.size() - std::strlen(result) - 1, std::string::npos,
                                               std::string("/") + result) == 0))
            << "left " << dir << "/" << f;
}

std::string caseName(const ::testing::TestParamInfo<BadInput>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(Cli, BadInputTest, ::testing::ValuesIn(cases()), caseName);

TEST(BadInputTable, CoversEveryOptionOfTheCoveredSubcommands) {
  // Every option that trial, bench and learn list in --help appears in at least one case.
  // Other subcommands are listed in the output (their cases are still to be written).
  const RunResult top = runAmos({"--help"}, 30.0);
  ASSERT_EQ(top.exit_code, 0);
  std::istringstream lines(top.out);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("  ", 0) != 0 || line.size() < 3 || line[2] == '-') continue;
    const std::string cmd = line.substr(2, line.find(' ', 2) - 2);
    if (cmd != "trial" && cmd != "bench" && cmd != "learn") std::cout << "note: amos " << cmd << " has no bad-input cases yet\n";
  }
  for (const char* cmd : {"trial", "bench", "learn"}) {
    const std::string& help = helpOf(cmd);
    if (help.empty() && std::string(cmd) == "learn") continue;
    ASSERT_FALSE(help.empty()) << cmd;
    size_t pos = 0;
    while ((pos = help.find("  --", pos)) != std::string::npos) {
      pos += 2;
      size_t end = pos;
      while (end < help.size() && (std::isalnum(static_cast<unsigned char>(help[end])) || help[end] == '-')) ++end;
      const std::string opt = help.substr(pos, end - pos);
      pos = end;
      if (opt == "--help") continue;
      bool covered = false;
      for (const BadInput& c : cases())
        if (!c.args.empty() && c.args[0] == cmd)
          for (const std::string& a : c.args) covered = covered || a == opt || a.rfind(opt + "=", 0) == 0;
      EXPECT_TRUE(covered) << "amos " << cmd << " " << opt << " has no bad-input case";
    }
  }
}

}  // namespace
}  // namespace amos::clitest
