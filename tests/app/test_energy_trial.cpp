// The energy fields of real trials on the Simbody model: `amos trial` reports them (summary,
// --json line, time series), epsilon is consistent with energy/(m g distance), and the
// calibrated parameters reproduce the real robot's epsilon = 23.6 on the reference walk.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "app/Cli.h"
#include "experiments/EnergyRuns.h"
#include "render/ClimbPhases.h"
#include "energetics/ServoElectrical.h"

using namespace amos;
using namespace amos::app;
using namespace amos::sim;  // the trial loop and trials (sim/)

namespace {

// Runs a registered subcommand in-process, returning its exit code and stdout.
// Runs a subcommand in-process with stdout captured into `out` and stderr into `err`.
int runCommand(const std::string& name, const std::vector<std::string>& args, std::string& out, std::string* err = nullptr) {
  std::ostringstream captured, capturedErr;
  std::streambuf* old = std::cout.rdbuf(captured.rdbuf());
  std::streambuf* oldErr = std::cerr.rdbuf(capturedErr.rdbuf());
  int rc = -1;
  try {
    rc = commandRegistry().at(name).run(args);
  } catch (...) {
    std::cout.rdbuf(old);
    std::cerr.rdbuf(oldErr);
    throw;
  }
  std::cout.rdbuf(old);
  std::cerr.rdbuf(oldErr);
  out = captured.str();
  if (err) *err = capturedErr.str();
  return rc;
}

std::string lastLine(const std::string& s) {
  std::string t = s;
  while (!t.empty() && t.back() == '\n') t.pop_back();
  const auto nl = t.find_last_of('\n');
  return nl == std::string::npos ? t : t.substr(nl + 1);
}

std::string tempDir() {
  std::string tmpl = ::testing::TempDir() + "amos_energy_test_XXXXXX";
  const char* d = mkdtemp(tmpl.data());
  if (!d) throw std::runtime_error("mkdtemp failed");
  return d;
}

// A CSV file as rows of fields (the first row its header).
std::vector<std::vector<std::string>> readCsv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    rows.push_back(f);
  }
  return rows;
}
int column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

}  // namespace

TEST(EnergyTrial, AmosTrialReportsEnergyAndConsistentEpsilon) {
  const std::string dir = tempDir();
  std::string out, err;
  ASSERT_EQ(runCommand("trial", {"--gait", "wave", "--control-rate", "27", "--time-limit", "4", "--rho1", "0", "--out", dir, "--json"}, out, &err), 0);
  const nlohmann::json j = nlohmann::json::parse(out);  // stdout is the one JSON document
  for (const char* k : {"energy_ws", "mean_current_a", "mean_power_w", "specific_resistance"})
    ASSERT_TRUE(j.contains(k) && j[k].is_number()) << k << " missing in " << j.dump();
  EXPECT_NE(err.find("specific resistance"), std::string::npos);  // the human-readable line, on stderr
  const double mg = 5.799 * 9.81;
  ASSERT_NEAR(j["mass_kg"].get<double>() * 9.81, mg, 0.01);
  EXPECT_GT(j["distance_m"].get<double>(), 0.05);
  EXPECT_NEAR(j["specific_resistance"].get<double>(),
              j["energy_ws"].get<double>() / (j["energetics"]["mg_n"].get<double>() * j["distance_m"].get<double>()), 1e-9);
  EXPECT_NEAR(j["energetics"]["mg_n"].get<double>(), mg, 0.01);
  EXPECT_NEAR(j["mean_power_w"].get<double>(), j["energy_ws"].get<double>() / j["time_s"].get<double>(), 1e-6);
  EXPECT_NEAR(j["mean_current_a"].get<double>() * 5.0, j["mean_power_w"].get<double>(), 1e-9);
  // A walking AMOS II draws a few to some tens of amperes from its 5 V bus.
  EXPECT_GT(j["mean_current_a"].get<double>(), 1.0);
  EXPECT_LT(j["mean_current_a"].get<double>(), 40.0);
  const auto& e = j["energetics"];
  EXPECT_EQ(e["resolution"], "step");
  EXPECT_EQ(e["physics_steps"].get<long>(), 25 * j["control_steps"].get<long>());
  double groups = 0, legs = 0;
  for (const char* g : {"TC", "CTr", "FTi", "BJ"}) groups += e["energy_by_group_ws"][g].get<double>();
  for (const char* g : {"R0", "R1", "R2", "L0", "L1", "L2", "BJ"}) legs += e["energy_by_leg_ws"][g].get<double>();
  EXPECT_NEAR(groups, j["energy_ws"].get<double>(), 1e-6 * j["energy_ws"].get<double>());
  EXPECT_NEAR(legs, j["energy_ws"].get<double>(), 1e-6 * j["energy_ws"].get<double>());
  EXPECT_TRUE(e["sensor_specific_resistance"].is_number());
  EXPECT_LT(e["max_line_residual_nm"].get<double>(), 1e-9);  // model servo = electrical servo line
  // Each fact once: the top-level figures are not repeated in "energetics".
  for (const char* k : {"energy_ws", "mean_current_a", "mean_power_w", "specific_resistance", "distance_m",
                        "speed_m_s", "duration_s"})
    EXPECT_FALSE(e.contains(k)) << k;
  EXPECT_EQ(e["bus_clamp_ws"].get<double>(), 0.0);  // dissipate policy: no clamp, and no round-off shown

  // The summary file is the same object; the time series has the five energy columns,
  // and its last cumulative energy is the trial's.
  std::ifstream sf(dir + "/summary.json");
  const nlohmann::json file = nlohmann::json::parse(sf);
  EXPECT_DOUBLE_EQ(file["energy_ws"].get<double>(), j["energy_ws"].get<double>());
  const std::vector<std::vector<std::string>> ts = readCsv(dir + "/timeseries.csv");
  ASSERT_GT(ts.size(), 2u);
  for (const char* c : {"supply_current_a", "current_adc", "sensor_current_a", "power_w", "energy_ws"})
    EXPECT_GE(column(ts[0], c), 0) << c;
  EXPECT_NEAR(std::stod(ts.back()[column(ts[0], "energy_ws")]), j["energy_ws"].get<double>(), 1e-6);
  std::system(("rm -rf '" + dir + "'").c_str());
}

TEST(EnergyTrial, PeriodResolutionIsSelectableAndBadOnesAreUsageErrors) {
  std::string out;
  ASSERT_EQ(runCommand("trial", {"--control-rate", "27", "--time-limit", "1", "--energy-resolution", "period", "--json"}, out), 0);
  EXPECT_EQ(nlohmann::json::parse(lastLine(out))["energetics"]["resolution"], "period");
  EXPECT_THROW(runCommand("trial", {"--energy-resolution", "fine"}, out), UsageError);
}

// The calibration: the reference walk of experiment 6 (wave gait, 1 m, no obstacle, at the
// real robot's 27 Hz) with the shipped parameter file gives the real robot's 23.6 (+-10 %).
TEST(EnergyCalibration, ReferenceWalkReproducesRealRobotEpsilon) {
  const energetics::ElectricalParams ep = energetics::loadElectricalParams(energetics::defaultParameterFile());
  const EnergyRunResult r = runEnergyTrial(flatReferenceSetup(ep, 27.0));
  ASSERT_EQ(r.trial.outcome, "success");
  EXPECT_NEAR(r.energy.specific_resistance, 23.6, 2.36);
  EXPECT_NEAR(r.energy.specific_resistance, r.energy.energy_ws / (r.energy.mg_n * r.trial.distance_m), 1e-9);
  // The fitted value itself is physically plausible (not negative, below 0.2 A per servo).
  EXPECT_GT(ep.quiescent_current_a, 0.0);
  EXPECT_LT(ep.quiescent_current_a, 0.2);
}

// Issue 30: over a step 20 cm ahead (a climb of 23 s at 27 Hz) the trial's energy is split by
// the phases of its climb; the phases are reached in order, tile the trial's time, add up to
// its energy and control periods, and the time series' phase column says the same row by row.
TEST(EnergyTrial, PhasesOfAClimbSplitTheTrialsEnergy) {
  const std::string dir = tempDir();
  std::string out, err;
  ASSERT_EQ(runCommand("trial", {"--obstacle", "step:h=0.04,d=0.2", "--rho1", "0.3", "--control-rate", "27", "--distance", "0.7",
                                 "--time-limit", "30", "--out", dir, "--json"},
                       out, &err),
            0)
      << err;
  const nlohmann::json j = nlohmann::json::parse(out);
  ASSERT_TRUE(j.contains("phases") && j["phases"].is_array()) << j.dump();
  const nlohmann::json& ps = j["phases"];
  const std::vector<std::string> order = {"approach", "front_legs_on", "trunk_over", "hind_legs_up", "walking_on"};
  ASSERT_EQ(j["outcome"], "success");
  ASSERT_EQ(ps.size(), order.size()) << ps.dump();
  double energy = 0, t = 0;
  long periods = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const nlohmann::json& p = ps[i];
    EXPECT_EQ(p["name"], order[i]);
    EXPECT_NEAR(p["t_start_s"].get<double>(), t, 1e-9) << i;
    t = p["t_end_s"].get<double>();
    EXPECT_NEAR(p["duration_s"].get<double>(), t - p["t_start_s"].get<double>(), 1e-12);
    energy += p["energy_ws"].get<double>();
    periods += p["control_periods"].get<long>();
    double parts = p["energy_by_group_ws"]["BJ"].get<double>(), groups = 0;
    for (const char* k : {"front", "middle", "hind"}) parts += p["energy_by_pair_ws"][k].get<double>();
    for (const char* k : {"TC", "CTr", "FTi", "BJ"}) groups += p["energy_by_group_ws"][k].get<double>();
    EXPECT_NEAR(parts, p["energy_ws"].get<double>(), 1e-9 * j["energy_ws"].get<double>());
    EXPECT_NEAR(groups, p["energy_ws"].get<double>(), 1e-9 * j["energy_ws"].get<double>());
    if (p["control_periods"].get<long>() > 0) {
      EXPECT_NEAR(p["mean_power_w"].get<double>(), p["energy_ws"].get<double>() / p["duration_s"].get<double>(), 1e-9);
    }
  }
  EXPECT_NEAR(energy, j["energy_ws"].get<double>(), 1e-9 * j["energy_ws"].get<double>());
  EXPECT_EQ(periods, j["control_steps"].get<long>());
  EXPECT_NEAR(t, j["time_s"].get<double>(), 0.11);  // the last period's end (time_s: its start)
  // The time series: one phase number per row (world::ClimbPhase), as many rows per phase as
  // its control periods.
  const std::vector<std::vector<std::string>> ts = readCsv(dir + "/timeseries.csv");
  const int c = column(ts[0], "phase");
  ASSERT_GE(c, 0);
  std::vector<long> rows(order.size());
  for (std::size_t r = 1; r < ts.size(); ++r) {
    const int k = std::stoi(ts[r][c]);
    ASSERT_GE(k, 0);
    ASSERT_LT(k, 5);
    ++rows[k];
  }
  for (std::size_t i = 0; i < ps.size(); ++i) EXPECT_EQ(rows[i], ps[i]["control_periods"].get<long>()) << i;
  // The pictures find the same phase in every row from the poses the file holds (one definition).
  const reports::CsvTable table = reports::readCsv(dir + "/timeseries.csv");
  const reports::RobotGeometry g = reports::readGeometry(j["description"].get<std::string>());
  const reports::ClimbInstants ci =
      reports::findClimbInstants(table, g, reports::obstacleProfile(j["obstacle"].get<std::string>(), g.trunk_length / 2));
  for (std::size_t r = 0; r < table.rows.size(); ++r)
    ASSERT_EQ(reports::climbPhase(ci, r), order.at(static_cast<std::size_t>(table.at(r, "phase")))) << "row " << r;
  std::system(("rm -rf '" + dir + "'").c_str());
}

// A trial that ends at the face has the phases it reached: starting 5 cm from the step, the
// front tip is within 12 cm of it at once (approach reached, no period in it), and the reflex
// ends the trial with the front legs not yet up.
TEST(EnergyTrial, ATrialEndedAtTheFaceHasThePhasesItReached) {
  std::string out;
  ASSERT_EQ(runCommand("trial", {"--obstacle", "step:h=0.04,d=0.05", "--rho1", "1", "--time-limit", "12", "--json"}, out), 0);
  const nlohmann::json j = nlohmann::json::parse(out);
  ASSERT_EQ(j["outcome"], "reflex");
  ASSERT_EQ(j["phases"].size(), 2u) << j["phases"].dump();
  EXPECT_EQ(j["phases"][0]["name"], "approach");
  EXPECT_EQ(j["phases"][0]["control_periods"], 0);
  EXPECT_TRUE(j["phases"][0]["mean_power_w"].is_null());
  EXPECT_EQ(j["phases"][1]["name"], "front_legs_on");
  EXPECT_EQ(j["phases"][1]["control_periods"].get<long>(), j["control_steps"].get<long>());
  EXPECT_NEAR(j["phases"][1]["energy_ws"].get<double>(), j["energy_ws"].get<double>(), 1e-9 * j["energy_ws"].get<double>());
}

TEST(EnergyTrial, NoObstacleIsOnePhaseOfWalking) {
  std::string out;
  ASSERT_EQ(runCommand("trial", {"--control-rate", "27", "--time-limit", "1", "--json"}, out), 0);
  const nlohmann::json j = nlohmann::json::parse(out);
  ASSERT_EQ(j["phases"].size(), 1u);
  EXPECT_EQ(j["phases"][0]["name"], "walking");
  EXPECT_EQ(j["phases"][0]["control_periods"].get<long>(), j["control_steps"].get<long>());
  EXPECT_NEAR(j["phases"][0]["energy_ws"].get<double>(), j["energy_ws"].get<double>(), 1e-9 * j["energy_ws"].get<double>());
}
