// amos bench: the real-time factor of the trial users run (closed loop, energy on), where
// its time goes per physics step, the open-loop mechanics and a learning run as
// secondary figures, and with --accuracy the gates that justify the integration step.
#include <sys/resource.h>

#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/Yardstick.h"
#include "experiments/AccuracyGates.h"
#include "model/Bounds.h"
#include "sim/Bench.h"
#include "app/Cli.h"
#include "model/Obstacles.h"
#include "model/SimRobot.h"
#include "common/Plural.h"

namespace amos::app {

using sim::BenchFigures;
using sim::BenchTrialSpec;
using sim::benchLearning;
using sim::benchOpenLoop;
using sim::benchTrial;
namespace {

double peakRssMb() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss / 1024.0;
}

void printFigures(std::ostream& out, const char* what, const BenchFigures& f) {
  out << std::fixed << std::setprecision(1) << what << ": " << f.simulated_s << " s simulated in "
            << f.cpu_s << " s CPU, " << f.wall_s << " s wall: " << f.simulated_s / f.cpu_s
            << "x real time per core (CPU), " << f.simulated_s / f.wall_s << "x (wall)\n";
}

}  // namespace

int benchCommand(const std::vector<std::string>& args);
const CommandRegistration kRegistration{"bench", "time the simulation: real-time factor, breakdown, accuracy",
                                        benchCommand};

int benchCommand(const std::vector<std::string>& args) {
  po::options_description o("bench options");
  o.add_options()
      ("seconds", po::value<double>()->default_value(60.0), "simulated seconds of the closed-loop trial and the open-loop walk")
      ("obstacle", po::value<std::string>()->default_value("step:h=0.08,d=0.75"), "obstacle SPEC of the closed-loop trial")
      ("rho1", po::value<double>()->default_value(0.5), "BJC weight rho1 of the closed-loop trial")
      ("max-step", po::value<double>(), "largest physics step [s] (default: the description's)")
      ("description", po::value<std::string>(), "robot description JSON (default: data/amos2.json)")
      ("learning-seconds", po::value<double>()->default_value(600.0), "simulated seconds of the learning run (0: none)")
      ("accuracy", "run the accuracy gates: the study's findings at h and h/2 (exit 1 if one fails)")
      ("trials", po::value<int>()->default_value(20), "--accuracy: Fig. 12 trials per cell and step")
      ("seeds", po::value<int>()->default_value(5), "--accuracy: learning runs per cell and step")
      ("reps", po::value<int>()->default_value(10), "--accuracy: experiment 6 repetitions per omega and step")
      ("no-learning", "--accuracy: leave out the learning gates (their runs are most of the cost)")
      ("jobs", po::value<int>()->default_value(1), "--accuracy: threads")
      ("yardstick", po::value<std::string>(), "another simulator's run of the same simulated time (a command, split on blanks), "
                                              "timed in turn with the closed-loop trial: the CPU-time ratio of the two")
      ("pairs", po::value<int>()->default_value(3), "--yardstick: alternating pairs (the median ratio is reported)")
      ("json", "print the figures as one JSON document on stdout (the human lines go to stderr)");
  po::variables_map vm;
  if (!parseOptions("bench", "[options]", o, args, vm)) return 0;
  const double seconds = vm["seconds"].as<double>();
  if (!(seconds > 0 && seconds <= 3600)) throw UsageError("bench: --seconds must be in (0, 3600]");
  const double learnSeconds = vm["learning-seconds"].as<double>();
  if (!(learnSeconds >= 0 && learnSeconds <= 36000)) throw UsageError("bench: --learning-seconds must be in [0, 36000]");
  const double rho1 = vm["rho1"].as<double>();
  if (!(rho1 >= 0 && rho1 <= 10)) throw UsageError("bench: --rho1 must be in [0, 10]");
  const int seeds = vm["seeds"].as<int>(), jobs = vm["jobs"].as<int>();
  const int trials = vm["trials"].as<int>(), reps = vm["reps"].as<int>();
  if (seeds < 2 || seeds > 100) throw UsageError("bench: --seeds must be in [2, 100]");
  if (trials < 2 || trials > 1000) throw UsageError("bench: --trials must be in [2, 1000]");
  for (const char* o : {"trials", "seeds", "reps", "no-learning", "jobs"})
    if (vm.count(o) && !vm[o].defaulted() && !vm.count("accuracy"))
      throw UsageError(std::string("bench: --") + o + " goes with --accuracy");
  if (reps < 2 || reps > 100) throw UsageError("bench: --reps must be in [2, 100]");
  if (jobs < 1 || jobs > 256) throw UsageError("bench: --jobs must be in [1, 256]");
  const int pairs = vm["pairs"].as<int>();
  if (pairs < 1 || pairs > 50) throw UsageError("bench: --pairs must be in [1, 50]");
  if (vm.count("pairs") && !vm["pairs"].defaulted() && !vm.count("yardstick"))
    throw UsageError("bench: --pairs goes with --yardstick");
  double maxStep = 0;
  if (vm.count("max-step")) {
    maxStep = vm["max-step"].as<double>();
    if (!model::kMaxStepS.contains(maxStep)) throw UsageError("bench: --max-step must be in " + std::string(model::kMaxStepS.text));
  }

  const std::string descPath =
      vm.count("description") ? vm["description"].as<std::string>() : model::defaultDescriptionPath();
  const model::Description desc = model::loadDescription(descPath);
  BenchTrialSpec spec;
  spec.seconds = seconds;
  spec.obstacle = vm["obstacle"].as<std::string>();
  spec.rho1 = rho1;
  spec.max_step_s = maxStep;
  try {  // a bad spec is a usage error, as in amos trial
    model::makeTerrain(spec.obstacle, desc.trunk.length / 2);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("bench: --obstacle: ") + e.what());
  }

  const BenchFigures trial = benchTrial(desc, spec);
  const double rss = peakRssMb();  // of the closed-loop trial: one job's memory
  nlohmann::json j = trial.toJson();
  j["peak_rss_mb"] = rss;
  j["trial"] = {{"controller", "neural"}, {"gait", "wave"}, {"bjc", "ico"}, {"rho1", rho1},
                {"obstacle", spec.obstacle}, {"noise", spec.noise}, {"energy", "exact, every physics step"},
                {"control_rate_hz", spec.control_rate_hz}};
  j["integrator"] = model::kIntegrator;
  j["threads"] = 1;
  // Under --json, stdout is the one JSON document and the human lines go to stderr.
  std::ostream& human = vm.count("json") ? std::cerr : std::cout;
  printFigures(human, "closed-loop trial (wave gait, BJC, 8 cm step, noise, energy)", trial);
  human << std::setprecision(2) << "  peak RSS " << rss << " MB; h = " << trial.step_s * 1e3
            << " ms; us per physics step:";
  for (const auto& [k, v] : j["breakdown_us_per_step"].items())
    if (k.find('_') == std::string::npos) human << ' ' << k << ' ' << v.get<double>();
  human << '\n';

  const BenchFigures open = benchOpenLoop(desc, seconds, maxStep);
  j["open_loop"] = open.toJson();
  printFigures(human, "open-loop walk (mechanics and sensors only)", open);
  if (learnSeconds > 0) {
    const BenchFigures learn = benchLearning(desc, learnSeconds, maxStep);
    j["learning"] = {{"simulated_s", learn.simulated_s}, {"cpu_s", learn.cpu_s}, {"wall_s", learn.wall_s},
                     {"cpu_real_time_factor", learn.simulated_s / learn.cpu_s},
                     {"real_time_factor", learn.simulated_s / learn.wall_s}};
    printFigures(human, "learning run (wave, 8 cm, mu 0.01, reset mode)", learn);
  }

  if (vm.count("yardstick")) {
    const std::string cmd = vm["yardstick"].as<std::string>();
    const YardstickResult y = runYardstick(cmd, pairs, [&] { return benchTrial(desc, spec).cpu_s; });
    j["yardstick"] = y.toJson();
    human << std::setprecision(2) << "yardstick `" << cmd << "`, " << pairs << " alternating pairs (CPU s, amos / it):";
    for (const YardstickPair& p : y.pairs) human << ' ' << p.amos_cpu_s << '/' << p.other_cpu_s;
    human << "\n  amos's closed-loop trial is " << y.medianRatio() << "x the yardstick's speed (median of the pairs' ratios)\n";
  }

  int rc = 0;
  if (vm.count("accuracy")) {
    AccuracyOptions ao;
    ao.trials = trials;
    ao.seeds = seeds;
    ao.reps = reps;
    ao.jobs = jobs;
    ao.max_step_s = maxStep;
    ao.learning = !vm.count("no-learning");
    const AccuracyReport acc = runAccuracyGates(descPath, ao);
    j["accuracy"] = acc.toJson();
    human << std::setprecision(3) << "accuracy gates: the study's findings at h = " << acc.h_s * 1e3 << " ms against h/2 = "
          << acc.half_s * 1e3 << " ms (10 Hz; I_q fitted " << std::setprecision(4) << acc.iq_h_a << " vs "
          << acc.iq_half_a << " A)\n";
    for (const GateResult& g : acc.gates) {
      human << std::setprecision(4) << "  " << (g.pass ? "pass" : "FAIL") << "  " << g.name << ": " << g.at_h;
      if (g.n > 1) human << " +- " << g.spread_h;
      human << " vs " << g.at_half;
      if (g.n > 1) human << " +- " << g.spread_half;
      if (g.successes_h >= 0) human << " (" << g.successes_h << " vs " << g.successes_half << " of " << g.n << ")";
      else if (g.n > 1) human << " (n " << g.n << ")";
      human << "; " << g.rule << '\n';
    }
    human << std::setprecision(0) << "  " << (acc.pass() ? "all gates pass" : "a gate FAILS") << " (" << acc.cpu_s
          << " s CPU)\n";
    if (!acc.pass()) rc = 1;
  }
  if (vm.count("json")) std::cout << j.dump() << "\n";
  return rc;
}

}  // namespace amos::app
