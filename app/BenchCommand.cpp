// amos bench: real-time factor and memory of walking on the model, plus the accuracy
// check that justifies the integration step (the same walk at half the step).
#include <sys/resource.h>

#include <chrono>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/Cli.h"
#include "app/OpenLoopGait.h"
#include "model/Obstacles.h"
#include "model/SimRobot.h"

namespace amos::app {
namespace {

struct Run {
  double wall_s, cpu_s, sim_s, distance_m;
};

Run walk(const model::Description& desc, const model::SimOptions& so, double seconds) {
  model::SimRobot robot(desc, so);
  OpenLoopGaitParams gp;
  gp.neutral = desc.simulation.neutral_command;
  const OpenLoopGait gait(gp);
  const double x0 = robot.trunkPose().x;
  const auto w0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  while (robot.time() < seconds - 1e-9) {
    const SensorFrame s = robot.sense();  // every sensor, as a trial reads them
    robot.command(gait.step(s.time_s));
    robot.advance();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  return {wall, double(std::clock() - c0) / CLOCKS_PER_SEC, robot.time(), robot.trunkPose().x - x0};
}

}  // namespace

int benchCommand(const std::vector<std::string>& args);
const CommandRegistration kRegistration{"bench", "measure the simulation's real-time factor and memory", benchCommand};

int benchCommand(const std::vector<std::string>& args) {
  po::options_description o("bench options");
  o.add_options()
      ("seconds", po::value<double>()->default_value(60.0), "simulated seconds of walking")
      ("obstacle", po::value<std::string>()->default_value("none"), "obstacle SPEC")
      ("accuracy", "also walk with half the step and report the change of walked distance")
      ("json", "print the figures as one JSON object on the last stdout line");
  po::variables_map vm;
  if (!parseOptions("bench", "[options]", o, args, vm)) return 0;
  const double seconds = vm["seconds"].as<double>();
  if (!(seconds > 0 && seconds <= 3600)) throw UsageError("bench: --seconds must be in (0, 3600]");

  const model::Description desc = model::loadDescription(model::defaultDescriptionPath());
  model::SimOptions so;
  so.obstacle = vm["obstacle"].as<std::string>();
  try {  // a bad spec is a usage error, as in amos trial
    model::makeTerrain(so.obstacle, desc.trunk.length / 2);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("bench: --obstacle: ") + e.what());
  }
  const Run r = walk(desc, so, seconds);
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  const double rss = ru.ru_maxrss / 1024.0;
  model::SimRobot probe(desc, so);

  nlohmann::json j = {{"simulated_s", r.sim_s},
                      {"wall_s", r.wall_s},
                      {"cpu_s", r.cpu_s},
                      {"real_time_factor", r.sim_s / r.wall_s},
                      {"cpu_real_time_factor", r.sim_s / r.cpu_s},
                      {"peak_rss_mb", rss},
                      {"integrator", "semi-implicit Euler, fixed step"},
                      {"step_s", probe.stepSize()},
                      {"substeps_per_control_period", probe.substeps()},
                      {"distance_m", r.distance_m},
                      {"threads", 1}};
  std::cout << std::fixed << std::setprecision(3) << "walked " << r.sim_s << " s simulated in " << r.wall_s
            << " s wall: real-time factor " << r.sim_s / r.wall_s << " (one core), peak RSS " << rss << " MB\n"
            << "integrator: semi-implicit Euler, h = " << probe.stepSize() * 1e3 << " ms (" << probe.substeps()
            << " per control period); walked " << r.distance_m << " m\n";
  if (vm.count("accuracy")) {
    model::SimOptions half = so;
    half.max_step_s = probe.stepSize() / 2;
    const Run h = walk(desc, half, seconds);
    const double change = 100.0 * std::abs(h.distance_m - r.distance_m) / std::max(1e-9, std::abs(h.distance_m));
    j["distance_half_step_m"] = h.distance_m;
    j["distance_change_pct"] = change;
    std::cout << "accuracy: half step walks " << h.distance_m << " m, a change of " << change << " %\n";
  }
  if (vm.count("json")) std::cout << j.dump() << "\n";
  return 0;
}

}  // namespace amos::app
