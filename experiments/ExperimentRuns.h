// Executes one run of an experiment grid and turns it into its record (docs/results.md).
// Thread-safe: every run builds its own SimRobot (own Simbody System and State), controller
// and energy observer; the context is read-only.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "experiments/Experiment.h"
#include "experiments/Weights.h"
#include "energetics/ServoElectrical.h"
#include "model/Description.h"

namespace amos::app {

struct RunContext {
  ExperimentConfig cfg;
  std::string description_path;
  model::Description desc;
  energetics::ElectricalParams electrical;
  std::string electrical_path;          // the file `electrical` came from (transfer's emulator reads it too)
  std::optional<WeightsTable> weights;  // when cfg.needsWeights()
  std::string out_dir;                  // for series/<key>/
  std::string amos_exe;                 // transfer: this executable (spawns emulate and robot)
  double max_step_s = 0;                // largest physics step (0: the description's); the accuracy gates set it
};

// rho1 a trial of this run uses (before omega): the fixed cfg.rho1, else the weights
// table at the run's (h, c).
double learnedRho1(const RunContext& ctx, const RunSpec& run);

// Runs it; the record has key, experiment, kind, params and the run's results. Throws on a
// failure that is not a result (e.g. a file cannot be written); a diverged simulation is a
// result (outcome "diverged").
nlohmann::json executeRun(const RunContext& ctx, const RunSpec& run);

// Ends the child processes of runs in flight (transfer: amos emulate, amos robot): SIGTERM,
// then SIGKILL after 2 s. For a stopped amos run, which drops those runs.
void stopRunChildren();

}  // namespace amos::app
