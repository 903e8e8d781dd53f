// amos learn: a convergence trial (experiment 1), learning curve and final rho1.
#include <iomanip>
#include <sstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "records/RelativePaths.h"
#include "records/AtomicFile.h"
#include "model/Bounds.h"
#include "app/Cli.h"
#include "app/ControllerOptions.h"
#include "records/FileSystem.h"
#include "sim/Heartbeat.h"
#include "sim/Learning.h"
#include "experiments/OwnerLock.h"
#include "control/StateIO.h"
#include "model/Obstacles.h"
#include "world/Gaits.h"
#include "world/Obstacles.h"
#include "common/Plural.h"

namespace amos::app {

using sim::Heartbeat;
using sim::LearnResult;
using sim::LearnSpec;
using sim::runLearning;

int learnCommand(const std::vector<std::string>& args);
const CommandRegistration kRegistration{"learn", "learn rho1 in a convergence trial (experiment 1)", learnCommand};

int learnCommand(const std::vector<std::string>& args) {
  po::options_description o("learn options");
  o.add_options()
      ("obstacle", po::value<std::string>(), "obstacle SPEC (amos trial --help); default step:h=0.08,d=0.75, with --autonomous arena:h=0.08,d=0.75")
      ("gait", po::value<std::string>(), ("one of " + world::gaitNames(", ") + " (default wave)").c_str())
      ("c", po::value<double>(), "CPG parameter c in (0, 0.19], instead of --gait")
      ("mu", po::value<double>()->default_value(0.01), "ICO learning rate (paper: 0.01 experiments 1-2, 0.1 experiment 3)")
      ("rho1", po::value<double>(), "initial rho1 (default 0)")
      ("autonomous", "no resets: the reflex drives an avoidance turn instead")
      ("harness", po::value<std::string>()->default_value("original"), "original: as the original simulation's learning runs (one controller on, start-up gates open; a reset clears the learning signals, the reflex = both US sides latched); fresh: amos before issue 29 (a reset puts back only the mechanics)")
      ("max-time", po::value<double>()->default_value(7200.0), "simulated time budget [s]")
      ("episode-limit", po::value<double>()->default_value(300.0), "an approach without reflex or success ends after this long [s]")
      ("distance", po::value<double>()->default_value(1.0), "advance that counts as having got over [m]")
      ("convergence-time", po::value<double>()->default_value(900.0), "rho1 unchanged this long counts as converged [s]")
      ("control-rate", po::value<double>(), "control rate [Hz] (default 10, as the original simulation)")
      ("seed", po::value<unsigned long long>()->default_value(1), "seed of the sensor noise")
      ("noise", po::value<double>()->default_value(0.02), "uniform sensor noise amplitude (the original's 0.02)")
      ("out", po::value<std::string>(), "directory for summary.json, learning.csv and rho1.json")
      ("json", "print the summary as one JSON document on stdout (the human lines go to stderr)");
  po::variables_map vm;
  if (!parseOptions("learn", "[options]", o, args, vm, "\n" + world::obstacleHelp())) return 0;

  LearnSpec spec;
  spec.cfg = controllerConfigFromOptions(vm, "learn");
  spec.cfg.ico.learning = true;
  spec.cfg.convergence_time_s = vm["convergence-time"].as<double>();
  if (!(spec.cfg.convergence_time_s > 0 && spec.cfg.convergence_time_s <= 1e5))
    throw UsageError("learn: --convergence-time must be in (0, 1e5] s");
  spec.max_time_s = vm["max-time"].as<double>();
  spec.episode_limit_s = vm["episode-limit"].as<double>();
  spec.success_distance_m = vm["distance"].as<double>();
  if (!(spec.max_time_s > 0 && spec.max_time_s <= 1e6)) throw UsageError("learn: --max-time must be in (0, 1e6] s");
  if (!(spec.episode_limit_s > 0)) throw UsageError("learn: --episode-limit must be > 0");
  if (!(spec.success_distance_m > 0 && spec.success_distance_m <= 100)) throw UsageError("learn: --distance must be in (0, 100] m");
  spec.autonomous = vm.count("autonomous") > 0;
  spec.sim.obstacle = vm.count("obstacle") ? vm["obstacle"].as<std::string>()
                                            : spec.autonomous ? "arena:h=0.08,d=0.75" : "step:h=0.08,d=0.75";
  spec.sim.seed = vm["seed"].as<unsigned long long>();
  spec.sim.noise = vm["noise"].as<double>();
  if (!model::kSensorNoise.contains(spec.sim.noise)) throw UsageError("learn: --noise must be in " + std::string(model::kSensorNoise.text));
  spec.sim.control_period_s = spec.cfg.control_period_s;
  const model::Description desc = model::loadDescription(model::defaultDescriptionPath());
  try {
    model::makeTerrain(spec.sim.obstacle, desc.trunk.length / 2);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("learn: --obstacle: ") + e.what());
  }
  std::string outDir;
  if (vm.count("out")) {
    outDir = vm["out"].as<std::string>();
    records::makeDirectories(outDir);
    spec.curve_path = outDir + "/learning.csv";
  }
  // One learning run per output directory: a second one would share learning.csv.part.
  std::unique_ptr<OwnerLock> lock;
  if (!outDir.empty()) lock = std::make_unique<OwnerLock>(outDir + "/.lock", "--out " + outDir);

  // Progress on stderr (docs/experiments.md): simulated time against the budget, the
  // approaches so far, rho1 and how long it has stayed unchanged.
  Heartbeat beat(std::cerr);
  const double convergence = spec.cfg.convergence_time_s;
  auto progress = [&](const LearnResult& so, double lastChange) {
    if (!beat.due()) return;
    std::ostringstream line;
    line << std::fixed << std::setprecision(1) << "learn: " << so.time_s << " s simulated of " << spec.max_time_s
         << " (" << 100.0 * so.time_s / spec.max_time_s << " %), "
         << amos::plural(so.trials, spec.autonomous ? "episode" : "approach", spec.autonomous ? "" : "approaches") << ", "
         << amos::plural(so.reflexes, "reflex", "reflexes") << ", rho1 "
         << std::setprecision(4) << so.rho1 << std::setprecision(1) << " unchanged for " << so.time_s - lastChange
         << " of " << convergence << " s simulated, " << beat.timing(so.time_s, spec.max_time_s) << " to the budget";
    beat.show(line.str());
  };
  const LearnResult r = runLearning(desc, spec, progress);
  beat.close();
  nlohmann::json j = {{"converged", r.converged},
                      {"rho1", r.rho1},
                      {"rho1_right", r.rho1_right},
                      {"rho1_left", r.rho1_left},
                      {"convergence_time_s", r.converged ? nlohmann::json(r.convergence_time_s) : nlohmann::json(nullptr)},
                      {"rho1_last_change_s", r.converged ? nlohmann::json(r.rho1_last_change_s) : nlohmann::json(nullptr)},
                      {"time_s", r.time_s},
                      {"trials", r.trials},
                      {"reflexes", r.reflexes},
                      {"successes", r.successes},
                      {"climbs", r.climbs},
                      {"turns", r.turns},
                      {"highest_level_m", r.highest_level_m},
                      {"falls", r.falls},
                      {"lane_exits", r.lane_exits},
                      {"timeouts", r.timeouts},
                      {"reason", r.reason},
                      {"obstacle", spec.sim.obstacle},
                      {"c", spec.cfg.c},
                      {"mu", spec.cfg.ico.mu},
                      {"harness", control::harnessName(spec.cfg.harness)},
                      {"autonomous", spec.autonomous},
                      {"seed", spec.sim.seed},
                      {"control_period_s", spec.cfg.control_period_s},
                      {"version", versionString()}};
  if (!outDir.empty()) {
    nlohmann::json file = j;  // the file names no directory of this machine
    records::relativizePaths(file, outDir);
    records::writeFileAtomic(outDir + "/summary.json", file.dump(2) + "\n");
    control::saveRho1(outDir + "/rho1.json", {r.rho1_right, r.rho1_left});
  }
  // Under --json, stdout is the one JSON document and the human line goes to stderr.
  std::ostream& human = vm.count("json") ? std::cerr : std::cout;
  human << std::fixed << std::setprecision(4) << (r.converged ? "converged" : "not converged") << ": rho1 = " << r.rho1
        << " after ";
  if (spec.autonomous)
    human << amos::plural(r.reflexes, "reflex", "reflexes") << ", " << amos::plural(r.turns, "avoidance turn") << " and "
          << amos::plural(r.climbs, "climb") << " in ";
  else
    human << amos::plural(r.trials, "approach", "approaches") << " (" << amos::plural(r.reflexes, "reflex", "reflexes")
          << ", " << amos::plural(r.successes, "success", "successes") << ") in ";
  human << std::setprecision(1) << r.time_s << " s simulated, " << beat.wallSeconds() << " s wall (" << r.reason
        << ")\n";
  if (vm.count("json")) std::cout << j.dump() << "\n";
  return 0;
}

}  // namespace amos::app
