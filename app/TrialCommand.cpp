// amos trial: one trial on the Simbody model, summary as JSON, time series as CSV.
#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/AtomicFile.h"
#include "app/Cli.h"
#include "app/OpenLoopGait.h"
#include "app/Trial.h"
#include "model/Obstacles.h"

namespace amos::app {
namespace {

class OpenLoopController : public TrialController {
 public:
  explicit OpenLoopController(const OpenLoopGaitParams& p) : gait_(p) {}
  MotorFrame step(const SensorFrame& s) override { return gait_.step(s.time_s); }

 private:
  OpenLoopGait gait_;
};

void makeDir(const std::string& dir) {
  std::string path;
  std::stringstream ss(dir);
  std::string part;
  if (!dir.empty() && dir[0] == '/') path = "/";
  while (std::getline(ss, part, '/')) {
    if (part.empty()) continue;
    path += part + "/";
    if (::mkdir(path.c_str(), 0755) != 0 && errno != EEXIST)
      throw std::runtime_error(dir + ": cannot create directory: " + std::strerror(errno));
  }
}

}  // namespace

int trialCommand(const std::vector<std::string>& args) {
  po::options_description o("trial options");
  o.add_options()
      ("controller", po::value<std::string>()->default_value("open-loop"), "open-loop (sinusoidal tripod); neural lands with the controller issue")
      ("gait", po::value<std::string>(), "wave|tetrapod|caterpillar|intermixed|slow-tripod|fast-tripod (neural controller)")
      ("c", po::value<double>(), "CPG parameter c in (0, 0.19] (neural controller)")
      ("obstacle", po::value<std::string>()->default_value("none"), "obstacle SPEC, see below")
      ("bjc", po::value<std::string>(), "ico|off: backbone joint control (neural controller)")
      ("rho1", po::value<double>(), "fixed ICO weight rho1 (neural controller)")
      ("omega", po::value<double>(), "factor on rho1 (neural controller)")
      ("time-limit", po::value<double>()->default_value(60.0), "simulated seconds before the trial ends")
      ("distance", po::value<double>()->default_value(0.0), "success when the trunk has advanced this far [m] (0: no goal)")
      ("seed", po::value<unsigned long long>()->default_value(1), "seed of the sensor noise")
      ("noise", po::value<double>(), "uniform sensor noise amplitude (default: the description's)")
      ("max-step", po::value<double>(), "largest integration step [s] (default: the description's)")
      ("description", po::value<std::string>(), "robot description JSON (default: data/amos2.json)")
      ("out", po::value<std::string>(), "directory for summary.json and timeseries.csv")
      ("json", "print the summary as one JSON object on the last stdout line");
  po::variables_map vm;
  if (!parseOptions("trial", "[options]", o, args, vm, "\n" + model::obstacleHelp())) return 0;

  const std::string controllerName = vm["controller"].as<std::string>();
  if (controllerName != "open-loop" && controllerName != "neural")
    throw UsageError("trial: --controller must be neural or open-loop, got '" + controllerName + "'");
  if (controllerName == "neural")
    throw UsageError("trial: --controller neural is not available yet (the neural controller lands with its issue); use open-loop");
  for (const char* k : {"gait", "c", "bjc", "rho1", "omega"})
    if (vm.count(k)) throw UsageError(std::string("trial: --") + k + " needs --controller neural (not available yet)");

  TrialSpec spec;
  spec.time_limit_s = vm["time-limit"].as<double>();
  spec.distance_m = vm["distance"].as<double>();
  if (!(spec.time_limit_s > 0) || spec.time_limit_s > 1e6) throw UsageError("trial: --time-limit must be in (0, 1e6] s");
  if (!(spec.distance_m >= 0) || spec.distance_m > 100) throw UsageError("trial: --distance must be in [0, 100] m");

  model::SimOptions so;
  so.obstacle = vm["obstacle"].as<std::string>();
  so.seed = vm["seed"].as<unsigned long long>();
  if (vm.count("noise")) {
    so.noise = vm["noise"].as<double>();
    if (!(so.noise >= 0 && so.noise <= 0.5)) throw UsageError("trial: --noise must be in [0, 0.5]");
  }
  if (vm.count("max-step")) {
    so.max_step_s = vm["max-step"].as<double>();
    if (!(so.max_step_s >= 1e-5 && so.max_step_s <= 0.01)) throw UsageError("trial: --max-step must be in [1e-5, 0.01] s");
  }
  const std::string descPath = vm.count("description") ? vm["description"].as<std::string>() : model::defaultDescriptionPath();
  const model::Description desc = model::loadDescription(descPath);
  try {
    model::makeTerrain(so.obstacle, desc.trunk.length / 2);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("trial: --obstacle: ") + e.what());
  }
  std::string outDir;
  if (vm.count("out")) {
    outDir = vm["out"].as<std::string>();
    makeDir(outDir);
    spec.timeseries_path = outDir + "/timeseries.csv";
  }

  model::SimRobot robot(desc, so);
  OpenLoopGaitParams gp;
  gp.neutral = desc.simulation.neutral_command;
  OpenLoopController controller(gp);
  const TrialResult r = runTrial(robot, controller, spec);

  nlohmann::json j = {{"outcome", r.outcome},
                      {"reason", r.reason},
                      {"time_s", r.time_s},
                      {"distance_m", r.distance_m},
                      {"lateral_m", r.lateral_m},
                      {"speed_m_s", r.time_s > 0 ? r.distance_m / r.time_s : 0.0},
                      {"max_pitch_deg", r.max_pitch_deg},
                      {"max_roll_deg", r.max_roll_deg},
                      {"control_steps", r.steps},
                      {"controller", controllerName},
                      {"obstacle", so.obstacle},
                      {"seed", so.seed},
                      {"mass_kg", desc.totalMass()},
                      {"step_s", robot.stepSize()},
                      {"control_period_s", robot.controlPeriod()},
                      {"description", descPath},
                      {"version", versionString()}};
  if (!outDir.empty()) writeFileAtomic(outDir + "/summary.json", j.dump(2) + "\n");
  std::cout << std::fixed << std::setprecision(3) << "outcome " << r.outcome << " after " << r.time_s
            << " s: advanced " << r.distance_m << " m, lateral " << r.lateral_m << " m (" << r.reason << ")\n";
  if (!outDir.empty()) std::cout << "wrote " << outDir << "/summary.json and timeseries.csv\n";
  if (vm.count("json")) std::cout << j.dump() << "\n";
  return r.outcome == "diverged" ? 1 : 0;
}

}  // namespace amos::app
