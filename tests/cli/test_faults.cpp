// Numerical faults and kills, through the amos executable:
//  - a trial whose simulation diverges is stopped and recorded as "diverged" with its
//    reason (exit 1, summary.json and the complete time series still written);
//  - `amos trial --out DIR` killed (SIGKILL) at random points leaves only absent files,
//    complete readable files, or *.part / *.tmp<pid> temporaries.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <cmath>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <thread>

#include "tests/cli/Subprocess.h"

namespace amos::clitest {
namespace {

nlohmann::json shippedDescription() {
  return nlohmann::json::parse(readFile(std::string(AMOS_DATA_DIR) + "/amos2.json"));
}

// Splits a CSV line (no quoting in amos's files).
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) out.push_back(c);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// A finished time series: a header, at least one row, every row complete and numeric,
// times increasing, the file ending with a newline. Returns the number of rows.
size_t checkTimeseries(const std::string& path, std::string* why) {
  const std::string text = readFile(path);
  if (text.empty() || text.back() != '\n') {
    *why = "does not end with a newline";
    return 0;
  }
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  const size_t columns = cells(line).size();
  if (columns < 2 || line.rfind("time_s,", 0) != 0) {
    *why = "bad header";
    return 0;
  }
  size_t rows = 0;
  double last = -1;
  while (std::getline(in, line)) {
    const std::vector<std::string> c = cells(line);
    if (c.size() != columns) {
      *why = "row " + std::to_string(rows + 1) + " has " + std::to_string(c.size()) + " of " + std::to_string(columns) + " cells";
      return 0;
    }
    for (const std::string& v : c) {
      char* end = nullptr;
      (void)std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0') {
        *why = "row " + std::to_string(rows + 1) + ": not a number '" + v + "'";
        return 0;
      }
    }
    const double t = std::strtod(c[0].c_str(), nullptr);
    if (!(t > last)) {
      *why = "time does not increase at row " + std::to_string(rows + 1);
      return 0;
    }
    last = t;
    ++rows;
  }
  if (rows == 0) *why = "no rows";
  return rows;
}

struct Diverging {
  const char* name;
  std::vector<std::string> extra;
  std::function<void(nlohmann::json&)> edit;
};

void PrintTo(const Diverging& d, std::ostream* os) { *os << d.name; }

class DivergedTrial : public ::testing::TestWithParam<Diverging> {};

// Stopped and recorded as diverged, with its reason.
TEST_P(DivergedTrial, Stops) {
  const Diverging& d = GetParam();
  TempDir dir;
  nlohmann::json desc = shippedDescription();
  d.edit(desc);
  writeFile(dir.path() + "/absurd.json", desc.dump(1));
  std::vector<std::string> args{"trial", "--controller", "open-loop", "--time-limit", "5", "--description",
                                dir.path() + "/absurd.json", "--out", dir.path() + "/out", "--json"};
  args.insert(args.end(), d.extra.begin(), d.extra.end());
  const RunResult r = runAmos(args, 240.0);
  SCOPED_TRACE("stdout: " + r.out + "\nstderr: " + r.err);
  ASSERT_FALSE(r.timed_out);
  ASSERT_EQ(r.signal, 0);
  EXPECT_EQ(r.exit_code, 1) << "a diverged trial is a runtime failure";
  // The last stdout line is the summary.
  const std::string out = r.out.substr(0, r.out.find_last_not_of('\n') + 1);
  const nlohmann::json j = nlohmann::json::parse(out.substr(out.rfind('\n') + 1));
  EXPECT_EQ(j.at("outcome"), "diverged");
  const std::string reason = j.at("reason");
  EXPECT_FALSE(reason.empty());
  EXPECT_EQ(reason.find('\n'), std::string::npos) << "the reason is one line";
  EXPECT_LT(j.at("time_s").get<double>(), 5.0) << "stopped before the time limit";
  // The result files are there and complete.
  const nlohmann::json summary = nlohmann::json::parse(readFile(dir.path() + "/out/summary.json"));
  EXPECT_EQ(summary.at("outcome"), "diverged");
  EXPECT_EQ(summary.at("reason"), reason);
  EXPECT_FALSE(exists(dir.path() + "/out/timeseries.csv.part"));
  std::string why;
  if (j.at("control_steps").get<long>() > 0) {
    EXPECT_GT(checkTimeseries(dir.path() + "/out/timeseries.csv", &why), 0u) << why;
  }
  EXPECT_EQ(r.err.find("SimTK Exception"), std::string::npos);
}

const Diverging kDiverging[] = {
    // A contact spring far too stiff for the fixed step: the feet are shot off the floor.
    {"StiffContactLargeStep", {"--max-step", "0.01"},
     [](nlohmann::json& j) { j["contact"]["stiffness_n_per_m"] = 1e9; j["contact"]["dissipation_n_s_per_m"] = 0; }},
    // The same at the description's own step: the state turns NaN within one control
    // period, which Simbody reports itself (a NaN inertia) before the period's check.
    {"StiffContactOwnStep", {},
     [](nlohmann::json& j) { j["contact"]["stiffness_n_per_m"] = 1e9; j["contact"]["dissipation_n_s_per_m"] = 0; }},
    // Servos a thousand times too strong with stiff joint stops.
    {"AbsurdServos", {"--max-step", "0.01"},
     [](nlohmann::json& j) {
       j["servo"]["position_gain_per_rad"] = 1e6;
       j["servo"]["stall_torque_nm"] = 1e4;
       j["servo"]["stop_stiffness_nm_per_rad"] = 1e9;
     }},
};

INSTANTIATE_TEST_SUITE_P(Cli, DivergedTrial, ::testing::ValuesIn(kDiverging),
                         [](const ::testing::TestParamInfo<Diverging>& i) { return std::string(i.param.name); });

// ---------------------------------------------------------------------------------------

// What a killed writer may leave in its output directory.
void checkLeftovers(const std::string& dir, const std::string& label, int* complete_summaries, int* complete_series) {
  SCOPED_TRACE(label);
  bool summary = false, series = false;
  for (const std::string& f : listFiles(dir)) {
    const std::string path = dir + "/" + f;
    if (f == "summary.json") {
      summary = true;
      nlohmann::json j;
      ASSERT_NO_THROW(j = nlohmann::json::parse(readFile(path))) << "summary.json is corrupt";
      EXPECT_TRUE(j.contains("outcome") && j.contains("time_s") && j.contains("version")) << "summary.json incomplete";
      ++*complete_summaries;
    } else if (f == "timeseries.csv") {
      series = true;
      std::string why;
      EXPECT_GT(checkTimeseries(path, &why), 0u) << "timeseries.csv is corrupt: " << why;
      ++*complete_series;
    } else if (f == "timeseries.csv.part" || f.rfind("summary.json.tmp", 0) == 0) {
      // an unfinished file under its temporary name: allowed
    } else if (f == ".lock") {
      // the trial's ownership of DIR (OwnerLock): not a result
    } else {
      ADD_FAILURE() << "unexpected file " << f;
    }
  }
  // The time series is committed before the summary is written.
  if (summary) {
    EXPECT_TRUE(series) << "summary.json without timeseries.csv";
  }
  if (series) {
    EXPECT_FALSE(exists(dir + "/timeseries.csv.part")) << "both timeseries.csv and its .part";
  }
}

TEST(KilledTrial, LeavesOnlyCompleteFilesOrTemporaries) {
  const std::vector<std::string> base{"trial", "--controller", "open-loop", "--time-limit", "3"};
  // How long a whole run takes here (sanitizer builds are slower), then kill points
  // spread over it and a little beyond, from fixed seeds.
  TempDir full;
  std::vector<std::string> args = base;
  args.insert(args.end(), {"--out", full.path() + "/out"});
  const RunResult r = runAmos(args, 240.0);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  int summaries = 0, series = 0;
  checkLeftovers(full.path() + "/out", "uninterrupted run", &summaries, &series);
  ASSERT_EQ(summaries, 1);
  ASSERT_EQ(series, 1);
  double total = r.wall_s;  // re-measured by every run that finishes

  // 16 runs must really be killed while running; a run that had already finished (load
  // on the machine changes the duration) is checked as well and another seed is tried.
  constexpr int kKills = 16, kMaxRuns = 48;
  summaries = series = 0;
  int killed = 0, finished = 0;
  for (int seed = 1; killed < kKills && seed <= kMaxRuns; ++seed) {
    std::mt19937 rng(static_cast<unsigned>(seed));
    // Points cluster near the end (where the files are committed) as well as anywhere.
    const double at = seed % 4 == 0 ? total * std::uniform_real_distribution<double>(0.8, 1.0)(rng)
                                    : total * std::uniform_real_distribution<double>(0.0, 0.9)(rng);
    TempDir dir;
    std::vector<std::string> a = base;
    a.insert(a.end(), {"--seed", std::to_string(seed), "--out", dir.path() + "/out"});
    const auto t0 = std::chrono::steady_clock::now();
    const pid_t pid = spawnAmos(a);
    int status = 0;
    bool exited = false;
    while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < at) {
      if (::waitpid(pid, &status, WNOHANG) == pid) {
        exited = true;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    if (!exited) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
    }
    if (WIFSIGNALED(status)) {
      ++killed;
    } else {
      ++finished;
      total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    std::ostringstream label;
    label << "seed " << seed << ", killed after " << at << " s of about " << total << " s";
    checkLeftovers(dir.path() + "/out", label.str(), &summaries, &series);
  }
  std::cout << "kill points: " << killed << " killed while running, " << finished << " runs had finished; "
            << "complete files found: " << series << " time series, " << summaries << " summaries\n";
  EXPECT_EQ(killed, kKills);
}

}  // namespace
}  // namespace amos::clitest
