#include "experiments/AccuracyGates.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <functional>
#include <thread>

#include "experiments/EnergyRuns.h"
#include "records/Stats.h"
#include "sim/Learning.h"
#include "control/Cpg.h"
#include "energetics/ServoElectrical.h"
#include "world/Gaits.h"

namespace amos::app {

using sim::LearnSpec;
using sim::runLearning;
namespace {

struct Sample {
  double value = 0;
  bool success = false;
};

// One case: a function of (seed, step) giving one sample; run for every seed at h and h/2.
struct Case {
  std::string name, metric;
  double tolerance_pct;
  bool counts_successes;
  std::function<Sample(std::uint64_t seed, double h)> run;
};

// The samples' values summarised by records::stats; mean and sample variance are 0 where
// they are undefined (no samples; fewer than two), as the gates compare them.
records::Stats statsOf(const std::vector<Sample>& v) {
  std::vector<double> values;
  values.reserve(v.size());
  for (const Sample& x : v) values.push_back(x.value);
  return records::stats(values);
}

double mean(const std::vector<Sample>& v) {
  const records::Stats s = statsOf(v);
  return s.n == 0 ? 0 : s.mean;
}

double variance(const std::vector<Sample>& v) {
  const records::Stats s = statsOf(v);
  return s.n < 2 ? 0 : s.sd * s.sd;
}

// Runs tasks on `jobs` threads (each task owns its own robot and controller); the first
// exception of any task is rethrown here once every thread has been joined.
void runAll(std::vector<std::function<void()>>& tasks, int jobs) {
  std::atomic<size_t> next{0};
  std::vector<std::exception_ptr> errors(tasks.size());
  auto worker = [&] {
    for (size_t i; (i = next++) < tasks.size();) try {
        tasks[i]();
      } catch (...) {
        errors[i] = std::current_exception();
      }
  };
  std::vector<std::thread> pool;
  for (int k = 1; k < std::max(1, jobs); ++k) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

EnergyRunSetup trialSetup(double c, const std::string& obstacle, double rho1, std::uint64_t seed, double h) {
  EnergyRunSetup s;
  s.sim.obstacle = obstacle;
  s.sim.seed = seed;
  s.sim.noise = 0.02;
  s.sim.max_step_s = h;
  s.controller.c = c;
  s.controller.control_period_s = 0.1;
  s.controller.ico.learning = false;
  s.controller.bjc_enabled = true;
  s.controller.rho1_initial = rho1;
  s.electrical = energetics::loadElectricalParams(energetics::defaultParameterFile());
  return s;
}

std::vector<Case> cases(const model::Description& desc) {
  std::vector<Case> out;
  for (const world::Gait& gait : world::gaits()) {
    const double c = gait.c;
    out.push_back({"walk " + gait.name, "distance in 60 s [m]", 1.0, false, [c](std::uint64_t seed, double h) {
                     EnergyRunSetup s = trialSetup(c, "none", 0.0, seed, h);
                     s.distance_m = 0;
                     s.time_limit_s = 60;
                     const EnergyRunResult r = runEnergyTrial(s);
                     return Sample{r.trial.distance_m, false};
                   }});
  }
  for (double height : {0.08, 0.15}) {
    const std::string spec = "step:h=" + std::to_string(height) + ",d=0.75";
    out.push_back({"climb wave " + std::to_string(int(std::lround(height * 100))) + " cm (rho1 0.5)",
                   "distance at the end [m]", 1.0, true, [spec](std::uint64_t seed, double h) {
                     EnergyRunSetup s = trialSetup(0.03, spec, 0.5, seed, h);
                     s.distance_m = 1.2;
                     s.time_limit_s = 180;
                     const EnergyRunResult r = runEnergyTrial(s);
                     return Sample{r.trial.distance_m, r.trial.outcome == "success"};
                   }});
  }
  out.push_back({"learn wave 8 cm (mu 0.1)", "learned rho1", 5.0, false, [&desc](std::uint64_t seed, double h) {
                   LearnSpec ls;
                   ls.cfg.c = 0.03;
                   ls.cfg.control_period_s = 0.1;
                   ls.cfg.ico.mu = 0.1;
                   ls.sim.obstacle = "step:h=0.08,d=0.75";
                   ls.sim.seed = seed;
                   ls.sim.noise = 0.02;
                   ls.sim.max_step_s = h;
                   ls.sim.control_period_s = 0.1;
                   ls.max_time_s = 3600;
                   return Sample{runLearning(desc, ls).rho1, false};
                 }});
  return out;
}

}  // namespace

nlohmann::json GateResult::toJson() const {
  nlohmann::json j = {{"name", name},           {"metric", metric},   {"at_h", at_h},
                      {"at_half_step", at_half}, {"change_pct", change_pct}, {"se_pct", se_pct},
                      {"tolerance_pct", tolerance_pct}, {"pass", pass}};
  if (successes_h >= 0) j["successes"] = {successes_h, successes_half};
  return j;
}

std::vector<GateResult> runAccuracyGates(const model::Description& d, const AccuracyOptions& o) {
  const double h = o.max_step_s > 0 ? o.max_step_s : d.simulation.max_step_s;
  const std::vector<Case> cs = cases(d);
  const int n = std::max(1, o.seeds);
  // samples[case][0 = h, 1 = h/2][seed]
  std::vector<std::array<std::vector<Sample>, 2>> samples(cs.size());
  std::vector<std::function<void()>> tasks;
  for (size_t k = 0; k < cs.size(); ++k)
    for (int half = 0; half < 2; ++half) {
      samples[k][half].resize(n);
      for (int s = 0; s < n; ++s)
        tasks.push_back([&, k, half, s] { samples[k][half][s] = cs[k].run(s + 1, half ? h / 2 : h); });
    }
  // The calibrated energy reference (deterministic: no noise, seed 1).
  double eps[2] = {0, 0};
  for (int half = 0; half < 2; ++half)
    tasks.push_back([&, half] {
      EnergyRunSetup s = flatReferenceSetup(energetics::loadElectricalParams(energetics::defaultParameterFile()), 27.0);
      s.sim.max_step_s = half ? h / 2 : h;
      eps[half] = runEnergyTrial(s).energy.specific_resistance;
    });
  runAll(tasks, o.jobs);

  std::vector<GateResult> out;
  for (size_t k = 0; k < cs.size(); ++k) {
    GateResult g;
    g.name = cs[k].name;
    g.metric = cs[k].metric;
    g.tolerance_pct = cs[k].tolerance_pct;
    g.at_h = mean(samples[k][0]);
    g.at_half = mean(samples[k][1]);
    const double ref = std::max(1e-12, std::abs(g.at_half));
    g.change_pct = 100 * std::abs(g.at_h - g.at_half) / ref;
    g.se_pct = 100 * std::sqrt((variance(samples[k][0]) + variance(samples[k][1])) / n) / ref;
    bool ok = g.change_pct <= std::max(g.tolerance_pct, 2 * g.se_pct);
    if (cs[k].counts_successes) {
      g.successes_h = g.successes_half = 0;
      for (const Sample& x : samples[k][0]) g.successes_h += x.success;
      for (const Sample& x : samples[k][1]) g.successes_half += x.success;
      ok = ok && std::abs(g.successes_h - g.successes_half) <= 1;
    }
    g.pass = ok;
    out.push_back(g);
  }
  GateResult e;
  e.name = "epsilon wave 1 m at 27 Hz";
  e.metric = "specific resistance (calibrated to 23.6 at h)";
  e.at_h = eps[0];
  e.at_half = eps[1];
  e.change_pct = 100 * std::abs(eps[0] - 23.6) / 23.6;  // against the calibration target
  e.tolerance_pct = 1.0;
  e.pass = e.change_pct <= e.tolerance_pct;
  out.push_back(e);
  return out;
}

}  // namespace amos::app
