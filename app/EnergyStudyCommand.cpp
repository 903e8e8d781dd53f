// amos energy-study: experiment 6 (paper Table 1) on the model in one process, with the
// calibrated parameters and without refitting: experiment 6's obstacle (the carpet-covered
// 11 cm step of data/experiments/energy.json), learned rho1 x omega for omega = 0.1, 1, 10,
// plus walking 1 m without obstacle; repetitions with different sensor-noise seeds. Writes
// energy_study.json, energy_study_cases.csv, energy_study_trials.csv. (`amos run energy` is
// the same experiment as a resumable, parallel grid.)
#include <cmath>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "records/AtomicFile.h"
#include "model/Bounds.h"
#include "app/Cli.h"
#include "experiments/EnergyRuns.h"
#include "experiments/Experiment.h"
#include "records/FileSystem.h"
#include "app/ResolveWeights.h"
#include "common/DataDir.h"
#include "experiments/ResultsStore.h"
#include "experiments/Weights.h"
#include "common/Plural.h"
#include "control/Cpg.h"
#include "model/Description.h"
#include "model/Obstacles.h"
#include "records/Hash.h"
#include "records/JsonFields.h"
#include "records/Stats.h"

namespace amos::app {
namespace {

struct Case {
  std::string name, obstacle;
  double omega;
};

std::string csvNum(double v) {
  if (!std::isfinite(v)) return "";
  std::ostringstream os;
  os << std::setprecision(10) << v;
  return os.str();
}

}  // namespace

int energyStudyCommand(const std::vector<std::string>& args);
const CommandRegistration kEnergyStudyRegistration{
    "energy-study", "experiment 6 in one process: energy over the 11 cm carpet",
    energyStudyCommand};

int energyStudyCommand(const std::vector<std::string>& args) {
  // The defaults are experiment 6's own (data/experiments/energy.json), so this command and
  // `amos run energy` study the same obstacle, rho1 table, noise, rate and repetitions.
  const std::string expPath = experimentFilePath("energy");
  const ExperimentConfig exp = loadExperiment(expPath, false);
  std::string defaultObstacle;
  for (const NamedObstacle& o : exp.obstacles)
    if (o.spec != "none" && defaultObstacle.empty()) defaultObstacle = o.spec;
  if (defaultObstacle.empty()) throw std::runtime_error(expPath + ": obstacles: needs an obstacle other than none");
  po::options_description o("energy-study options");
  o.add_options()
      ("obstacle", po::value<std::string>()->default_value(defaultObstacle), "obstacle spec (the default is experiment 6's, from data/experiments/energy.json; the first version's rigid ramp: ramp:h=0.11,length=0.3,d=0.5)")
      ("rho1", po::value<double>(), "fixed rho1 (default: the learned-weights table at the obstacle's height and the wave gait's c)")
      ("weights", po::value<std::string>(), "learned-weights table (default: energy.json's weights_file, else data/learned_weights.json)")
      ("reps", po::value<int>()->default_value(exp.trials), "repetitions per case (seeds 1..reps)")
      ("noise", po::value<double>()->default_value(exp.noise), "uniform sensor noise (the original's 0.02)")
      ("control-rate", po::value<double>()->default_value(exp.control_rate_hz), "control rate [Hz] (27: the real robot's, as the calibration)")
      ("time-limit", po::value<double>()->default_value(exp.time_limit_s), "simulated seconds per trial")
      ("electrical", po::value<std::string>(), "servo electrical parameters (default: data/servo_electrical.json)")
      ("out", po::value<std::string>()->default_value("results/energy_study"), "output directory (relative to the working directory)")
      ("json", "print the study as one JSON object on the last stdout line");
  po::variables_map vm;
  if (!parseOptions("energy-study", "[options]", o, args, vm,
                    "\nCases: no obstacle; the obstacle with omega = 0.1, 1, 10 (rho1 x omega). Every trial is a\n"
                    "1 m traverse (wave gait, neural controller, BJC on, learning off) with the reflex counted but not\n"
                    "ending the trial (the carpet lets even weak leaning get over, as in the real experiment).\n"
                    "P_t mean +- SD (sample SD over the repetitions) and epsilon = P_t/(m g d) per case.\n"
                    "`amos run energy` runs the same experiment as a resumable grid (docs/experiments.md).\n"))
    return 0;
  const std::string obstacle = vm["obstacle"].as<std::string>();
  const double noise = vm["noise"].as<double>(), rate = vm["control-rate"].as<double>(),
               limit = vm["time-limit"].as<double>();
  const int reps = vm["reps"].as<int>();
  if (vm.count("rho1") && vm.count("weights")) throw UsageError("energy-study: --rho1 and --weights exclude each other");
  if (vm.count("rho1") && !(vm["rho1"].as<double>() >= 0 && vm["rho1"].as<double>() <= 100))
    throw UsageError("energy-study: --rho1 must be in [0, 100]");
  if (reps < 1 || reps > 100) throw UsageError("energy-study: --reps must be in [1, 100]");
  if (!model::kSensorNoise.contains(noise)) throw UsageError("energy-study: --noise must be in " + std::string(model::kSensorNoise.text));
  if (!model::kControlRateHz.contains(rate)) throw UsageError("energy-study: --control-rate must be in " + std::string(model::kControlRateHz.text));
  if (!(limit > 0 && limit <= 1e5)) throw UsageError("energy-study: --time-limit must be in (0, 1e5] s");
  if (obstacle == "none") throw UsageError("energy-study: --obstacle: the no-obstacle case is always run; give the obstacle");
  const model::Description desc = model::loadDescription(model::defaultDescriptionPath());
  double obstacleH = 0;
  try {
    model::makeTerrain(obstacle, desc.trunk.length / 2);
    obstacleH = obstacleHeight(obstacle);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("energy-study: --obstacle: ") + e.what());
  }
  // rho1: fixed, or looked up as `amos run energy` does (at the obstacle's h, wave's c).
  double rho1 = 0;
  std::string rho1Source;
  if (vm.count("rho1")) {
    rho1 = vm["rho1"].as<double>();
    rho1Source = "--rho1";
  } else {
    const ResolvedWeights w = resolveWeights(
        vm.count("weights") ? std::optional<std::string>(vm["weights"].as<std::string>()) : std::nullopt, exp.weights_file,
        [](const std::string& wp) {
          return "energy-study: no learned-weights table at " + wp + ": pass --weights FILE or a fixed --rho1";
        },
        "energy-study: --weights: ");
    const WeightsTable& t = w.table;
    const std::string& wp = w.path;
    const double c = control::gaitByName("wave");
    rho1 = t.lookup(obstacleH, c);
    std::ostringstream os;
    os << wp << " at h = " << obstacleH << " m, c = " << c;
    // The lookup falls back to the nearest cells: say so when the table does not cover this point.
    if (const std::string outside = t.outsideCells(obstacleH, c); !outside.empty()) {
      os << " (" << outside << kUncoveredNote << ")";
      std::cerr << "amos energy-study: warning: " << os.str() << "; give --rho1 or a table that covers it\n";
    }
    rho1Source = os.str();
  }
  const std::string paramPath = vm.count("electrical") ? vm["electrical"].as<std::string>() : energetics::defaultParameterFile();
  const energetics::ElectricalParams ep = energetics::loadElectricalParams(paramPath);
  const std::string outDir = vm["out"].as<std::string>();
  records::makeDirectories(outDir);

  std::vector<Case> cases = {{"no obstacle", "none", 1.0}};
  for (double w : exp.omegas) cases.push_back({"omega " + formatNumber(w), obstacle, w});
  nlohmann::json study = {{"format", "amos-energy-study/1"},
                          {"experiment", "experiments.md sec. 6 (paper Table 1, Fig. 14), on the Simbody model"},
                          {"version", versionString()},
                          {"parameters", {{"file", amos::recordedDataPath(paramPath)}, {"fnv1a64", records::fileHash(paramPath)},
                                          {"quiescent_current_a", ep.quiescent_current_a}}},
                          {"description", {{"file", amos::recordedDataPath(model::defaultDescriptionPath())},
                                           {"fnv1a64", records::fileHash(model::defaultDescriptionPath())}}},
                          {"setup", {{"gait", "wave"}, {"c", control::gaitByName("wave")}, {"rho1", rho1}, {"rho1_source", rho1Source},
                                     {"control_rate_hz", rate}, {"noise", noise}, {"seeds", reps},
                                     {"distance_m", 1.0}, {"time_limit_s", limit}, {"obstacle", obstacle},
                                     {"reflex_ends_trial", false}, {"learning", false}, {"energy_resolution", "step"}}},
                          {"cases", nlohmann::json::array()}};
  std::ostringstream trialsCsv, casesCsv;
  trialsCsv << "case,omega,seed,obstacle,outcome,time_s,distance_m,energy_ws,mean_current_a,mean_power_w,"
               "specific_resistance,sensor_specific_resistance,max_pitch_deg,max_bj_deg,reflex_periods,"
               "energy_TC_ws,energy_CTr_ws,energy_FTi_ws,energy_BJ_ws\n";
  casesCsv << "case,omega,rho1,n,successes,energy_mean_ws,energy_sd_ws,epsilon_mean,epsilon_sd,time_mean_s,"
              "mean_power_w,sensor_epsilon_mean\n";

  // Under --json, stdout is the one JSON document and the human lines go to stderr.
  std::ostream& human = vm.count("json") ? std::cerr : std::cout;
  human << std::fixed << "energy-study: " << obstacle << ", rho1 " << std::setprecision(3) << rho1 << " ("
        << rho1Source << "), " << amos::plural(reps, "repetition") << " per case" << std::endl;
  for (const Case& c : cases) {
    nlohmann::json cj = {{"case", c.name}, {"omega", c.omega}, {"rho1", rho1}, {"obstacle", c.obstacle},
                         {"trials", nlohmann::json::array()}};
    std::vector<double> pt, eps, times, power, seps;
    int successes = 0;
    for (int seed = 1; seed <= reps; ++seed) {
      EnergyRunSetup su = flatReferenceSetup(ep, rate);
      su.sim.obstacle = c.obstacle;
      su.sim.seed = static_cast<std::uint64_t>(seed);
      su.sim.noise = noise;
      su.controller.rho1_initial = rho1;
      su.controller.ico.omega = c.omega;
      su.time_limit_s = limit;
      su.reflex_ends_trial = false;
      su.progress_label = "energy-study " + c.name + " seed " + std::to_string(seed);
      const EnergyRunResult r = runEnergyTrial(su);
      const auto& e = r.energy;
      const bool ok = r.trial.outcome == "success";
      if (ok) {
        ++successes;
        pt.push_back(e.energy_ws);
        eps.push_back(e.specific_resistance);
        times.push_back(r.trial.time_s);
        power.push_back(e.mean_power_w);
        seps.push_back(e.sensor_specific_resistance);
      }
      nlohmann::json tj = {{"seed", seed}, {"outcome", r.trial.outcome}, {"time_s", r.trial.time_s},
                           {"distance_m", r.trial.distance_m}, {"energy_ws", e.energy_ws},
                           {"mean_current_a", e.mean_current_a}, {"mean_power_w", e.mean_power_w},
                           {"specific_resistance", e.specific_resistance},
                           {"sensor_specific_resistance", e.sensor_specific_resistance},
                           {"max_pitch_deg", r.trial.max_pitch_deg}, {"max_bj_deg", r.max_bj_rad * 180 / M_PI},
                           {"reflex_periods", r.reflex_periods},
                           {"energy_by_group_ws", r.summary["energetics"]["energy_by_group_ws"]},
                           {"energy_by_leg_ws", r.summary["energetics"]["energy_by_leg_ws"]},
                           {"copper_loss_ws", e.copper_loss_ws}, {"mech_energy_ws", e.mech_energy_ws},
                           {"quiescent_energy_ws", e.quiescent_energy_ws}, {"cpu_s", r.cpu_s}};
      cj["trials"].push_back(tj);
      trialsCsv << '"' << c.name << "\"," << c.omega << ',' << seed << ",\"" << c.obstacle << "\"," << r.trial.outcome << ','
                << csvNum(r.trial.time_s) << ',' << csvNum(r.trial.distance_m) << ',' << csvNum(e.energy_ws) << ','
                << csvNum(e.mean_current_a) << ',' << csvNum(e.mean_power_w) << ',' << csvNum(e.specific_resistance)
                << ',' << csvNum(e.sensor_specific_resistance) << ',' << csvNum(r.trial.max_pitch_deg) << ','
                << csvNum(r.max_bj_rad * 180 / M_PI) << ',' << r.reflex_periods;
      for (int g = 0; g < energetics::kJointGroups; ++g) trialsCsv << ',' << csvNum(e.energy_by_group_ws[g]);
      trialsCsv << '\n';
      human << std::setprecision(3) << c.name << " seed " << seed << ": " << r.trial.outcome << " in "
                << r.trial.time_s << " s, P_t " << std::setprecision(1) << e.energy_ws << " W s, epsilon "
                << std::setprecision(2) << e.specific_resistance << std::endl;
    }
    // records/Stats.h: SD undefined (null) for fewer than two successful trials.
    const records::Stats P = records::stats(pt), E = records::stats(eps), T = records::stats(times),
                         W = records::stats(power), S = records::stats(seps);
    auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
    cj["n"] = reps;
    cj["successes"] = successes;
    cj["energy_mean_ws"] = num(P.mean);
    cj["energy_sd_ws"] = num(P.sd);
    cj["epsilon_mean"] = num(E.mean);
    cj["epsilon_sd"] = num(E.sd);
    cj["time_mean_s"] = num(T.mean);
    cj["mean_power_w"] = num(W.mean);
    cj["sensor_epsilon_mean"] = num(S.mean);
    cj["statistics_over"] = "successful trials (1 m reached)";
    study["cases"].push_back(cj);
    casesCsv << '"' << c.name << "\"," << c.omega << ',' << rho1 << ',' << reps << ',' << successes << ','
             << csvNum(P.mean) << ',' << csvNum(P.sd) << ',' << csvNum(E.mean) << ',' << csvNum(E.sd) << ','
             << csvNum(T.mean) << ',' << csvNum(W.mean) << ',' << csvNum(S.mean) << '\n';
  }
  records::writeFileAtomic(outDir + "/energy_study.json", study.dump(2) + "\n");
  records::writeFileAtomic(outDir + "/energy_study_cases.csv", casesCsv.str());
  records::writeFileAtomic(outDir + "/energy_study_trials.csv", trialsCsv.str());
  human << "\ncase           P_t [W s] mean +- SD    epsilon mean +- SD   (n ok)\n";
  for (const auto& cj : study["cases"]) {
    auto g = [&](const char* k) { return records::numberOr(cj, k); };
    human << std::left << std::setw(14) << cj["case"].get<std::string>() << std::right << std::setprecision(1)
              << std::setw(9) << g("energy_mean_ws") << " +- " << std::setw(6) << g("energy_sd_ws") << "     "
              << std::setprecision(2) << std::setw(6) << g("epsilon_mean") << " +- " << std::setw(5) << g("epsilon_sd")
              << "   (" << cj["successes"].get<int>() << "/" << cj["n"].get<int>() << ")\n";
  }
  human << "wrote " << outDir << "/energy_study.json, energy_study_cases.csv, energy_study_trials.csv\n";
  if (vm.count("json")) std::cout << study.dump() << "\n";
  return 0;
}

}  // namespace amos::app
