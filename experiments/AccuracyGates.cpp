#include "experiments/AccuracyGates.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <ctime>
#include <exception>
#include <functional>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>

#include "common/StartThreads.h"
#include "experiments/EnergyRuns.h"
#include "experiments/Experiment.h"
#include "experiments/ExperimentRuns.h"
#include "experiments/GateStats.h"
#include "experiments/Weights.h"
#include "records/Stats.h"
#include "energetics/EnergyAccumulator.h"
#include "energetics/ServoElectrical.h"

namespace amos::app {
namespace {

using nlohmann::json;

constexpr double kEpsilonTarget = 23.6;  // the real robot's flat walk at 27 Hz (study)

// The Fig. 12 cells of the gate: gait, height, configuration. Tetrapod's and fast
// tripod's heights are their limits with the learned weights in results/study (the
// highest step climbed in more than half of the trials: 13 and 8 cm); wave 9 and 15 cm,
// tetrapod 6 cm and slow tripod 5 cm are cells whose rate there lies between 0.5 and 0.7,
// where a changed step can show in either direction (a cell at 0 or 1 only shows a collapse).
struct Cell {
  const char* gait;
  double h_m;
  const char* config;
};
constexpr Cell kCells[] = {{"wave", 0.08, "learned"},        {"wave", 0.09, "learned"},     {"wave", 0.12, "learned"},
                           {"wave", 0.15, "learned"},        {"tetrapod", 0.06, "learned"}, {"tetrapod", 0.13, "learned"},
                           {"slow-tripod", 0.05, "learned"}, {"fast-tripod", 0.08, "learned"},
                           {"wave", 0.04, "off"},            {"wave", 0.06, "off"}};
constexpr double kLearnHeights[] = {0.08, 0.11};

// Runs tasks on `jobs` threads; the first exception of any task is rethrown once every
// thread has been joined. Prints a progress line at every tenth.
void runAll(std::vector<std::function<void()>>& tasks, int jobs) {
  std::atomic<size_t> next{0}, done{0};
  std::mutex printing;
  std::vector<std::exception_ptr> errors(tasks.size());
  const size_t tenth = std::max<size_t>(1, tasks.size() / 10);
  std::atomic<bool> failed{false};
  auto worker = [&] {
    for (size_t i; !failed && (i = next++) < tasks.size();) {  // the first failure stops the rest
      try {
        tasks[i]();
      } catch (...) {
        errors[i] = std::current_exception();
        failed = true;
      }
      const size_t d = ++done;
      if (d % tenth == 0 || d == tasks.size()) {
        std::lock_guard<std::mutex> lock(printing);
        std::cerr << "accuracy: " << d << " of " << tasks.size() << " runs done\n";
      }
    }
  };
  // This thread works too, so a thread the system refuses (ulimit -u, memory) means fewer jobs.
  StartedThreads pool = startThreads(std::max(1, jobs) - 1, worker);
  if (!pool.failure().empty())
    std::cerr << "accuracy: warning: " << pool.failure() << "; running on " << pool.started() + 1 << " of " << std::max(1, jobs)
              << " jobs\n";
  worker();
  pool.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

// A group of runs of one experiment's protocol, executed at both steps.
struct Group {
  std::string name;  // gate name
  std::vector<RunSpec> runs;
  std::array<std::vector<json>, 2> records;  // [0 = h, 1 = h/2][run]
};

// The experiment's file with the gate's grid; the seeds are those of the real experiment
// (they follow from the key), so the gate's runs are runs of the study.
ExperimentConfig narrowed(const std::string& name, const std::vector<double>& heights, const std::vector<std::string>& gaits,
                          int trials) {
  ExperimentConfig c = loadExperiment(experimentFilePath(name), false);
  if (!heights.empty()) c.heights_m = heights;
  if (!gaits.empty()) c.gaits = gaits;
  c.trials = trials;
  return c;
}

RunContext contextFor(const std::string& descriptionPath, const model::Description& d, const ExperimentConfig& cfg,
                      double max_step_s, const energetics::ElectricalParams& ep) {
  RunContext ctx;
  ctx.cfg = cfg;
  ctx.description_path = descriptionPath;  // the trials load it, the learning runs take ctx.desc
  ctx.desc = d;
  ctx.electrical = ep;
  ctx.max_step_s = max_step_s;
  if (cfg.needsWeights()) {
    const std::string path = cfg.weights_file.empty() ? defaultWeightsPath() : cfg.weights_file;
    ctx.weights = loadWeights(path);
    ctx.cfg.weights_file = path;
  }
  return ctx;
}

std::string cm(double h) { return std::to_string(static_cast<int>(std::lround(h * 100))) + " cm"; }

}  // namespace

json GateResult::toJson() const {
  json j = {{"name", name},       {"metric", metric},           {"rule", rule},
            {"at_h", at_h},       {"at_half_step", at_half},    {"spread_h", spread_h},
            {"spread_half_step", spread_half}, {"n", n},          {"pass", pass}};
  if (successes_h >= 0) j["successes"] = {successes_h, successes_half};
  return j;
}

bool AccuracyReport::pass() const {
  return std::all_of(gates.begin(), gates.end(), [](const GateResult& g) { return g.pass; });
}

json AccuracyReport::toJson() const {
  json g = json::array();
  for (const GateResult& x : gates) g.push_back(x.toJson());
  return {{"step_s", h_s},     {"half_step_s", half_s}, {"quiescent_current_a", {iq_h_a, iq_half_a}},
          {"gates", g},        {"cpu_s", cpu_s},        {"pass", pass()}};
}

AccuracyReport runAccuracyGates(const std::string& descriptionPath, const AccuracyOptions& o) {
  const std::clock_t c0 = std::clock();
  const model::Description d = model::loadDescription(descriptionPath);
  const double h = o.max_step_s > 0 ? o.max_step_s : d.simulation.max_step_s;
  const double steps[2] = {h, h / 2};
  const double front = d.trunk.length / 2;
  const energetics::ElectricalParams ep = energetics::loadElectricalParams(energetics::defaultParameterFile());
  const double U = ep.supply_voltage_v;

  std::vector<Group> groups;
  std::vector<std::array<RunContext, 2>> contexts;

  // Experiment 4's trials (Fig. 12): success rate per cell.
  const ExperimentConfig heat = narrowed("heatmap", {}, {}, o.trials);
  for (const Cell& c : kCells) {
    ExperimentConfig cc = heat;
    cc.heights_m = {c.h_m};
    cc.gaits = {c.gait};
    cc.configs = {c.config};
    Group g;
    g.name = std::string("success ") + c.gait + " " + cm(c.h_m) + " " + c.config;
    g.runs = makeRuns(cc, front);
    groups.push_back(std::move(g));
  }
  contexts.push_back({contextFor(descriptionPath, d, heat, steps[0], ep), contextFor(descriptionPath, d, heat, steps[1], ep)});
  const size_t heatGroups = groups.size();

  // Experiment 2's learning runs: rho1*.
  const ExperimentConfig learn = narrowed("weights", {}, {"wave"}, o.seeds);
  if (o.learning)
    for (double hm : kLearnHeights) {
      ExperimentConfig lc = learn;
      lc.heights_m = {hm};
      Group g;
      g.name = "rho1* wave " + cm(hm);
      g.runs = makeRuns(lc, front);
      groups.push_back(std::move(g));
    }
  contexts.push_back({contextFor(descriptionPath, d, learn, steps[0], ep), contextFor(descriptionPath, d, learn, steps[1], ep)});
  const size_t learnGroups = groups.size();

  // Experiment 6: P_t per omega on the carpet and on flat ground.
  const ExperimentConfig energy = narrowed("energy", {}, {}, o.reps);
  {
    Group g;
    g.name = "experiment 6";
    g.runs = makeRuns(energy, front);
    groups.push_back(std::move(g));
  }
  contexts.push_back({contextFor(descriptionPath, d, energy, steps[0], ep), contextFor(descriptionPath, d, energy, steps[1], ep)});

  auto ctxOf = [&](size_t gi) -> std::array<RunContext, 2>& {
    return contexts[gi < heatGroups ? 0 : gi < learnGroups ? 1 : 2];
  };
  // The learning runs first: they are the longest, so the threads end together.
  std::vector<size_t> order;
  for (size_t gi = heatGroups; gi < learnGroups; ++gi) order.push_back(gi);
  for (size_t gi = 0; gi < groups.size(); ++gi)
    if (gi < heatGroups || gi >= learnGroups) order.push_back(gi);
  std::vector<std::function<void()>> tasks;
  for (size_t gi : order)
    for (int s = 0; s < 2; ++s) {
      groups[gi].records[s].resize(groups[gi].runs.size());
      for (size_t r = 0; r < groups[gi].runs.size(); ++r)
        tasks.push_back([&, gi, s, r] { groups[gi].records[s][r] = executeRun(ctxOf(gi)[s], groups[gi].runs[r]); });
    }
  // The flat reference walk of the calibration (27 Hz, deterministic) at both steps.
  energetics::TrialSummary flat[2];
  for (int s = 0; s < 2; ++s)
    tasks.push_back([&, s] {
      EnergyRunSetup su = flatReferenceSetup(ep, 27.0);
      su.description_path = descriptionPath;
      su.sim.max_step_s = steps[s];
      const EnergyRunResult r = runEnergyTrial(su);
      if (r.trial.outcome != "success")
        throw std::runtime_error("accuracy: the flat reference walk did not reach 1 m (" + r.trial.outcome + ")");
      flat[s] = r.energy;
    });
  runAll(tasks, o.jobs);

  AccuracyReport rep;
  rep.h_s = model::physicsStep(0.1, steps[0]);
  rep.half_s = model::physicsStep(0.1, steps[1]);
  double iq[2];
  for (int s = 0; s < 2; ++s) iq[s] = energetics::fitQuiescentCurrent(flat[s], ep.quiescent_current_a, kEpsilonTarget);
  rep.iq_h_a = iq[0];
  rep.iq_half_a = iq[1];

  for (size_t gi = 0; gi < groups.size(); ++gi) {
    Group& g = groups[gi];
    if (gi < heatGroups) {
      GateResult r;
      r.name = g.name;
      r.metric = "success rate (Fig. 12 trial)";
      r.rule = "95 % interval of the difference (Newcombe) holds 0";
      r.n = static_cast<int>(g.runs.size());
      int k[2] = {0, 0};
      for (int s = 0; s < 2; ++s)
        for (const json& rec : g.records[s]) k[s] += rec.value("outcome", "") == "success";
      r.successes_h = k[0];
      r.successes_half = k[1];
      r.at_h = double(k[0]) / r.n;
      r.at_half = double(k[1]) / r.n;
      const Interval a = wilson(k[0], r.n), b = wilson(k[1], r.n);
      r.spread_h = (a.hi - a.lo) / 2;
      r.spread_half = (b.hi - b.lo) / 2;
      r.pass = ratesAgree(k[0], r.n, k[1], r.n);
      rep.gates.push_back(r);
    } else if (gi < learnGroups) {
      std::vector<double> v[2];
      int conv[2] = {0, 0};
      for (int s = 0; s < 2; ++s)
        for (const json& rec : g.records[s]) {
          if (!rec.contains("rho1") || !rec["rho1"].is_number()) continue;  // diverged: its own gate
          v[s].push_back(rec["rho1"].get<double>());
          conv[s] += rec.value("converged", false);
        }
      GateResult r;
      r.name = g.name + " (converged " + std::to_string(conv[0]) + " vs " + std::to_string(conv[1]) + ")";
      r.metric = "learned rho1 (experiment 2 run, mu 0.01)";
      r.rule = "mean at h within one SD of the h/2 ensemble";
      r.n = static_cast<int>(g.runs.size());
      const records::Stats a = records::stats(v[0]), b = records::stats(v[1]);
      r.at_h = a.mean;
      r.at_half = b.mean;
      r.spread_h = a.sd;
      r.spread_half = b.sd;
      r.pass = withinOneSd(v[0], v[1]);
      rep.gates.push_back(r);
    } else {
      // P_t per (obstacle, omega), each step with its own fitted quiescent current.
      std::map<std::string, std::array<std::vector<double>, 2>> byCase;
      for (int s = 0; s < 2; ++s)
        for (size_t k = 0; k < g.runs.size(); ++k) {
          const json& rec = g.records[s][k];
          const RunParams& p = g.runs[k].params;
          if (!rec.contains("energy_ws") || !rec["energy_ws"].is_number()) continue;  // diverged: its own gate
          std::ostringstream name;
          name << p.obstacle_name.value_or(p.obstacle) << " omega " << p.omega.value_or(1.0);
          byCase[name.str()][s].push_back(energyAtQuiescent(rec.at("energy_ws").get<double>(), ep.quiescent_current_a, iq[s],
                                                      U, kMotors, rec.at("time_s").get<double>()));
        }
      for (auto& [name, v] : byCase) {
        GateResult r;
        r.name = "P_t " + name;
        r.metric = "energy P_t [W s] (experiment 6, 27 Hz, I_q fitted at each step)";
        r.rule = "means within 2 % or within 2 SE of their difference";
        r.n = static_cast<int>(v[0].size());
        const records::Stats a = records::stats(v[0]), b = records::stats(v[1]);
        r.at_h = a.mean;
        r.at_half = b.mean;
        r.spread_h = a.sd;
        r.spread_half = b.sd;
        r.pass = meansAgree(v[0], v[1], 2.0);
        rep.gates.push_back(r);
      }
    }
  }
  // A run that diverged is no sample of a finding: none may, at either step.
  int diverged[2] = {0, 0}, runs = 0;
  for (const Group& g : groups)
    for (int s = 0; s < 2; ++s)
      for (const json& rec : g.records[s]) diverged[s] += rec.value("outcome", "") == "diverged";
  for (const Group& g : groups) runs += static_cast<int>(g.runs.size());
  GateResult dv;
  dv.name = "no diverged run";
  dv.metric = "diverged runs (of every gate's runs)";
  dv.rule = "none at either step";
  dv.n = runs;
  dv.at_h = diverged[0];
  dv.at_half = diverged[1];
  dv.pass = diverged[0] == 0 && diverged[1] == 0;
  rep.gates.push_back(dv);

  GateResult e;
  e.name = "epsilon flat 1 m, 27 Hz";
  e.metric = "specific resistance with the shipped quiescent current";
  e.rule = "23.6 +- 1 % at h (the value at h/2 beside it)";
  e.n = 1;
  e.at_h = flat[0].specific_resistance;
  e.at_half = flat[1].specific_resistance;
  e.pass = std::abs(e.at_h - kEpsilonTarget) <= 0.01 * kEpsilonTarget;
  rep.gates.push_back(e);
  rep.cpu_s = double(std::clock() - c0) / CLOCKS_PER_SEC;
  return rep;
}

}  // namespace amos::app
