// amos trial: one trial on the Simbody model, summary as JSON, time series as CSV.
#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <memory>
#include <sstream>

#include "records/RelativePaths.h"
#include "records/AtomicFile.h"
#include "model/Bounds.h"
#include "app/Cli.h"
#include "records/FileSystem.h"
#include "experiments/OwnerLock.h"
#include "app/ControllerOptions.h"
#include "experiments/Weights.h"
#include "model/Obstacles.h"
#include "sim/EnergyObserver.h"
#include "sim/PhaseObserver.h"
#include "sim/NeuralController.h"
#include "sim/OpenLoopGait.h"
#include "sim/Trial.h"
#include "sim/TrialProgress.h"
#include "world/Gaits.h"
#include "world/Obstacles.h"

namespace amos::app {

using sim::EnergyObserver;
using sim::PhaseObserver;
using sim::EnergyResolution;
using sim::NeuralController;
using sim::OpenLoopController;
using sim::OpenLoopGaitParams;
using sim::TrialController;
using sim::TrialProgress;
using sim::TrialResult;
using sim::TrialSpec;
using sim::energyHelp;
using sim::energyResolutionFromName;
using sim::printEnergyLine;
using sim::runTrial;
using sim::trialResultJson;
int trialCommand(const std::vector<std::string>& args);
const CommandRegistration kRegistration{"trial", "run one trial of AMOS II on the Simbody model", trialCommand};

namespace {

// "rho1 0.114 (x omega 1) from FILE at h = 0.08 m, c = 0.03": the weight used and where it came from.
std::string rho1Line(const control::ControllerConfig& c, const std::string& source) {
  std::ostringstream s;
  s << std::defaultfloat << std::setprecision(6) << "rho1 " << c.rho1_initial;
  if (c.ico.omega != 1.0) s << " x omega " << c.ico.omega;
  if (source.rfind("--", 0) == 0) s << " (given with " << source << ")";
  else if (source.rfind("0 (", 0) == 0) s << " (" << source.substr(3);  // "0 (no learned-weights table at P)"
  else s << " from " << source;
  return s.str();
}

}  // namespace

int trialCommand(const std::vector<std::string>& args) {
  po::options_description o("trial options");
  o.add_options()
      ("controller", po::value<std::string>()->default_value("neural"), "neural (the study's controller) or open-loop (sinusoidal tripod)")
      ("gait", po::value<std::string>(), ("one of " + world::gaitNames(", ") + " (default wave)").c_str())
      ("c", po::value<double>(), "CPG parameter c in (0, 0.19], instead of --gait")
      ("obstacle", po::value<std::string>()->default_value("none"), "obstacle SPEC, see below")
      ("bjc", po::value<std::string>()->default_value("ico"), "ico: backbone joint control with the ICO weight rho1; off: BJ held at its normal angle")
      ("rho1", po::value<double>(), "ICO weight rho1 (default: the learned-weights file when one exists, else 0)")
      ("rho1-file", po::value<std::string>(), "rho1 from a JSON file written by amos learn")
      ("weights", po::value<std::string>(), "learned-weights table (amos run weights) for the default rho1: looked up at the obstacle's h and the gait's c (default: data/learned_weights.json when it exists)")
      ("omega", po::value<double>()->default_value(1.0), "factor on rho1 (Fig. 12B: 5; energy study: 0.1, 1, 10)")
      ("harness", po::value<std::string>()->default_value("fresh"), "fresh: a new controller's start, as the real robot's (and the calibration's flat walk); original: as a trial of the original simulation's harness, the heatmap's (start-up gates open, the CPG anywhere in its cycle, the reflex = both US sides latched)")
      ("learning", "keep ICO learning on during the trial (off by default: trials use a fixed rho1)")
      ("mu", po::value<double>()->default_value(0.01), "ICO learning rate (with --learning)")
      ("control-rate", po::value<double>(), "control rate [Hz] (neural default 10, as the original simulation; open-loop default 27)")
      ("time-limit", po::value<double>()->default_value(60.0), "simulated seconds before the trial ends")
      ("distance", po::value<double>()->default_value(0.0), "success when the trunk has advanced this far [m] (0: no goal)")
      ("seed", po::value<unsigned long long>()->default_value(1), "seed of the sensor noise")
      ("noise", po::value<double>(), "uniform sensor noise amplitude (default: the description's)")
      ("max-step", po::value<double>(), "largest integration step [s] (default: the description's)")
      ("description", po::value<std::string>(), "robot description JSON (default: data/amos2.json)")
      ("electrical", po::value<std::string>(), "servo electrical parameters JSON (default: data/servo_electrical.json)")
      ("energy-resolution", po::value<std::string>()->default_value("step"), "step: servo bus integrated at every physics step; period: on the control period's mean duty and speed (underestimates chattering servos)")
      ("energy-integrator", po::value<std::string>()->default_value("exact"), "exact: closed-form RL circuit (default); cvode: SUNDIALS CVODE, the reference")
      ("out", po::value<std::string>(), "directory for summary.json and timeseries.csv")
      ("json", "print the summary as one JSON document on stdout (the human lines go to stderr)");
  po::variables_map vm;
  if (!parseOptions("trial", "[options]", o, args, vm, "\n" + world::obstacleHelp() + "\n" + energyHelp())) return 0;

  const std::string controllerName = vm["controller"].as<std::string>();
  if (controllerName != "open-loop" && controllerName != "neural")
    throw UsageError("trial: --controller must be neural or open-loop, got '" + controllerName + "'");
  const bool neural = controllerName == "neural";
  if (!neural)
    for (const char* k : {"gait", "c", "rho1", "rho1-file", "learning", "weights"})
      if (vm.count(k)) throw UsageError(std::string("trial: --") + k + " needs --controller neural");
  control::ControllerConfig ccfg = neural ? controllerConfigFromOptions(vm, "trial") : control::ControllerConfig{};
  std::string rho1Source = vm.count("rho1") ? "--rho1" : vm.count("rho1-file") ? "--rho1-file" : "";
  const bool tableRho1 = neural && rho1Source.empty() && ccfg.bjc_enabled;  // default: the learned-weights table
  if (!tableRho1 && vm.count("weights"))
    throw UsageError("trial: --weights is only used with --bjc ico and neither --rho1 nor --rho1-file");

  TrialSpec spec;
  spec.time_limit_s = vm["time-limit"].as<double>();
  spec.distance_m = vm["distance"].as<double>();
  if (!(spec.time_limit_s > 0) || spec.time_limit_s > 1e6) throw UsageError("trial: --time-limit must be in (0, 1e6] s");
  if (!(spec.distance_m >= 0) || spec.distance_m > 100) throw UsageError("trial: --distance must be in [0, 100] m");

  model::SimOptions so;
  so.control_period_s = neural ? ccfg.control_period_s : (vm.count("control-rate") ? 1.0 / vm["control-rate"].as<double>() : 0.0);
  if (!neural && vm.count("control-rate") && !(vm["control-rate"].as<double>() >= 1 && vm["control-rate"].as<double>() <= 1000))
    throw UsageError("trial: --control-rate must be in " + std::string(model::kControlRateHz.text));
  so.obstacle = vm["obstacle"].as<std::string>();
  so.seed = vm["seed"].as<unsigned long long>();
  if (vm.count("noise")) {
    so.noise = vm["noise"].as<double>();
    if (!model::kSensorNoise.contains(so.noise)) throw UsageError("trial: --noise must be in " + std::string(model::kSensorNoise.text));
  }
  if (vm.count("max-step")) {
    so.max_step_s = vm["max-step"].as<double>();
    if (!model::kMaxStepS.contains(so.max_step_s)) throw UsageError("trial: --max-step must be in " + std::string(model::kMaxStepS.text));
  }
  const std::string descPath = vm.count("description") ? vm["description"].as<std::string>() : model::defaultDescriptionPath();
  const model::Description desc = model::loadDescription(descPath);
  try {
    model::makeTerrain(so.obstacle, desc.trunk.length / 2);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("trial: --obstacle: ") + e.what());
  }
  if (tableRho1) {  // after the obstacle's check: the lookup needs its height
    if (vm.count("weights")) {  // a table that does not load is the option's fault: name it
      try {
        loadWeights(vm["weights"].as<std::string>());
      } catch (const std::runtime_error& e) {
        throw UsageError(std::string("trial: --weights: ") + e.what());
      }
    }
    std::string uncovered;
    rho1Source = applyDefaultRho1(ccfg, vm.count("weights") ? vm["weights"].as<std::string>() : "", so.obstacle, &uncovered);
    if (!uncovered.empty())
      std::cerr << "amos trial: warning: rho1 from " << rho1Source << "; give --rho1 or a table that covers it\n";
  }
  std::string outDir;
  if (vm.count("out")) {
    outDir = vm["out"].as<std::string>();
    records::makeDirectories(outDir);
    spec.timeseries_path = outDir + "/timeseries.csv";
  }

  EnergyResolution resolution;
  try {
    resolution = energyResolutionFromName(vm["energy-resolution"].as<std::string>());
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("trial: --energy-resolution: ") + e.what());
  }
  energetics::IntegratorOptions io;
  try {
    io.integrator = energetics::busIntegratorFromName(vm["energy-integrator"].as<std::string>());
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("trial: --energy-integrator: ") + e.what());
  }
  const energetics::ElectricalParams ep = energetics::loadElectricalParams(
      vm.count("electrical") ? vm["electrical"].as<std::string>() : energetics::defaultParameterFile());

  // One trial per output directory: a second one would share timeseries.csv.part.
  std::unique_ptr<OwnerLock> lock;
  if (!outDir.empty()) lock = std::make_unique<OwnerLock>(outDir + "/.lock", "--out " + outDir);

  model::SimRobot robot(desc, so);
  EnergyObserver energy(ep, io, resolution);  // after the robot: detaches before it goes
  energy.attach(robot);
  spec.observers.push_back(&energy);
  PhaseObserver phases(robot, energy);  // after the energy: it splits that period's totals
  spec.observers.push_back(&phases);
  TrialProgress progress("trial", spec.time_limit_s);  // lines on stderr when it runs long
  spec.observers.push_back(&progress);
  OpenLoopGaitParams gp;
  gp.neutral = desc.simulation.neutral_command;
  std::unique_ptr<TrialController> controller;
  if (neural) {
    control::drawStartPhase(ccfg, so.seed);
    controller = std::make_unique<NeuralController>(ccfg);
  } else {
    controller = std::make_unique<OpenLoopController>(gp);
  }
  const TrialResult r = runTrial(robot, *controller, spec);
  progress.close();

  nlohmann::json j = trialResultJson(r);
  j.update({{"controller", controllerName},
            {"c", neural ? nlohmann::json(ccfg.c) : nlohmann::json(nullptr)},
            {"bjc", neural ? nlohmann::json(ccfg.bjc_enabled ? "ico" : "off") : nlohmann::json(nullptr)},
            {"harness", neural ? nlohmann::json(control::harnessName(ccfg.harness)) : nlohmann::json(nullptr)},
            {"start_phase_steps", neural ? nlohmann::json(ccfg.start_phase_steps) : nlohmann::json(nullptr)},
            {"rho1", neural ? nlohmann::json(ccfg.rho1_initial) : nlohmann::json(nullptr)},
            {"rho1_source", neural ? nlohmann::json(rho1Source) : nlohmann::json(nullptr)},
            {"omega", neural ? nlohmann::json(ccfg.ico.omega) : nlohmann::json(nullptr)},
            {"obstacle", so.obstacle},
            {"seed", so.seed},
            {"mass_kg", desc.totalMass()},
            {"step_s", robot.stepSize()},
            {"control_period_s", robot.controlPeriod()},
            {"description", descPath},
            {"version", versionString()}});
  energy.summarize(robot, r, j);
  phases.summarize(j);
  if (!outDir.empty()) {  // the file names no directory of this machine (stdout's --json keeps them as given)
    nlohmann::json file = j;
    records::relativizePaths(file, outDir);
    records::writeFileAtomic(outDir + "/summary.json", file.dump(2) + "\n");
  }
  // Under --json, stdout is the one JSON document and the human lines go to stderr.
  std::ostream& human = vm.count("json") ? std::cerr : std::cout;
  human << std::fixed << std::setprecision(3) << "outcome " << r.outcome << " after " << r.time_s
        << " s simulated: advanced " << r.distance_m << " m, lateral " << r.lateral_m << " m (" << r.reason << ")"
        << (r.at_obstacle == "none" ? "" : "; at the obstacle: " + r.at_obstacle) << "\n";
  if (neural && ccfg.bjc_enabled)
    human << rho1Line(ccfg, vm.count("rho1-file") ? "--rho1-file " + vm["rho1-file"].as<std::string>() : rho1Source)
          << (vm.count("learning") ? ", at the start (learning on)" : "") << "\n";
  printEnergyLine(human, j);
  if (!outDir.empty()) human << "wrote " << outDir << "/summary.json and timeseries.csv\n";
  if (vm.count("json")) std::cout << j.dump() << "\n";
  return r.outcome == "diverged" ? 1 : 0;
}

}  // namespace amos::app
