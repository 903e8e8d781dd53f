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

#include "app/Cli.h"
#include "experiments/EnergyRuns.h"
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
  std::ifstream ts(dir + "/timeseries.csv");
  std::string header, row, lastRow;
  std::getline(ts, header);
  while (std::getline(ts, row)) lastRow = row;
  for (const char* c : {",supply_current_a", ",current_adc", ",sensor_current_a", ",power_w", ",energy_ws"})
    EXPECT_NE(header.find(c), std::string::npos) << c;
  EXPECT_NEAR(std::stod(lastRow.substr(lastRow.find_last_of(',') + 1)), j["energy_ws"].get<double>(), 1e-6);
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
