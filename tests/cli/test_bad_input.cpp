// Bad input to every option of every amos subcommand (table below): each case must exit
// with 2 (usage) or 1 (runtime), print one line on stderr that names the problem, and
// never crash, abort, print a stack trace, hang, or leave a result file behind.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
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
  std::vector<std::string> args;  // {tmp}: the suite's file dir, {case}: this case's dir,
                                  // {trials}: trial outputs for amos render (kept apart: the
                                  // suite's dir must hold no result file)
  int exit_code;                  // 2 usage, 1 runtime
  const char* mentions;           // the first stderr line must contain this
  bool one_line = true;           // false: a usage listing may follow (unknown command)
  // "cmd" or "cmd --option": skip the case while that subcommand or option does not exist
  // (subcommands and options still being added by others).
  const char* needs = nullptr;
  // A directory of the suite's files (e.g. a results directory) copied to {case}/<name> first,
  // for cases that would change it.
  const char* copy = nullptr;
};

void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

// A time as the time series write it (no trailing zeros), for the messages the cases expect.
std::string reports_num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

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
      {"ArenaFractionalLevels", {"trial", "--obstacle", "arena:h=0.08,levels=2.5"}, 2, "whole number"},
      {"ArenaNoLevels", {"trial", "--obstacle", "arena:h=0.08,levels=0"}, 2, "levels"},
      {"ArenaNarrowTerraces", {"trial", "--obstacle", "arena:h=0.08,width=0.1"}, 2, "width"},
      {"ArenaStepBelowOneCentimetre", {"trial", "--obstacle", "arena:h=0.005"}, 2, "h="},
      {"ArenaUnknownKey", {"trial", "--obstacle", "arena:h=0.08,thickness=0.6"}, 2, "unknown key"},
      {"HeteroBothZero", {"trial", "--obstacle", "hetero:left=0,right=0"}, 2, "left or right"},
      {"HeteroNegative", {"trial", "--obstacle", "hetero:left=-0.1,right=0.05"}, 2, "left=-0.1"},
      {"SlantedRightAngle", {"trial", "--obstacle", "slanted:h=0.08,angle=90"}, 2, "angle"},
      {"ValleyCentreAboveSides", {"trial", "--obstacle", "valley:h=0.05,centre=0.1"}, 2, "centre"},
      {"ValleyTooWide", {"trial", "--obstacle", "valley:h=0.1,centre=0.05,centre_width=1.5,slope_width=1"}, 2, "half lane"},
      {"StairsNoLengths", {"trial", "--obstacle", "stairs:h=0.06"}, 2, "lengths"},
      {"StairsEmptyLength", {"trial", "--obstacle", "stairs:h=0.06,lengths=0.4//0.1"}, 2, "lengths"},
      // an empty entry of either list, the last one too (issue 33, class 13)
      {"StairsTrailingEmptyLength", {"trial", "--obstacle", "stairs:h=0.06,lengths=0.1/"}, 2, "empty entry 2 of 2 in '0.1/'"},
      {"StairsLeadingEmptyLength", {"trial", "--obstacle", "stairs:h=0.06,lengths=/0.1"}, 2, "empty entry 1 of 2"},
      {"ObstacleTrailingEmptyItem", {"trial", "--obstacle", "step:h=0.08,"}, 2, "empty item 2 of 2 in 'step:h=0.08,'"},
      {"ObstacleInnerEmptyItem", {"trial", "--obstacle", "step:h=0.08,,d=0.5"}, 2, "empty item 2 of 3"},
      {"ObstacleNothingAfterColon", {"trial", "--obstacle", "step:"}, 2, "empty item 1 of 1"},
      {"LearnObstacleTrailingEmptyItem", {"learn", "--obstacle", "step:h=0.08,"}, 2, "empty item 2", true, "learn"},
      {"RunObstacleTrailingEmptyLength",
       {"run", "weights", "--quick", "--obstacle", "stairs:h={h},lengths=0.2/", "--out", "{case}/r"}, 2, "empty entry 2 of 2"},
      {"StairsTooMany", {"trial", "--obstacle", "stairs:h=0.01,lengths=" + repeat("0.1", 13, "/")}, 2, "12"},
      {"RampLongerThanDistance", {"trial", "--obstacle", "ramp:h=0.1,length=1,d=0.5"}, 2, "ramp length"},
      {"CarpetRunBeyondDistance", {"trial", "--obstacle", "carpet:h=0.11,run=0.8,d=0.5"}, 2, "at least run"},
      {"CarpetRunNegative", {"trial", "--obstacle", "carpet:h=0.11,run=-0.06"}, 2, "run=-0.06"},
      {"CarpetFrictionZero", {"trial", "--obstacle", "carpet:h=0.11,friction=0"}, 2, "friction=0"},
      {"CarpetFrictionText", {"trial", "--obstacle", "carpet:h=0.11,friction=rough"}, 2, "rough"},
      {"CarpetNoHeight", {"trial", "--obstacle", "carpet:run=0.06"}, 2, "missing key 'h'"},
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
      {"RunDescriptionMissingFile", {"run", "heatmap", "--description", "{tmp}/nope.json", "--out", "{tmp}/rd"}, 1, "nope.json"},
      {"RunDescriptionMalformed", {"run", "heatmap", "--description", "{tmp}/malformed.json", "--out", "{tmp}/rd"}, 1, "malformed.json"},
      {"RunDescriptionMissingValue", {"run", "heatmap", "--out", "{tmp}/rd", "--description"}, 2, "--description"},
      {"RunElectricalMissingFile", {"run", "heatmap", "--electrical", "{tmp}/nope.json", "--out", "{tmp}/rd"}, 1, "nope.json"},
      {"RunElectricalMalformed", {"run", "heatmap", "--electrical", "{tmp}/malformed.json", "--out", "{tmp}/rd"}, 1, "malformed.json"},
      {"BenchDescriptionMissingFile", {"bench", "--description", "{tmp}/nope.json"}, 1, "nope.json"},
      {"BenchDescriptionMalformed", {"bench", "--description", "{tmp}/malformed.json"}, 1, "malformed.json"},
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
      // issue 16: the bounds of the command line (--max-step, --control-rate) hold in the file too
      {"DescriptionMaxStepTiny", {"trial", "--description", "{tmp}/desc_maxstep.json"}, 1, "simulation.max_step_s"},
      {"DescriptionMaxStepUnderflowing", {"trial", "--description", "{tmp}/desc_maxstep_tiny.json"}, 1, "simulation.max_step_s"},
      {"DescriptionGravityZero", {"trial", "--description", "{tmp}/desc_gravity.json"}, 1, "simulation.gravity"},
      {"DescriptionControlPeriodTiny", {"trial", "--description", "{tmp}/desc_period.json"}, 1, "simulation.control_period_s"},
      // issue 16: every reader caps what it reads (sparse files, /dev/zero)
      {"DescriptionHuge", {"trial", "--description", "{big}/huge.json"}, 1, "too large (more than 16 MiB"},
      {"DescriptionDevZero", {"trial", "--description", "/dev/zero"}, 1, "/dev/zero: too large"},
      {"Rho1FileDevZero", {"trial", "--rho1-file", "/dev/zero"}, 1, "/dev/zero: too large"},
      {"ElectricalHuge", {"trial", "--electrical", "{big}/huge.json"}, 1, "too large", true, "trial --electrical"},
      {"WeightsDevZero", {"trial", "--weights", "/dev/zero"}, 2, "--weights: /dev/zero: too large", true, "trial --weights"},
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
      {"WeightsMissingFile", {"trial", "--weights", "{tmp}/nope.json"}, 2, "trial: --weights: /", true, "trial --weights"},
      {"WeightsIsDirectory", {"trial", "--weights", "{tmp}/adir"}, 2, "adir", true, "trial --weights"},
      {"WeightsMalformed", {"trial", "--weights", "{tmp}/malformed.json"}, 2, "malformed.json", true, "trial --weights"},
      {"WeightsNotATable", {"trial", "--weights", "{tmp}/rho1_ok.json"}, 2, "rho1_ok.json", true, "trial --weights"},
      {"WeightsWithRho1", {"trial", "--weights", "{tmp}/rho1_ok.json", "--rho1", "1"}, 2, "--weights", true, "trial --weights"},
      {"WeightsOpenLoop", {"trial", "--controller", "open-loop", "--weights", "{tmp}/rho1_ok.json"}, 2, "--weights", true, "trial --weights"},
      // ---- amos trial: energetics
      {"ElectricalMissingFile", {"trial", "--electrical", "{tmp}/nope.json"}, 1, "nope.json", true, "trial --electrical"},
      {"ElectricalIsDirectory", {"trial", "--electrical", "{tmp}/adir"}, 1, "adir", true, "trial --electrical"},
      {"ElectricalMalformed", {"trial", "--electrical", "{tmp}/malformed.json"}, 1, "malformed.json", true, "trial --electrical"},
      {"ElectricalNotParameters", {"trial", "--electrical", "{tmp}/rho1_ok.json"}, 1, "rho1_ok.json", true, "trial --electrical"},
      {"EnergyResolutionUnknown", {"trial", "--energy-resolution", "fine"}, 2, "--energy-resolution", true, "trial --energy-resolution"},
      {"TrialHarnessUnknown", {"trial", "--harness", "warm"}, 2, "--harness must be fresh or original, got 'warm'", true, "trial"},
      {"EnergyIntegratorUnknown", {"trial", "--energy-integrator", "rk4"}, 2, "--energy-integrator", true, "trial --energy-integrator"},
      {"EnergyIntegratorEmpty", {"trial", "--energy-integrator", ""}, 2, "--energy-integrator", true, "trial --energy-integrator"},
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
      {"LearnHarnessUnknown", {"learn", "--harness", "fast"}, 2, "--harness must be fresh or original, got 'fast'", true, "learn"},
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
      {"BenchRho1Negative", {"bench", "--rho1", "-1"}, 2, "--rho1"},
      {"BenchRho1Text", {"bench", "--rho1", "high"}, 2, "--rho1"},
      {"BenchMaxStepTiny", {"bench", "--max-step", "1e-9"}, 2, "--max-step"},
      {"BenchMaxStepHuge", {"bench", "--max-step", "0.5"}, 2, "--max-step"},
      {"BenchLearningSecondsNegative", {"bench", "--learning-seconds", "-5"}, 2, "--learning-seconds"},
      {"BenchLearningSecondsNaN", {"bench", "--learning-seconds", "nan"}, 2, "--learning-seconds"},
      {"BenchSeedsZero", {"bench", "--seeds", "0"}, 2, "--seeds"},
      {"BenchSeedsText", {"bench", "--seeds", "many"}, 2, "--seeds"},
      {"BenchSeedsOne", {"bench", "--seeds", "1"}, 2, "--seeds"},  // one run has no SD to compare within
      {"BenchTrialsZero", {"bench", "--trials", "0"}, 2, "--trials"},
      {"BenchNoLearningWithValue", {"bench", "--no-learning=1"}, 2, "--no-learning"},
      {"BenchTrialsOne", {"bench", "--trials", "1", "--accuracy"}, 2, "--trials must be in [2, 1000]"},
      {"BenchTrialsWithoutAccuracy", {"bench", "--trials", "5"}, 2, "--trials goes with --accuracy"},
      {"BenchNoLearningWithoutAccuracy", {"bench", "--no-learning"}, 2, "--no-learning goes with --accuracy"},
      {"BenchRepsOne", {"bench", "--reps", "1"}, 2, "--reps"},
      {"BenchPairsWithoutYardstick", {"bench", "--pairs", "2"}, 2, "--pairs goes with --yardstick"},
      {"BenchPairsZero", {"bench", "--pairs", "0", "--yardstick", "true"}, 2, "--pairs"},
      {"BenchYardstickMissing", {"bench", "--seconds", "0.5", "--learning-seconds", "0", "--yardstick", "/nonexistent/sim 1"}, 1,
       "cannot start /nonexistent/sim"},
      {"BenchYardstickFails", {"bench", "--seconds", "0.5", "--learning-seconds", "0", "--yardstick", "false"}, 1,
       "exited with status 1"},
      {"BenchJobsZero", {"bench", "--jobs", "0"}, 2, "--jobs"},
      {"BenchJobsHuge", {"bench", "--jobs", "100000"}, 2, "--jobs"},
      // ---- amos run: experiment, configuration file, overrides
      {"RunNoExperiment", {"run", "--out", "{case}/r"}, 2, "experiment NAME"},
      {"RunUnknownExperiment", {"run", "gallop", "--out", "{case}/r"}, 2, "'gallop'"},
      {"RunFileOfAnotherExperiment", {"run", "heatmap", "--experiment-file", "{data}/experiments/weights.json", "--out", "{case}/r"}, 2, "'weights'"},
      {"RunExperimentFileMissing", {"run", "--experiment-file", "{tmp}/nope.json", "--out", "{case}/r"}, 2, "nope.json"},
      {"RunExperimentFileIsDirectory", {"run", "--experiment-file", "{tmp}/adir", "--out", "{case}/r"}, 2, "adir"},
      {"RunExperimentFileMalformed", {"run", "--experiment-file", "{tmp}/malformed.json", "--out", "{case}/r"}, 2, "malformed.json"},
      {"RunExperimentFileUnknownField", {"run", "--experiment-file", "{tmp}/exp_unknown.json", "--out", "{case}/r"}, 2, "'bogus'"},
      {"RunExperimentFileTrialsBeyondInt", {"run", "--experiment-file", "{tmp}/exp_trials.json", "--out", "{case}/r"}, 2, "trials"},
      {"RunExperimentFileNegativeSeed", {"run", "--experiment-file", "{tmp}/exp_seed.json", "--out", "{case}/r"}, 2, "seed"},
      {"RunExperimentFileNoQuickBlock", {"run", "--experiment-file", "{tmp}/exp_noquick.json", "--quick", "--out", "{case}/r"}, 2, "quick"},
      {"RunQuickWithValue", {"run", "weights", "--quick=1", "--out", "{case}/r"}, 2, "--quick"},
      {"RunListWithValue", {"run", "weights", "--list=1"}, 2, "--list"},
      {"RunAllowDirtyWithValue", {"run", "weights", "--allow-dirty=1", "--out", "{case}/r"}, 2, "--allow-dirty", true, "run --allow-dirty"},
      {"RunMissingOut", {"run", "weights", "--quick"}, 2, "--out"},
      {"RunJobsZero", {"run", "weights", "--quick", "--jobs", "0", "--out", "{case}/r"}, 2, "--jobs"},
      {"RunJobsText", {"run", "weights", "--quick", "--jobs", "many", "--out", "{case}/r"}, 2, "--jobs"},
      {"RunShardKNotBelowN", {"run", "weights", "--quick", "--shard", "2/2", "--out", "{case}/r"}, 2, "--shard"},
      {"RunShardGarbage", {"run", "weights", "--quick", "--shard", "1-of-2", "--out", "{case}/r"}, 2, "--shard"},
      {"RunShardNegative", {"run", "weights", "--quick", "--shard", "-1/2", "--out", "{case}/r"}, 2, "--shard"},
      {"RunSeedNegative", {"run", "weights", "--quick", "--seed", "-1", "--out", "{case}/r"}, 2, "--seed"},
      {"RunTrialsZero", {"run", "weights", "--quick", "--trials", "0", "--out", "{case}/r"}, 2, "trials"},
      {"RunTrialsHuge", {"run", "weights", "--quick", "--trials", "1e9", "--out", "{case}/r"}, 2, "--trials"},
      {"RunHeightsAbsurd", {"run", "weights", "--quick", "--heights", "5", "--out", "{case}/r"}, 2, "heights"},
      {"RunHeightsText", {"run", "weights", "--quick", "--heights", "0.05,high", "--out", "{case}/r"}, 2, "'high'"},
      {"RunHeightsEmptyEntry", {"run", "weights", "--quick", "--heights", "0.05,,0.08", "--out", "{case}/r"}, 2, "--heights"},
      {"RunHeightsTrailingEmptyEntry", {"run", "weights", "--quick", "--heights", "0.02,0.04,", "--out", "{case}/r"}, 2, "empty entry"},
      {"RunHeightsLeadingEmptyEntry", {"run", "weights", "--quick", "--heights", ",0.02", "--out", "{case}/r"}, 2, "empty entry"},
      {"RunGaitsTrailingEmptyEntry", {"run", "weights", "--quick", "--gaits", "wave,", "--out", "{case}/r"}, 2, "empty entry"},
      {"RunHeightsOnlyComma", {"run", "weights", "--quick", "--heights", ",", "--out", "{case}/r"}, 2, "empty entry"},
      {"RunTrialsGridTooLarge", {"run", "heatmap", "--trials", "100000", "--rho1", "0.5", "--out", "{case}/r"}, 2, "runs, more than the limit of 1e+06"},
      {"RunListTrialsGridTooLarge", {"run", "heatmap", "--trials", "100000", "--rho1", "0.5", "--list"}, 2, "runs, more than the limit"},
      {"RunObstacleWithoutHeight", {"run", "weights", "--quick", "--obstacle", "step:h=0.15", "--out", "{case}/r"}, 2, "no {h}"},
      {"RunExperimentFileObstacleWithoutHeight", {"run", "--experiment-file", "{tmp}/exp_noh.json", "--out", "{case}/r"}, 2, "no {h}"},
      {"RunExperimentFileHuge", {"run", "--experiment-file", "{big}/huge.json", "--out", "{case}/r"}, 2, "too large (more than 16 MiB"},
      {"RunExperimentFileDevZero", {"run", "--experiment-file", "/dev/zero", "--out", "{case}/r"}, 2, "/dev/zero: too large"},
      {"RunListWeightsMissing", {"run", "heatmap", "--quick", "--weights", "{tmp}/nope.json", "--list"}, 2, "nope.json"},
      {"RunHeightsTwice", {"run", "weights", "--quick", "--heights", "0.05,0.05", "--out", "{case}/r"}, 2, "twice"},
      {"RunHeightsNaN", {"run", "weights", "--quick", "--heights", "nan", "--out", "{case}/r"}, 2, "--heights"},
      {"RunGaitsUnknown", {"run", "weights", "--quick", "--gaits", "wave,gallop", "--out", "{case}/r"}, 2, "gallop"},
      {"RunGaitsCAbove", {"run", "weights", "--quick", "--gaits", "0.3", "--out", "{case}/r"}, 2, "(0, 0.19]"},
      {"RunConfigsUnknown", {"run", "heatmap", "--quick", "--configs", "learned,best", "--rho1", "0.5", "--out", "{case}/r"}, 2, "'best'"},
      {"RunObstaclesUnknown", {"run", "complex", "--quick", "--obstacles", "wall", "--out", "{case}/r"}, 2, "'wall'"},
      {"RunOmegasNegative", {"run", "energy", "--quick", "--omegas", "-1", "--rho1", "0.5", "--out", "{case}/r"}, 2, "omega"},
      {"RunMuNegative", {"run", "weights", "--quick", "--mu", "-0.01", "--out", "{case}/r"}, 2, "mu"},
      {"RunTimeLimitZero", {"run", "weights", "--quick", "--time-limit", "0", "--out", "{case}/r"}, 2, "time-limit"},
      {"RunTimeLimitNaN", {"run", "weights", "--quick", "--time-limit", "nan", "--out", "{case}/r"}, 2, "time-limit"},
      {"RunEpisodeLimitNegative", {"run", "weights", "--quick", "--episode-limit", "-1", "--out", "{case}/r"}, 2, "episode-limit"},
      {"RunConvergenceTimeZero", {"run", "weights", "--quick", "--convergence-time", "0", "--out", "{case}/r"}, 2, "convergence-time"},
      {"RunDistanceHuge", {"run", "weights", "--quick", "--distance", "1e6", "--out", "{case}/r"}, 2, "distance"},
      {"RunObstacleUnknown", {"run", "weights", "--quick", "--obstacle", "wall:h={h}", "--out", "{case}/r"}, 2, "'wall'"},
      {"RunObstacleNoHeight", {"run", "weights", "--quick", "--obstacle", "step:h=", "--out", "{case}/r"}, 2, "obstacle"},
      {"RunAutonomousForTrials", {"run", "heatmap", "--quick", "--autonomous", "--rho1", "0.5", "--out", "{case}/r"}, 2, "--autonomous"},
      {"RunAutonomousComplex", {"run", "complex", "--quick", "--autonomous", "--out", "{case}/r"}, 2, "--autonomous"},
      {"RunAutonomousWithValue", {"run", "weights", "--quick", "--autonomous=1", "--out", "{case}/r"}, 2, "--autonomous"},
      {"RunNoiseHuge", {"run", "weights", "--quick", "--noise", "2", "--out", "{case}/r"}, 2, "noise"},
      {"RunControlRateZero", {"run", "weights", "--quick", "--control-rate", "0", "--out", "{case}/r"}, 2, "control-rate"},
      {"RunRho1Negative", {"run", "heatmap", "--quick", "--rho1", "-2", "--out", "{case}/r"}, 2, "rho1"},
      {"RunWeightsMissing", {"run", "heatmap", "--quick", "--weights", "{tmp}/nope.json", "--out", "{case}/r"}, 2, "nope.json"},
      {"RunWeightsMalformed", {"run", "heatmap", "--quick", "--weights", "{tmp}/malformed.json", "--out", "{case}/r"}, 2, "malformed.json"},
      {"RunWeightsNotATable", {"run", "heatmap", "--quick", "--weights", "{tmp}/rho1_ok.json", "--out", "{case}/r"}, 2, "rho1_ok.json"},
      {"RunWeightsNotUsed", {"run", "weights", "--quick", "--weights", "{tmp}/rho1_ok.json", "--out", "{case}/r"}, 2, "--weights"},
      {"RunSeriesUnknown", {"run", "weights", "--quick", "--series", "some", "--out", "{case}/r"}, 2, "series"},
      {"RunDurationZero", {"run", "transfer", "--quick", "--duration", "0", "--rho1", "0.5", "--out", "{case}/r"}, 2, "duration"},
      {"RunTransferHarnessOriginal", {"run", "transfer", "--quick", "--harness", "original", "--rho1", "0.5", "--out", "{case}/r"}, 2, "it is fresh only"},
      {"RunEnergyHarnessOriginal", {"run", "energy", "--quick", "--harness", "original", "--rho1", "0.5", "--out", "{case}/r"}, 2, "needs reflex_ends_trial true"},
      {"RunHarnessUnknown", {"run", "weights", "--quick", "--harness", "cold", "--out", "{case}/r"}, 2, "harness: must be fresh or original"},
      {"RunEnergyResolutionUnknown", {"run", "energy", "--quick", "--energy-resolution", "fine", "--rho1", "0.5", "--out", "{case}/r"}, 2, "energy-resolution"},
      {"RunPositionalArgument", {"run", "weights", "extra", "--out", "{case}/r"}, 2, "positional"},
      {"RunUnknownOption", {"run", "weights", "--bogus", "--out", "{case}/r"}, 2, "--bogus"},
      // ---- amos run: results directories
      {"RunOutUnderRegularFile", {"run", "weights", "--quick", "--time-limit", "1", "--out", "{tmp}/afile/x"}, 1, "afile"},
      {"RunOutIsRegularFile", {"run", "weights", "--quick", "--time-limit", "1", "--out", "{tmp}/afile"}, 1, "afile"},
      {"RunResumeOtherConfiguration", {"run", "weights", "--quick", "--heights", "0.08", "--gaits", "wave", "--trials", "1", "--time-limit", "2", "--out", "{case}/res_w"}, 2, "different configuration", true, nullptr, "res_w"},
      {"RunResumeOtherExperiment", {"run", "convergence", "--quick", "--out", "{case}/res_w"}, 2, "'weights'", true, nullptr, "res_w"},
      {"RunResumeOtherShard", {"run", "weights", "--quick", "--heights", "0.05", "--gaits", "wave", "--trials", "1", "--time-limit", "2", "--shard", "0/2", "--out", "{case}/res_w"}, 2, "shard", true, nullptr, "res_w"},
      {"RunResumeGarbageRecords", {"run", "weights", "--quick", "--heights", "0.05", "--gaits", "wave", "--trials", "1", "--time-limit", "2", "--out", "{case}/res_garbage"}, 1, "records.jsonl:2", true, nullptr, "res_garbage"},
      {"RunResumeForeignRecord", {"run", "weights", "--quick", "--heights", "0.05", "--gaits", "wave", "--trials", "1", "--time-limit", "2", "--out", "{case}/res_foreign"}, 1, "not a run of this configuration", true, nullptr, "res_foreign"},
      {"RunResumeManifestMalformed", {"run", "weights", "--quick", "--out", "{case}/res_badjson"}, 1, "manifest.json", true, nullptr, "res_badjson"},
      {"RunResumeWithoutManifest", {"run", "weights", "--quick", "--heights", "0.05", "--gaits", "wave", "--trials", "1", "--time-limit", "2", "--out", "{case}/res_nomanifest"}, 2, "no manifest.json", true, nullptr, "res_nomanifest"},
      // an --out that is not amos's (issue 33, class 1): not written into, --list too
      {"RunOutIsSomeonesDirectory", {"run", "weights", "--quick", "--time-limit", "1", "--out", "{tmp}"}, 2, "not an amos results directory"},
      {"RunListOutIsRoot", {"run", "weights", "--quick", "--list", "--out", "/"}, 2, "--out / is not empty and not an amos results directory"},
      {"RunListResumeOtherConfiguration", {"run", "weights", "--quick", "--heights", "0.08", "--gaits", "wave", "--trials", "1", "--time-limit", "2", "--list", "--out", "{tmp}/res_w"}, 2, "different configuration"},
      {"RunListResumeWithoutManifest", {"run", "weights", "--quick", "--list", "--out", "{tmp}/res_nomanifest"}, 2, "no manifest.json"},
      {"RunResumeHugeRecords", {"run", "weights", "--quick", "--heights", "0.05", "--gaits", "wave", "--trials", "1", "--time-limit", "2", "--out", "{big}/res_huge"}, 1, "too large (more than 1 GiB"},
      {"RunResumeRecordsIsDevice", {"run", "weights", "--quick", "--heights", "0.05", "--gaits", "wave", "--trials", "1", "--time-limit", "2", "--out", "{tmp}/res_devnull"}, 1, "not a regular file"},
      {"RunResumeManifestNotAManifest", {"run", "weights", "--quick", "--out", "{case}/res_notmanifest"}, 1, "config_hash", true, nullptr, "res_notmanifest"},
      // ---- amos merge
      {"MergeNothing", {"merge"}, 2, "OUT"},
      {"MergeNoShard", {"merge", "{case}/m"}, 2, "SHARD_DIR"},
      {"MergeMissingDirectory", {"merge", "{case}/m", "{tmp}/nope"}, 2, "nope"},
      {"MergeNotAResultsDirectory", {"merge", "{case}/m", "{tmp}/adir"}, 2, "adir"},
      {"MergeIntoExistingResults", {"merge", "{tmp}/res_w", "{tmp}/res_half"}, 2, "already holds"},
      {"MergeOtherConfigurations", {"merge", "{case}/m", "{tmp}/res_w", "{tmp}/res_w2"}, 2, "different configuration"},
      {"MergeOtherExperiments", {"merge", "{case}/m", "{tmp}/res_w", "{tmp}/res_c"}, 2, "experiment"},
      {"MergeConflictingRecords", {"merge", "{case}/m", "{tmp}/res_w", "{tmp}/res_conflict"}, 2, "recorded differently"},
      {"MergeHugeRecords", {"merge", "{case}/m", "{big}/res_huge"}, 1, "too large"},
      {"MergeRecordsIsDirectory", {"merge", "{case}/m", "{tmp}/res_recdir"}, 1, "is a directory"},
      {"MergeRecordsIsDevice", {"merge", "{case}/m", "{tmp}/res_devnull"}, 1, "not a regular file"},
      {"MergeIncomplete", {"merge", "{case}/m", "{tmp}/res_half"}, 2, "missing"},
      {"MergeGarbageRecords", {"merge", "{case}/m", "{tmp}/res_garbage"}, 1, "records.jsonl:2"},
      {"MergeForeignRecord", {"merge", "{case}/m", "{tmp}/res_foreign"}, 2, "not a run of its configuration"},
      {"MergeManifestMalformed", {"merge", "{case}/m", "{tmp}/res_badjson"}, 1, "manifest.json"},
      {"MergeManifestNotAManifest", {"merge", "{case}/m", "{tmp}/res_notmanifest"}, 1, "config_hash"},
      {"MergeManifestBadConfig", {"merge", "{case}/m", "{tmp}/res_badconfig"}, 1, "manifest.json: config"},
      {"MergeOutIsSomeonesDirectory", {"merge", "{tmp}", "{tmp}/res_w"}, 2, "is not empty (it holds"},
      {"MergeOutIsRegularFile", {"merge", "--out", "{tmp}/afile", "{tmp}/res_w"}, 1, "afile: not a directory"},
      {"MergeOutUnderRegularFile", {"merge", "--out", "{tmp}/afile/x", "{tmp}/res_w"}, 1, "afile"},
      {"MergeOutMissingValue", {"merge", "{tmp}/res_w", "--out"}, 2, "--out"},
      {"MergeAllowIncompleteWithValue", {"merge", "{case}/m", "{tmp}/res_half", "--allow-incomplete=1"}, 2, "--allow-incomplete"},
      {"MergeUnknownOption", {"merge", "{case}/m", "{tmp}/res_w", "--bogus"}, 2, "--bogus"},
      {"MergeTimeLimitNotANumber", {"merge", "{case}/m", "{tmp}/res_w", "--time-limit", "x"}, 2, "--time-limit"},
      {"MergeTimeLimitMissingValue", {"merge", "{case}/m", "{tmp}/res_w", "--time-limit"}, 2, "--time-limit"},
      {"MergeTimeLimitZero", {"merge", "{case}/m", "{tmp}/res_w", "--time-limit", "0"}, 2, "(0, 1e6]"},
      {"MergeTimeLimitBelowTheGrids", {"merge", "{case}/m", "{tmp}/res_w", "--time-limit=1"}, 2, "never reduced"},
      // ---- amos report
      {"ReportNoResults", {"report", "--out", "{case}/b"}, 2, "RESULTS"},
      {"ReportNoOut", {"report", "{tmp}/res_w"}, 2, "--out"},
      {"ReportAllowDirtyWithValue", {"report", "{tmp}/res_w", "--allow-dirty=1", "--out", "{case}/b"}, 2, "--allow-dirty", true,
       "report --allow-dirty"},
      {"ReportMissingDirectory", {"report", "{tmp}/nope", "--out", "{case}/b"}, 1, "nope"},
      {"ReportNotAResultsDirectory", {"report", "{tmp}/adir", "--out", "{case}/b"}, 1, "adir"},
      {"ReportConflictingRecords", {"report", "{tmp}/res_w", "{tmp}/res_conflict", "--out", "{case}/b"}, 1, "recorded differently"},
      {"ReportRecordsIsDirectory", {"report", "{tmp}/res_recdir", "--out", "{case}/b"}, 1, "not a regular file"},
      {"ReportRecordsIsDevice", {"report", "{tmp}/res_devnull", "--out", "{case}/b"}, 1, "not a regular file"},
      {"ReportHugeRecords", {"report", "{big}/res_huge", "--out", "{case}/b"}, 1, "too large"},
      {"ReportBundleAsInput", {"report", "{tmp}/bundle", "--out", "{case}/b"}, 1, "is a report bundle"},
      {"ReportBundleAsItsOwnInput", {"report", "{tmp}/bundle", "--out", "{tmp}/bundle"}, 1, "also an input"},
      {"ReportGarbageRecords", {"report", "{tmp}/res_garbage", "--out", "{case}/b"}, 1, "records.jsonl:2"},
      {"ReportManifestMalformed", {"report", "{tmp}/res_badjson", "--out", "{case}/b"}, 1, "manifest.json"},
      {"ReportOutUnderRegularFile", {"report", "{tmp}/res_w", "--out", "{tmp}/afile/x"}, 1, "afile"},
      {"ReportDescriptionMissing", {"report", "{tmp}/res_w", "--out", "{case}/b", "--description", "{tmp}/nope.json"}, 1, "nope.json"},
      {"ReportDescriptionMalformed", {"report", "{tmp}/res_w", "--out", "{case}/b", "--description", "{tmp}/malformed.json"}, 1, "malformed.json"},
      {"ReportGnuplotMissing", {"report", "{tmp}/res_w", "--out", "{case}/b", "--gnuplot", "{tmp}/no-gnuplot"}, 1, "no-gnuplot"},
      {"ReportGnuplotEmpty", {"report", "{tmp}/res_w", "--out", "{case}/b", "--gnuplot", ""}, 2, "--gnuplot"},
      {"ReportUnknownOption", {"report", "{tmp}/res_w", "--out", "{case}/b", "--bogus"}, 2, "--bogus"},
      // ---- issue 33: JSON nested 100 000 levels deep, a key twice in one object, a manifest
      // whose config was edited under its config_hash; every reader, every command
      {"DescriptionDeep", {"trial", "--description", "{tmp}/deep.json"}, 1, "deep.json: nested deeper than 512 levels"},
      {"DescriptionDuplicateKey", {"trial", "--description", "{tmp}/desc_dupkey.json"}, 1, "desc_dupkey.json: duplicate key \"trunk.mass\""},
      {"Rho1FileDuplicateKey", {"trial", "--rho1-file", "{tmp}/rho1_dupkey.json"}, 1, "duplicate key \"rho1_left\""},
      {"WeightsDeep", {"trial", "--weights", "{tmp}/deep.json"}, 2, "deep.json: nested deeper", true, "trial --weights"},
      {"ElectricalDeep", {"trial", "--electrical", "{tmp}/deep.json"}, 1, "deep.json: nested deeper", true, "trial --electrical"},
      {"RobotSerialConfigDeep", {"robot", "--port", "{tmp}/nope-tty", "--serial-config", "{tmp}/deep.json"}, 1, "deep.json: nested deeper"},
      {"RunExperimentFileDeep", {"run", "--experiment-file", "{tmp}/deep.json", "--out", "{case}/r"}, 2, "deep.json: nested deeper"},
      {"RunExperimentFileDuplicateKey", {"run", "--experiment-file", "{tmp}/exp_dupkey.json", "--out", "{case}/r"}, 2, "duplicate key \"trials\""},
      {"RunResumeDeepRecords", {"run", "weights", "--quick", "--heights", "0.05", "--gaits", "wave", "--trials", "1", "--time-limit", "2", "--out", "{case}/res_deeprec"}, 1, "records.jsonl:2: nested deeper than 512 levels", true, nullptr, "res_deeprec"},
      {"RunResumeDeepManifest", {"run", "weights", "--quick", "--heights", "0.05", "--gaits", "wave", "--trials", "1", "--time-limit", "2", "--out", "{case}/res_deepmanifest"}, 1, "manifest.json:3: nested deeper", true, nullptr, "res_deepmanifest"},
      {"RunResumeDuplicateKeyRecord", {"run", "weights", "--quick", "--heights", "0.05", "--gaits", "wave", "--trials", "1", "--time-limit", "2", "--out", "{case}/res_dupkeyrec"}, 1, "records.jsonl:2: duplicate key \"time_s\"", true, nullptr, "res_dupkeyrec"},
      {"RunResumeDuplicateKeyManifest", {"run", "weights", "--quick", "--heights", "0.05", "--gaits", "wave", "--trials", "1", "--time-limit", "2", "--out", "{case}/res_dupkeymanifest"}, 1, "duplicate key \"config.mu\"", true, nullptr, "res_dupkeymanifest"},
      {"RunResumeEditedManifest", {"run", "weights", "--quick", "--heights", "0.05", "--gaits", "wave", "--trials", "1", "--time-limit", "2", "--out", "{case}/res_edited"}, 1, "manifest.json: config: not the configuration its config_hash was made from (mu is 0.5 here but", true, nullptr, "res_edited"},
      {"RunResumeManifestTrialsHuge", {"run", "weights", "--quick", "--heights", "0.05", "--gaits", "wave", "--trials", "1", "--time-limit", "2", "--out", "{case}/res_trialshuge"}, 1, "manifest.json: config.trials", true, nullptr, "res_trialshuge"},
      {"RunListResumeEditedManifest", {"run", "weights", "--quick", "--heights", "0.05", "--gaits", "wave", "--trials", "1", "--time-limit", "2", "--list", "--out", "{tmp}/res_edited"}, 1, "mu is 0.5 here but"},
      {"MergeDeepRecords", {"merge", "{case}/m", "{tmp}/res_deeprec"}, 1, "records.jsonl:2: nested deeper"},
      {"MergeDeepManifest", {"merge", "{case}/m", "{tmp}/res_deepmanifest"}, 1, "manifest.json:3: nested deeper"},
      {"MergeDuplicateKeyRecord", {"merge", "{case}/m", "{tmp}/res_dupkeyrec"}, 1, "records.jsonl:2: duplicate key \"time_s\""},
      {"MergeEditedManifest", {"merge", "{case}/m", "{tmp}/res_edited"}, 1, "res_edited/manifest.json: config: not the configuration its config_hash"},
      {"MergeEditedManifestBesideIntactOne", {"merge", "{case}/m", "{tmp}/res_w", "{tmp}/res_edited"}, 1, "mu is 0.5 here but"},
      {"MergeManifestTrialsHuge", {"merge", "{case}/m", "{tmp}/res_trialshuge"}, 1, "manifest.json: config.trials"},
      {"ReportDeepRecords", {"report", "{tmp}/res_deeprec", "--out", "{case}/b"}, 1, "records.jsonl:2: nested deeper"},
      {"ReportDeepManifest", {"report", "{tmp}/res_deepmanifest", "--out", "{case}/b"}, 1, "manifest.json:3: nested deeper"},
      {"ReportDuplicateKeyRecord", {"report", "{tmp}/res_dupkeyrec", "--out", "{case}/b"}, 1, "records.jsonl:2: duplicate key \"time_s\""},
      {"ReportInputsDuplicateKey", {"report", "{tmp}/inputs_dup", "--out", "{case}/b"}, 1, "report_inputs.json: duplicate key \"inputs\""},
      {"ReportDescriptionDuplicateKey", {"report", "{tmp}/res_w", "--out", "{case}/b", "--description", "{tmp}/desc_dupkey.json"}, 1, "duplicate key \"trunk.mass\""},
      // ---- issue 33, class 14: impossible values (physical ranges, names checked)
      {"DescriptionTrunkMassTiny", {"trial", "--description", "{tmp}/desc_tinymass.json"}, 1, "trunk.mass: must be in [0.0001, 1000], got 1e-300"},
      {"DescriptionIrRangeHuge", {"trial", "--description", "{tmp}/desc_irrange.json"}, 1, "sensors.ir.range: must be in [0.0001, 10], got 1e+308"},
      {"DescriptionContactStiffnessHuge", {"trial", "--description", "{tmp}/desc_stiff.json"}, 1, "contact.stiffness_n_per_m"},
      {"DescriptionUsMountUnknownName", {"trial", "--description", "{tmp}/desc_usname.json"}, 1, "sensors.us.mounts.0.name: must be \"right\" or \"left\", got \"middle\""},
      {"DescriptionUsMountNameTwice", {"trial", "--description", "{tmp}/desc_ustwice.json"}, 1, "sensors.us.mounts.1.name: \"right\" twice"},
      {"DescriptionIrBelowTheFoot", {"trial", "--description", "{tmp}/desc_irdist.json"}, 1, "sensors.ir.distance: must not exceed legs.foot.distance"},
      {"ReportDescriptionTrunkMassTiny", {"report", "{tmp}/res_w", "--out", "{case}/b", "--description", "{tmp}/desc_tinymass.json"}, 1, "trunk.mass"},
      {"WeightsGaitNotItsC", {"trial", "--weights", "{tmp}/w_gait.json"}, 2, "cells[0].gait: \"tetrapod\" is c = 0.06, but the cell's c is 0.03", true, "trial --weights"},
      {"WeightsUnknownGait", {"trial", "--weights", "{tmp}/w_gaitname.json"}, 2, "cells[0].gait: unknown gait \"gallop\"", true, "trial --weights"},
      {"WeightsConvergedAboveN", {"trial", "--weights", "{tmp}/w_nconv.json"}, 2, "cells[0].n_converged: 7 converged runs of n = 5", true, "trial --weights"},
      {"WeightsFractionNotTheCounts", {"trial", "--weights", "{tmp}/w_frac.json"}, 2, "cells[0].converged_fraction", true, "trial --weights"},
      {"WeightsMuNegative", {"trial", "--weights", "{tmp}/w_mu.json"}, 2, "mu: must be in [0, 10]", true, "trial --weights"},
      {"RunWeightsGaitNotItsC", {"run", "heatmap", "--quick", "--weights", "{tmp}/w_gait.json", "--out", "{case}/r"}, 2, "cells[0].gait"},
      {"RunExperimentFileQuickUnknownKey", {"run", "--experiment-file", "{tmp}/exp_quickkey.json", "--out", "{case}/r"}, 2, "exp_quickkey.json.quick: unknown field 'trails'"},
      {"RunExperimentFileQuickWrongType", {"run", "--experiment-file", "{tmp}/exp_quicktype.json", "--list"}, 2, "exp_quicktype.json.quick.mu: wrong type"},
      {"RenderTimeGoesBackwards", {"render", "{trials}/ts_back", "--out", "{case}/a.gif"}, 1, "ts_back/timeseries.csv:5: time_s 0.2 is not after 0.4"},
      {"RenderTimeRepeated", {"render", "{trials}/ts_same", "--out", "{case}/a.gif"}, 1, "ts_same/timeseries.csv:3: time_s 0.1 is not after 0.1"},
      // ---- issue 33, class 15: the message names the real cause
      {"RenderPoseNaN", {"render", "{trials}/ts_nan", "--out", "{case}/a.gif"}, 1, "ts_nan/timeseries.csv:4: rear_x is NaN"},
      {"RenderGnuplotNotExecutable", {"render", "{trials}/ts_ok", "--out", "{case}/a.gif", "--gnuplot", "{tmp}/afile"}, 1, "afile': not executable"},
      {"RenderGnuplotIsDirectory", {"render", "{trials}/ts_ok", "--out", "{case}/a.gif", "--gnuplot", "{tmp}/adir"}, 1, "adir': is a directory"},
      {"RenderGnuplotNotInPath", {"render", "{trials}/ts_ok", "--out", "{case}/a.gif", "--gnuplot", "amos-no-such-gnuplot"}, 1, "not found in PATH (not installed?"},
      {"ReportGnuplotNotExecutable", {"report", "{tmp}/res_w", "--out", "{case}/b", "--gnuplot", "{tmp}/afile"}, 1, "afile': not executable"},
      {"RunExperimentFileTrialsFractional", {"run", "--experiment-file", "{tmp}/exp_trials_frac.json", "--out", "{case}/r"}, 2, "trials: must be a whole number in [-2147483647, 2147483647], got 20.5"},
      // ---- amos render (option values are checked before the trial is read)
      {"RenderNoTrial", {"render", "--out", "{case}/a.gif"}, 2, "TRIAL_DIR"},
      {"RenderTwoTrials", {"render", "{tmp}/adir", "{tmp}/adir", "--out", "{case}/a.gif"}, 2, "one TRIAL_DIR"},
      {"RenderNoOut", {"render", "{tmp}/adir"}, 2, "--out"},
      {"RenderOutSvg", {"render", "{tmp}/adir", "--out", "{case}/a.svg"}, 2, "animated SVG is not supported"},
      {"RenderOutUnknownFormat", {"render", "{tmp}/adir", "--out", "{case}/a.avi"}, 2, "'.avi'"},
      {"RenderOutNoExtension", {"render", "{tmp}/adir", "--out", "{case}/a"}, 2, "use .gif"},
      {"RenderOutUnderRegularFile", {"render", "{trials}/ts_ok", "--out", "{tmp}/afile/a.gif"}, 1, "afile"},
      {"RenderMissingDirectory", {"render", "{tmp}/nope", "--out", "{case}/a.gif"}, 1, "nope: not a directory"},
      {"RenderNoTimeSeries", {"render", "{tmp}/adir", "--out", "{case}/a.gif"}, 1, "adir/timeseries.csv"},
      {"RenderGarbageTimeSeries", {"render", "{trials}/ts_bad", "--out", "{case}/a.gif"}, 1, "ts_bad/timeseries.csv:3"},
      {"RenderTimeSeriesWithoutPoses", {"render", "{trials}/ts_cols", "--out", "{case}/a.gif"}, 1, "ts_cols/timeseries.csv"},
      {"RenderSummaryMalformed", {"render", "{trials}/ts_badsummary", "--out", "{case}/a.gif"}, 1, "ts_badsummary/summary.json"},
      {"RenderFpsZero", {"render", "{tmp}/adir", "--out", "{case}/a.gif", "--fps", "0"}, 2, "--fps must be a number in [1, 50]"},
      {"RenderFpsAbove", {"render", "{tmp}/adir", "--out", "{case}/a.gif", "--fps", "51"}, 2, "--fps"},
      {"RenderFpsNaN", {"render", "{tmp}/adir", "--out", "{case}/a.gif", "--fps", "nan"}, 2, "--fps"},
      {"RenderFpsText", {"render", "{tmp}/adir", "--out", "{case}/a.gif", "--fps", "fast"}, 2, "'fast'"},
      {"RenderFpsEmpty", {"render", "{tmp}/adir", "--out", "{case}/a.gif", "--fps", ""}, 2, "--fps"},
      {"RenderSpeedZero", {"render", "{tmp}/adir", "--out", "{case}/a.gif", "--speed", "0"}, 2, "--speed must be a number in (0, 100]"},
      {"RenderSpeedNegative", {"render", "{tmp}/adir", "--out", "{case}/a.gif", "--speed", "-2"}, 2, "--speed"},
      {"RenderSpeedInf", {"render", "{tmp}/adir", "--out", "{case}/a.gif", "--speed", "inf"}, 2, "--speed"},
      {"RenderSpeedTrailing", {"render", "{tmp}/adir", "--out", "{case}/a.gif", "--speed", "2x"}, 2, "'2x'"},
      {"RenderSizeNoX", {"render", "{tmp}/adir", "--out", "{case}/a.gif", "--size", "800"}, 2, "--size must be WxH"},
      {"RenderSizeTooSmall", {"render", "{tmp}/adir", "--out", "{case}/a.gif", "--size", "100x100"}, 2, "--size"},
      {"RenderSizeTooLarge", {"render", "{tmp}/adir", "--out", "{case}/a.gif", "--size", "4000x3000"}, 2, "--size"},
      {"RenderSizeNegative", {"render", "{tmp}/adir", "--out", "{case}/a.gif", "--size", "-800x600"}, 2, "--size"},
      {"RenderSizeFraction", {"render", "{tmp}/adir", "--out", "{case}/a.gif", "--size", "800.5x600"}, 2, "'800.5x600'"},
      {"RenderFromNegative", {"render", "{tmp}/adir", "--out", "{case}/a.gif", "--from", "-1"}, 2, "--from must be a number"},
      {"RenderFromText", {"render", "{tmp}/adir", "--out", "{case}/a.gif", "--from", "start"}, 2, "--from"},
      {"RenderFromPastTheEnd", {"render", "{trials}/ts_ok", "--out", "{case}/a.gif", "--from", "100"}, 2, "past the end of the trial"},
      {"RenderToZero", {"render", "{tmp}/adir", "--out", "{case}/a.gif", "--to", "0"}, 2, "--to must be a number"},
      {"RenderToNaN", {"render", "{tmp}/adir", "--out", "{case}/a.gif", "--to", "nan"}, 2, "--to"},
      {"RenderToBeforeFrom", {"render", "{tmp}/adir", "--out", "{case}/a.gif", "--from", "2", "--to", "1"}, 2, "--to 1 must be after --from 2"},
      {"RenderFrameCap", {"render", "{trials}/ts_ok", "--out", "{case}/a.gif", "--fps", "50", "--speed", "0.001"}, 2, "exceed the cap"},
      {"RenderDescriptionMissing", {"render", "{trials}/ts_ok", "--out", "{case}/a.gif", "--description", "{tmp}/nope.json"}, 1, "nope.json"},
      {"RenderDescriptionMalformed", {"render", "{trials}/ts_ok", "--out", "{case}/a.gif", "--description", "{tmp}/malformed.json"}, 1, "malformed.json"},
      {"RenderGnuplotMissing", {"render", "{trials}/ts_ok", "--out", "{case}/a.gif", "--gnuplot", "{tmp}/no-gnuplot"}, 1, "no-gnuplot"},
      {"RenderGnuplotEmpty", {"render", "{trials}/ts_ok", "--out", "{case}/a.gif", "--gnuplot", ""}, 2, "--gnuplot"},
      {"RenderFfmpegMissing", {"render", "{trials}/ts_ok", "--out", "{case}/a.mp4", "--ffmpeg", "{tmp}/no-ffmpeg"}, 1, "no-ffmpeg"},
      {"RenderFfmpegEmpty", {"render", "{trials}/ts_ok", "--out", "{case}/a.mp4", "--ffmpeg", ""}, 2, "--ffmpeg"},
      {"RenderUnknownOption", {"render", "{tmp}/adir", "--out", "{case}/a.gif", "--bogus"}, 2, "--bogus"},
      // ---- amos robot (serial port; a bad option is refused before the port is opened)
      {"RobotNoPort", {"robot", "--duration", "1"}, 2, "--port"},
      {"RobotPortMissing", {"robot", "--port", "{tmp}/nope-tty", "--duration", "1"}, 1, "nope-tty"},
      {"RobotPortIsDirectory", {"robot", "--port", "{tmp}/adir", "--duration", "1"}, 1, "adir"},
      {"RobotPortIsRegularFile", {"robot", "--port", "{tmp}/afile", "--duration", "1"}, 1, "afile"},
      {"RobotUnknownGait", {"robot", "--port", "{tmp}/nope-tty", "--gait", "gallop"}, 2, "gallop"},
      {"RobotCAbove", {"robot", "--port", "{tmp}/nope-tty", "--c", "0.5"}, 2, "(0, 0.19]"},
      {"RobotGaitAndC", {"robot", "--port", "{tmp}/nope-tty", "--gait", "wave", "--c", "0.05"}, 2, "--gait or --c"},
      {"RobotUnknownBjc", {"robot", "--port", "{tmp}/nope-tty", "--bjc", "on"}, 2, "--bjc"},
      {"RobotRho1Negative", {"robot", "--port", "{tmp}/nope-tty", "--rho1", "-1"}, 2, "--rho1"},
      {"RobotRho1FileMissing", {"robot", "--port", "{tmp}/nope-tty", "--rho1-file", "{tmp}/nope.json"}, 1, "nope.json"},
      {"RobotRho1FileMalformed", {"robot", "--port", "{tmp}/nope-tty", "--rho1-file", "{tmp}/malformed.json"}, 1, "malformed.json"},
      {"RobotRho1AndFile", {"robot", "--port", "{tmp}/nope-tty", "--rho1", "1", "--rho1-file", "{tmp}/rho1_ok.json"}, 2, "--rho1-file"},
      {"RobotOmegaNegative", {"robot", "--port", "{tmp}/nope-tty", "--omega", "-1"}, 2, "--omega"},
      {"RobotLearningWithValue", {"robot", "--port", "{tmp}/nope-tty", "--learning=1"}, 2, "--learning"},
      {"RobotMuNegative", {"robot", "--port", "{tmp}/nope-tty", "--learning", "--mu", "-1"}, 2, "--mu"},
      {"RobotControlRateZero", {"robot", "--port", "{tmp}/nope-tty", "--control-rate", "0"}, 2, "--control-rate"},
      {"RobotControlRateHuge", {"robot", "--port", "{tmp}/nope-tty", "--control-rate", "1e6"}, 2, "--control-rate"},
      {"RobotDurationZero", {"robot", "--port", "{tmp}/nope-tty", "--duration", "0"}, 2, "--duration"},
      {"RobotDurationNaN", {"robot", "--port", "{tmp}/nope-tty", "--duration", "nan"}, 2, "--duration"},
      {"RobotMaxSkipsNegative", {"robot", "--port", "{tmp}/nope-tty", "--max-skips", "-1"}, 2, "--max-skips"},
      {"RobotLogUnderRegularFile", {"robot", "--port", "{tmp}/nope-tty", "--log", "{tmp}/afile/x.csv"}, 1, "afile"},
      {"RobotJsonWithValue", {"robot", "--port", "{tmp}/nope-tty", "--json=1"}, 2, "--json"},
      {"RobotSerialConfigMissing", {"robot", "--port", "{tmp}/nope-tty", "--serial-config", "{tmp}/nope.json"}, 1, "nope.json"},
      {"RobotSerialConfigMalformed", {"robot", "--port", "{tmp}/nope-tty", "--serial-config", "{tmp}/malformed.json"}, 1, "malformed.json"},
      {"RobotSerialConfigDevZero", {"robot", "--port", "{tmp}/nope-tty", "--serial-config", "/dev/zero"}, 1, "/dev/zero: too large"},
      {"RobotSerialConfigHuge", {"robot", "--port", "{tmp}/nope-tty", "--serial-config", "{big}/huge.json"}, 1, "too large"},
      {"RobotPositionalArgument", {"robot", "--port", "{tmp}/nope-tty", "fast"}, 2, "positional"},
      // ---- amos log
      {"LogNoPort", {"log", "--log", "{case}/l.csv"}, 2, "--port"},
      {"LogNoLog", {"log", "--port", "{tmp}/nope-tty"}, 2, "--log"},
      {"LogPortMissing", {"log", "--port", "{tmp}/nope-tty", "--log", "{case}/l.csv", "--duration", "1"}, 1, "nope-tty"},
      {"LogDurationNegative", {"log", "--port", "{tmp}/nope-tty", "--log", "{case}/l.csv", "--duration", "-1"}, 2, "--duration"},
      {"LogRateZero", {"log", "--port", "{tmp}/nope-tty", "--log", "{case}/l.csv", "--rate", "0"}, 2, "--rate"},
      {"LogRateText", {"log", "--port", "{tmp}/nope-tty", "--log", "{case}/l.csv", "--rate", "fast"}, 2, "--rate"},
      {"LogMaxSkipsNegative", {"log", "--port", "{tmp}/nope-tty", "--log", "{case}/l.csv", "--max-skips", "-5"}, 2, "--max-skips"},
      {"LogLogUnderRegularFile", {"log", "--port", "{tmp}/nope-tty", "--log", "{tmp}/afile/x.csv"}, 1, "afile"},
      {"LogJsonWithValue", {"log", "--port", "{tmp}/nope-tty", "--log", "{case}/l.csv", "--json=1"}, 2, "--json"},
      {"LogSerialConfigMalformed", {"log", "--port", "{tmp}/nope-tty", "--log", "{case}/l.csv", "--serial-config", "{tmp}/malformed.json"}, 1, "malformed.json"},
      // ---- amos emulate (a bad option is refused before the pty is made)
      {"EmulateUnknownPacing", {"emulate", "--pacing", "fast"}, 2, "--pacing"},
      {"EmulateControlRateZero", {"emulate", "--control-rate", "0"}, 2, "--control-rate"},
      {"EmulateObstacleUnknown", {"emulate", "--obstacle", "wall:h=0.1"}, 2, "'wall'"},
      {"EmulateSeedNegative", {"emulate", "--seed", "-1"}, 2, "--seed"},
      {"EmulateNoiseNegative", {"emulate", "--noise", "-0.1"}, 2, "--noise"},
      {"EmulateLinkIsRegularFile", {"emulate", "--link", "{tmp}/afile"}, 1, "afile"},
      {"EmulateLinkUnderRegularFile", {"emulate", "--link", "{tmp}/afile/tty"}, 1, "afile"},
      {"EmulateLogUnderRegularFile", {"emulate", "--log", "{tmp}/afile/x.csv"}, 1, "afile"},
      {"EmulateDescriptionMissing", {"emulate", "--description", "{tmp}/nope.json"}, 1, "nope.json"},
      {"EmulateElectricalMalformed", {"emulate", "--electrical", "{tmp}/malformed.json"}, 1, "malformed.json"},
      {"EmulateSerialConfigMissing", {"emulate", "--serial-config", "{tmp}/nope.json"}, 1, "nope.json"},
      {"EmulateInjectUnknownKey", {"emulate", "--inject", "lightning=1"}, 2, "lightning"},
      {"EmulateInjectTrailingEmptyItem", {"emulate", "--inject", "noise=0.1,"}, 2, "empty item 2 of 2 in 'noise=0.1,'"},
      {"EmulateInjectInnerEmptyItem", {"emulate", "--inject", "noise=0.1,,drop=0.1"}, 2, "empty item 2 of 3"},
      {"EmulateInjectNoValue", {"emulate", "--inject", "noise"}, 2, "noise"},
      {"EmulateNoiseBytesAboveOne", {"emulate", "--noise-bytes", "1.5"}, 2, "--noise-bytes"},
      {"EmulateDropBytesNegative", {"emulate", "--drop-bytes", "-0.1"}, 2, "--drop-bytes"},
      {"EmulateDelayMsNegative", {"emulate", "--delay-ms", "-5"}, 2, "--delay-ms"},
      {"EmulateDelayProbNaN", {"emulate", "--delay-prob", "nan"}, 2, "--delay-prob"},
      {"EmulateSilenceAboveOne", {"emulate", "--silence", "2"}, 2, "--silence"},
      {"EmulateRxDropText", {"emulate", "--rx-drop", "some"}, 2, "--rx-drop"},
      {"EmulateDisconnectAfterNegative", {"emulate", "--disconnect-after", "-1"}, 2, "--disconnect-after"},
      {"EmulatePositionalArgument", {"emulate", "now"}, 2, "positional"},
      // ---- amos validate
      {"ValidateNoLog", {"validate"}, 2, "LOG"},
      {"ValidateLogMissing", {"validate", "{tmp}/nope.csv"}, 1, "nope.csv"},
      {"ValidateLogIsDirectory", {"validate", "{tmp}/adir"}, 1, "adir"},
      {"ValidateLogEmpty", {"validate", "{tmp}/empty.json"}, 1, "empty.json"},
      {"ValidateLogGarbage", {"validate", "{tmp}/log_garbage.csv"}, 1, "log_garbage.csv:1"},
      {"ValidateLogTruncatedRecord", {"validate", "{tmp}/log_truncated.csv"}, 1, "log_truncated.csv:5"},
      {"ValidateLogTextInColumn", {"validate", "{tmp}/log_text.csv"}, 1, "current_raw"},
      {"ValidateLogTimeGoesBack", {"validate", "{tmp}/log_back.csv"}, 1, "does not increase"},
      {"ValidateLogPeriodOfDays", {"validate", "{tmp}/log_days.csv"}, 1, "t_s"},
      {"ValidateLogWithoutCommands", {"validate", "{tmp}/log_nocmd.csv"}, 1, "no commands"},
      {"ValidateLogHuge", {"validate", "{big}/huge.csv"}, 1, "too large (more than 1 GiB"},
      {"ValidateLagAboveRange", {"validate", "{tmp}/log_ok.csv", "--lag", "11"}, 2, "--lag"},
      {"ValidateLagNegative", {"validate", "{tmp}/log_ok.csv", "--lag", "-1"}, 2, "--lag"},
      {"ValidateObstacleUnknown", {"validate", "{tmp}/log_ok.csv", "--obstacle", "wall:h=0.1"}, 2, "'wall'"},
      {"ValidateControlRateZero", {"validate", "{tmp}/log_ok.csv", "--control-rate", "0"}, 2, "--control-rate"},
      {"ValidateDescriptionMalformed", {"validate", "{tmp}/log_ok.csv", "--description", "{tmp}/malformed.json"}, 1, "malformed.json"},
      {"ValidateElectricalMissing", {"validate", "{tmp}/log_ok.csv", "--electrical", "{tmp}/nope.json"}, 1, "nope.json"},
      {"ValidateSerialConfigMalformed", {"validate", "{tmp}/log_ok.csv", "--serial-config", "{tmp}/malformed.json"}, 1, "malformed.json"},
      {"ValidateOutUnderRegularFile", {"validate", "{tmp}/log_ok.csv", "--out", "{tmp}/afile/x"}, 1, "afile"},
      {"ValidateJsonWithValue", {"validate", "{tmp}/log_ok.csv", "--json=1"}, 2, "--json"},
      {"ValidateTwoLogs", {"validate", "{tmp}/log_ok.csv", "--log", "{tmp}/log_ok.csv"}, 2, "--log"},
      {"ValidateSecondPositional", {"validate", "{tmp}/log_ok.csv", "{tmp}/log_ok.csv"}, 2, "positional"},
      // ---- amos energy-study (an --out under the case's directory is added)
      {"EnergyStudyRho1Negative", {"energy-study", "--rho1", "-1"}, 2, "--rho1"},
      {"EnergyStudyObstacleBadKind", {"energy-study", "--obstacle", "boulder:h=0.1"}, 2, "--obstacle"},
      {"EnergyStudyObstacleHeightZero", {"energy-study", "--obstacle", "carpet:h=0,run=0.06,d=0.5"}, 2, "--obstacle"},
      {"EnergyStudyObstacleNone", {"energy-study", "--obstacle", "none"}, 2, "--obstacle"},
      {"EnergyStudyWeightsMissing", {"energy-study", "--weights", "{tmp}/nope.json"}, 2, "nope.json"},
      {"EnergyStudyWeightsMalformed", {"energy-study", "--weights", "{tmp}/malformed.json"}, 2, "malformed.json"},
      {"EnergyStudyWeightsWithRho1", {"energy-study", "--weights", "{tmp}/nope.json", "--rho1", "0.3"}, 2, "--weights"},
      {"EnergyStudyRepsZero", {"energy-study", "--reps", "0"}, 2, "--reps"},
      {"EnergyStudyNoiseHuge", {"energy-study", "--noise", "3"}, 2, "--noise"},
      {"EnergyStudyControlRateZero", {"energy-study", "--control-rate", "0"}, 2, "--control-rate"},
      {"EnergyStudyTimeLimitZero", {"energy-study", "--time-limit", "0"}, 2, "--time-limit"},
      {"EnergyStudyElectricalMissing", {"energy-study", "--electrical", "{tmp}/nope.json"}, 1, "nope.json"},
      {"EnergyStudyOutUnderRegularFile", {"energy-study", "--time-limit", "1", "--reps", "1", "--out", "{tmp}/afile/x"}, 1, "afile"},
      {"EnergyStudyJsonWithValue", {"energy-study", "--json=1"}, 2, "--json"},
      // ---- amos calibrate-energy (an --out under the case's directory is added)
      // ---- amos cpg (Fig. 6B)
      {"CpgNoOut", {"cpg"}, 2, "--out"},
      {"CpgCStepZero", {"cpg", "--out", "{case}/c", "--c-step", "0"}, 2, "--c-step"},
      {"CpgCStepAboveMaxC", {"cpg", "--out", "{case}/c", "--c-step", "0.3"}, 2, "--c-step"},
      {"CpgSettleNegative", {"cpg", "--out", "{case}/c", "--settle-steps", "-1"}, 2, "--settle-steps"},
      {"CpgCyclesOne", {"cpg", "--out", "{case}/c", "--cycles", "1"}, 2, "--cycles"},
      {"CpgCyclesText", {"cpg", "--out", "{case}/c", "--cycles", "many"}, 2, "--cycles"},
      {"CpgOutIsRegularFile", {"cpg", "--out", "{tmp}/afile", "--json"}, 1, "afile"},
      {"CalibrateTargetZero", {"calibrate-energy", "--target", "0"}, 2, "--target"},
      {"CalibrateTargetNaN", {"calibrate-energy", "--target", "nan"}, 2, "--target"},
      {"CalibrateControlRateZero", {"calibrate-energy", "--control-rate", "0"}, 2, "--control-rate"},
      {"CalibrateCompareRateHuge", {"calibrate-energy", "--compare-rate", "1e6"}, 2, "--compare-rate"},
      {"CalibrateMaxPlausibleNegative", {"calibrate-energy", "--max-plausible", "-1"}, 2, "--max-plausible"},
      {"CalibrateElectricalMalformed", {"calibrate-energy", "--electrical", "{tmp}/malformed.json"}, 1, "malformed.json"},
      {"CalibrateOutUnderRegularFile", {"calibrate-energy", "--out", "{tmp}/afile/fit.json"}, 1, "afile"},
      {"CalibrateOutIsDirectory", {"calibrate-energy", "--out", "{tmp}/adir"}, 1, "adir"},
      {"CalibrateJsonWithValue", {"calibrate-energy", "--json=1"}, 2, "--json"},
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
    // Time series for amos render: a tiny valid one (every body at rest for 2 s), garbage, no poses.
    trials_ = new TempDir();
    {
      const std::string d = trials_->path();
      std::string header = "time_s", row;
      std::vector<std::string> bodies = {"rear", "front"};
      for (const char* leg : {"R0", "R1", "R2", "L0", "L1", "L2"})
        for (const char* seg : {"_coxa", "_femur", "_tibia"}) bodies.push_back(std::string(leg) + seg);
      for (const std::string& b : bodies)
        for (const char* k : {"_x", "_y", "_z", "_qw", "_qx", "_qy", "_qz"}) {
          header += "," + b + k;
          row += std::string(",") + (std::string(k) == "_qw" ? "1" : "0");
        }
      for (const char* sub : {"/ts_ok", "/ts_bad", "/ts_cols", "/ts_badsummary", "/ts_back", "/ts_same", "/ts_nan"})
        ASSERT_EQ(::mkdir((d + sub).c_str(), 0755), 0);
      std::string text = header + "\n";
      for (int i = 1; i <= 20; ++i) text += std::to_string(0.1 * i) + row + "\n";
      writeFile(d + "/ts_ok/timeseries.csv", text);
      // time going backwards on line 5, time repeated on line 3; a NaN pose on line 4
      std::string back = header + "\n", same = header + "\n", nanPose = header + "\n";
      for (double t : {0.1, 0.2, 0.4, 0.2, 0.5}) back += reports_num(t) + row + "\n";
      for (double t : {0.1, 0.1, 0.2}) same += reports_num(t) + row + "\n";
      for (int i = 1; i <= 5; ++i) {
        std::string r = row;
        if (i == 3) r.replace(r.find(",0"), 2, ",nan");  // rear_x
        nanPose += std::to_string(0.1 * i) + r + "\n";
      }
      writeFile(d + "/ts_back/timeseries.csv", back);
      writeFile(d + "/ts_same/timeseries.csv", same);
      writeFile(d + "/ts_nan/timeseries.csv", nanPose);
      writeFile(d + "/ts_ok/summary.json", "{\"obstacle\": \"none\"}\n");
      writeFile(d + "/ts_bad/timeseries.csv", "time_s,rear_x\n0.1,1\n0.2,oops\n");
      writeFile(d + "/ts_cols/timeseries.csv", "time_s,x\n0.1,1\n0.2,2\n");
      writeFile(d + "/ts_badsummary/summary.json", "{\"obstacle\": ");
    }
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
    variant("desc_maxstep.json", [](nlohmann::json& j) { j["simulation"]["max_step_s"] = 1e-8; });
    variant("desc_maxstep_tiny.json", [](nlohmann::json& j) { j["simulation"]["max_step_s"] = 5e-11; });
    variant("desc_gravity.json", [](nlohmann::json& j) { j["simulation"]["gravity"] = 0; });
    variant("desc_period.json", [](nlohmann::json& j) { j["simulation"]["control_period_s"] = 1e-6; });
    // issue 33, class 14
    variant("desc_tinymass.json", [](nlohmann::json& j) { j["trunk"]["mass"] = 1e-300; });
    variant("desc_irrange.json", [](nlohmann::json& j) { j["sensors"]["ir"]["range"] = 1e308; });
    variant("desc_stiff.json", [](nlohmann::json& j) { j["contact"]["stiffness_n_per_m"] = 1e300; });
    variant("desc_usname.json", [](nlohmann::json& j) { j["sensors"]["us"]["mounts"][0]["name"] = "middle"; });
    variant("desc_ustwice.json", [](nlohmann::json& j) { j["sensors"]["us"]["mounts"][1]["name"] = "right"; });
    variant("desc_irdist.json", [](nlohmann::json& j) { j["sensors"]["ir"]["distance"] = 0.5; });
    {
      const nlohmann::json w = nlohmann::json::parse(readFile(std::string(AMOS_DATA_DIR) + "/learned_weights.json"));
      auto weights = [&](const char* name, auto&& edit) {
        nlohmann::json j = w;
        edit(j);
        writeFile(d + "/" + name, j.dump(1));
      };
      // cells[0] is (h 0.01, wave, c 0.03, n 5, 5 converged)
      weights("w_gait.json", [](nlohmann::json& j) { j["cells"][0]["gait"] = "tetrapod"; });
      weights("w_gaitname.json", [](nlohmann::json& j) { j["cells"][0]["gait"] = "gallop"; });
      weights("w_nconv.json", [](nlohmann::json& j) { j["cells"][0]["n_converged"] = 7; });
      weights("w_frac.json", [](nlohmann::json& j) { j["cells"][0]["converged_fraction"] = 0.2; });
      weights("w_mu.json", [](nlohmann::json& j) { j["mu"] = -1; });
    }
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
    makeRobotLogs(d);
    writeFile(d + "/exp_unknown.json", R"({"experiment": "weights", "bogus": 1})");
    writeFile(d + "/exp_trials.json", R"({"experiment": "weights", "heights_m": [0.05], "gaits": ["wave"], "obstacle": "step:h={h}", "trials": 1e300})");
    writeFile(d + "/exp_seed.json", R"({"experiment": "weights", "heights_m": [0.05], "gaits": ["wave"], "obstacle": "step:h={h}", "seed": -1})");
    // Issue 33: a value 100 000 levels deep; keys twice (the trunk's mass: which one?).
    const std::string deep = std::string(100000, '[') + std::string(100000, ']');
    writeFile(d + "/deep.json", "{\"x\": " + deep + "}\n");
    {
      std::string text = desc.dump(1);
      const std::string trunk = "\"trunk\": {";
      text.insert(text.find(trunk) + trunk.size(), "\"mass\": 300, ");
      writeFile(d + "/desc_dupkey.json", text);
    }
    writeFile(d + "/rho1_dupkey.json", R"({"rho1_right": 0.5, "rho1_left": 0.5, "rho1_left": 5})");
    writeFile(d + "/exp_dupkey.json", R"({"experiment": "weights", "heights_m": [0.05], "gaits": ["wave"], "obstacle": "step:h={h}", "trials": 1, "trials": 20})");
    ASSERT_EQ(::mkdir((d + "/inputs_dup").c_str(), 0755), 0);
    writeFile(d + "/inputs_dup/report_inputs.json", R"({"inputs": ["a"], "inputs": ["b"]})");
    writeFile(d + "/exp_noh.json", R"({"experiment": "weights", "heights_m": [0.02, 0.04], "gaits": ["wave"], "obstacle": "step:h=0.15"})");
    ASSERT_EQ(::mkdir((d + "/bundle").c_str(), 0755), 0);
    writeFile(d + "/bundle/manifest.json", R"({"format": "amos-report-1", "inputs": []})");
    // Sparse files far over the limits, apart from the suite's files (whose content every
    // case compares): nothing may read them.
    big_ = new TempDir();
    for (const auto& [name, size] : {std::pair<const char*, long long>{"huge.json", 20ll << 30}, {"huge.csv", 20ll << 30}}) {
      writeFile(big_->path() + "/" + name, "");
      ASSERT_EQ(::truncate((big_->path() + "/" + name).c_str(), size), 0);
    }
    writeFile(d + "/exp_trials_frac.json", R"({"experiment": "weights", "heights_m": [0.05], "gaits": ["wave"], "obstacle": "step:h={h}", "trials": 20.5})");
    writeFile(d + "/exp_quickkey.json", R"({"experiment": "weights", "heights_m": [0.05], "gaits": ["wave"], "obstacle": "step:h={h}", "quick": {"trails": 1}})");
    writeFile(d + "/exp_quicktype.json", R"({"experiment": "weights", "heights_m": [0.05], "gaits": ["wave"], "obstacle": "step:h={h}", "quick": {"mu": "small"}})");
    writeFile(d + "/exp_noquick.json", R"({"experiment": "weights", "heights_m": [0.05], "gaits": ["wave"], "obstacle": "step:h={h}"})");
  }

  // The results directories take a few amos runs: made only in the processes that need them
  // (ctest runs every case in a process of its own).
  static void needResults() {
    static bool made = false;
    if (!made) makeResultsDirectories(files_->path());
    made = true;
  }

  // Small results directories of amos run (a few seconds of simulated learning each), and
  // damaged copies of them.
  static void makeResultsDirectories(const std::string& d) {
    const std::vector<std::string> small = {"--quick", "--gaits", "wave", "--trials", "1", "--time-limit", "2", "--jobs", "1"};
    auto run = [&](std::vector<std::string> args, const std::string& out) {
      args.insert(args.end(), small.begin(), small.end());
      args.insert(args.end(), {"--out", d + "/" + out});
      const RunResult r = runAmos(args, 120.0);
      ASSERT_EQ(r.exit_code, 0) << out << ": " << r.err;
    };
    run({"run", "weights", "--heights", "0.05"}, "res_w");
    run({"run", "weights", "--heights", "0.08"}, "res_w2");
    run({"run", "weights", "--heights", "0.05,0.08", "--shard", "0/2"}, "res_half");
    run({"run", "convergence", "--series", "none"}, "res_c");
    const std::string manifest = readFile(d + "/res_w/manifest.json");
    const std::string records = readFile(d + "/res_w/records.jsonl");
    auto dir = [&](const std::string& name, const std::string& m, const std::string& r) {
      ASSERT_EQ(::mkdir((d + "/" + name).c_str(), 0755), 0);
      writeFile(d + "/" + name + "/manifest.json", m);
      writeFile(d + "/" + name + "/records.jsonl", r);
    };
    dir("res_garbage", manifest, records + "not json\n");
    dir("res_nomanifest", "", records);
    ::unlink((d + "/res_nomanifest/manifest.json").c_str());
    {  // the same run, recorded with another result
      nlohmann::json other = nlohmann::json::parse(records.substr(0, records.find('\n')));
      other["time_s"] = other.value("time_s", 0.0) + 1;  // not wall_s: timings aside, a run is the same (records/SameRun.h)
      dir("res_conflict", manifest, other.dump() + "\n");
    }
    dir("res_recdir", manifest, "");
    ::unlink((d + "/res_recdir/records.jsonl").c_str());
    ASSERT_EQ(::mkdir((d + "/res_recdir/records.jsonl").c_str(), 0755), 0);
    dir("res_devnull", manifest, "");
    ::unlink((d + "/res_devnull/records.jsonl").c_str());
    ASSERT_EQ(::symlink("/dev/null", (d + "/res_devnull/records.jsonl").c_str()), 0);
    {
      const std::string h = big_->path() + "/res_huge";
      ASSERT_EQ(::mkdir(h.c_str(), 0755), 0);
      writeFile(h + "/manifest.json", manifest);
      writeFile(h + "/records.jsonl", records);
      ASSERT_EQ(::truncate((h + "/records.jsonl").c_str(), 20ll << 30), 0);
    }
    nlohmann::json foreign = nlohmann::json::parse(records.substr(0, records.find('\n')));
    foreign["key"] = "h=0.999/c=0.03/rep=0";
    dir("res_foreign", manifest, records + foreign.dump() + "\n");
    dir("res_badjson", manifest.substr(0, manifest.size() / 2), records);
    dir("res_notmanifest", R"({"experiment": "weights"})", records);
    nlohmann::json bad = nlohmann::json::parse(manifest);
    bad["config"]["trials"] = 0;
    dir("res_badconfig", bad.dump(1), records);
    // Issue 33: records and manifests nested too deep or with a key twice; a manifest whose
    // config was edited (mu) or made unreadable (trials) under its unchanged config_hash.
    {
      const std::string deep = std::string(100000, '[') + std::string(100000, ']');
      dir("res_deeprec", manifest, records + "{\"key\": \"k\", \"x\": " + deep + "}\n");
      std::string m = manifest;
      m.insert(m.find('\n', m.find('\n') + 1) + 1, "\"x\": " + deep + ",\n");  // on line 3
      dir("res_deepmanifest", m, records);
      std::string twice = records.substr(0, records.find('\n'));
      twice.insert(1, "\"time_s\": 1, \"time_s\": 2, ");
      dir("res_dupkeyrec", manifest, records + twice + "\n");
      std::string mu = manifest;
      const std::string config = "\"config\": {";
      mu.insert(mu.find(config) + config.size(), "\"mu\": 0.5, ");
      dir("res_dupkeymanifest", mu, records);
      nlohmann::json edited = nlohmann::json::parse(manifest);
      edited["config"]["mu"] = 0.5;
      dir("res_edited", edited.dump(2), records);
      edited["config"]["mu"] = nlohmann::json::parse(manifest)["config"]["mu"];
      edited["config"]["trials"] = 1e308;
      dir("res_trialshuge", edited.dump(2), records);
    }
  }

  // Robot logs for amos validate: a real one (8 records of amos robot against amos emulate,
  // the fuzz seed) and damaged versions of it.
  static void makeRobotLogs(const std::string& d) {
    const std::string ok = readFile(std::string(AMOS_DATA_DIR) + "/../tests/fuzz/corpus/robot_log/robot_wave.csv");
    ASSERT_FALSE(ok.empty());
    writeFile(d + "/log_ok.csv", ok);
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(ok);
    for (std::string line; std::getline(in, line);) {
      rows.emplace_back();
      std::stringstream ss(line);
      for (std::string f; std::getline(ss, f, ',');) rows.back().push_back(f);
    }
    const std::vector<std::string>& header = rows[0];
    auto col = [&](const std::string& n) { return std::find(header.begin(), header.end(), n) - header.begin(); };
    auto text = [](const std::vector<std::vector<std::string>>& rs) {
      std::string t;
      for (const auto& r : rs) {
        for (size_t i = 0; i < r.size(); ++i) t += (i ? "," : "") + r[i];
        t += "\n";
      }
      return t;
    };
    auto variant = [&](const char* name, auto&& edit) {
      auto rs = rows;
      edit(rs);
      writeFile(d + "/" + name, text(rs));
    };
    writeFile(d + "/log_garbage.csv", "hello,world\n1,2\n");
    variant("log_truncated.csv", [&](auto& rs) { rs[4].resize(10); });
    variant("log_text.csv", [&](auto& rs) { rs[2][col("current_raw")] = "abc"; });
    variant("log_back.csv", [&](auto& rs) { rs[3][col("t_s")] = rs[2][col("t_s")]; });
    variant("log_days.csv", [&](auto& rs) {
      for (size_t k = 1; k < rs.size(); ++k) rs[k][col("t_s")] = std::to_string(86400 * k);
    });
    variant("log_nocmd.csv", [&](auto& rs) {
      for (size_t k = 1; k < rs.size(); ++k)
        for (size_t i = 0; i < header.size(); ++i)
          if (header[i].rfind("cmd_", 0) == 0) rs[k][i] = "nan";
    });
  }

  // Every file below dir with its content (to see that no case changed the suite's files).
  static std::string contentOf(const std::string& dir) {
    std::string all;
    for (const std::string& f : listFiles(dir)) all += f + "\n" + readFile(dir + "/" + f) + "\n";
    return all;
  }
  static void TearDownTestSuite() {
    delete files_;
    files_ = nullptr;
    delete big_;
    big_ = nullptr;
    delete trials_;
    trials_ = nullptr;
  }

 protected:
  static TempDir* files_;
  static TempDir* big_;     // {big}: the sparse huge files
  static TempDir* trials_;  // {trials}: trial fixtures of the render cases
};
TempDir* BadInputTest::files_ = nullptr;
TempDir* BadInputTest::big_ = nullptr;
TempDir* BadInputTest::trials_ = nullptr;

std::string substitute(std::string s, const std::string& tmp, const std::string& dir, const std::string& big,
                       const std::string& trials) {
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"{tmp}", tmp}, {"{case}", dir},
                                   {"{data}", AMOS_DATA_DIR}, {"{big}", big}, {"{trials}", trials}})
    for (size_t p; (p = s.find(key)) != std::string::npos;) s.replace(p, key.size(), value);
  return s;
}

// Each case exits cleanly with one line naming the problem.
TEST_P(BadInputTest, Refused) {
  const BadInput& c = GetParam();
  if (!available(c.needs)) GTEST_SKIP() << "no " << c.needs << " yet";
  TempDir work;
  std::vector<std::string> args;
  for (const std::string& a : c.args)
    args.push_back(substitute(a, files_->path(), work.path(), big_->path(), trials_->path()));
  // Trials also get an output directory (unless the case is about --out): a failing
  // trial must not leave a summary or a time series there.
  bool hasOut = false;
  for (const std::string& a : args) hasOut = hasOut || a.rfind("--out", 0) == 0;
  if (!args.empty() && (args[0] == "trial" || args[0] == "learn") && !hasOut) args.insert(args.begin() + 1, {"--out", work.path() + "/out"});
  // The studies write into the source tree by default: never let a case get there.
  if (!args.empty() && args[0] == "energy-study" && !hasOut) args.insert(args.begin() + 1, {"--out", work.path() + "/study"});
  if (!args.empty() && args[0] == "calibrate-energy" && !hasOut)
    args.insert(args.begin() + 1, {"--out", work.path() + "/fit.json"});
  bool results = c.copy != nullptr;
  for (const std::string& a : c.args)
    results = results || a.find("{tmp}/res_") != std::string::npos || a.find("{big}/res_") != std::string::npos;
  if (results) needResults();
  const std::string snapshot = contentOf(files_->path());
  if (c.copy) std::filesystem::copy(files_->path() + "/" + c.copy, work.path() + "/" + c.copy, std::filesystem::copy_options::recursive);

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

  // The suite's files are as they were (no case resumed into or rewrote one of them).
  EXPECT_EQ(contentOf(files_->path()), snapshot) << "a case changed the suite's files";
  // The subcommands other than trial, learn and bench leave no file at all (besides a copied
  // directory they were given, and .part files); in particular no result, log or bundle.
  if (!args.empty() && args[0] != "trial" && args[0] != "learn" && args[0] != "bench") {
    for (const std::string& f : listFiles(work.path()))
      EXPECT_TRUE((c.copy && f.rfind(std::string(c.copy) + "/", 0) == 0) ||
                  (f.size() > 5 && f.compare(f.size() - 5, 5, ".part") == 0))
          << "left " << work.path() << "/" << f;
  }
  EXPECT_LT(r.wall_s, 20.0) << "slow: bad input should be refused before any real work";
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

TEST(BadInputTable, CoversEveryOptionOfEverySubcommand) {
  // Every subcommand that `amos --help` lists has cases, and every option in its --help
  // appears in at least one of them.
  const RunResult top = runAmos({"--help"}, 30.0);
  ASSERT_EQ(top.exit_code, 0);
  std::vector<std::string> commands;
  std::istringstream lines(top.out);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("  ", 0) != 0 || line.size() < 3 || line[2] == '-') continue;
    commands.push_back(line.substr(2, line.find(' ', 2) - 2));
  }
  EXPECT_GE(commands.size(), 12u);
  for (const std::string& cmd : commands) {
    const std::string& help = helpOf(cmd);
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
