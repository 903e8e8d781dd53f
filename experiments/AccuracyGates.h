// The accuracy gates of `amos bench --accuracy`: the study's own findings, computed with
// the experiments' own protocols at a candidate step h and at h/2, must agree. Any change of
// step or integrator has to pass them (docs/experiments.md, "Accuracy gates").
//
// One trajectory says nothing here: the closed-loop trials are chaotic (contact events and
// the controller's thresholds amplify any perturbation), so a 1 % change of one trial's
// distance is no measure of a step's accuracy. What the study's readers take from a run is
// a success rate, a learned weight or an energy; those are compared, over the same seeds
// at both steps, with the rules of GateStats.h:
//   - success rates of Fig. 12 cells (experiment 4's trial, `trials` per cell): wave 8, 9,
//     12 and 15 cm, tetrapod 6 and 13 cm, slow tripod 5 cm, fast tripod 8 cm (the limits and
//     mid-range cells of results/study), all with the shipped table; BJC off at 4 and 6 cm;
//   - rho1* of experiment 2's learning runs (wave 8 and 11 cm, `seeds` runs);
//   - P_t per omega of experiment 6 (carpet 11 cm, 27 Hz, `reps` repetitions), each step
//     with its own fit of the one calibrated parameter (the servos' quiescent current) to
//     the flat walk's 23.6, as `amos calibrate-energy` would make it;
//   - epsilon of the 27 Hz flat walk at h with the shipped parameters: 23.6 +- 1 %;
//   - no run diverged.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "model/Description.h"

namespace amos::app {

struct AccuracyOptions {
  int trials = 20;        // Fig. 12 cells: trials per cell and step
  int seeds = 5;          // experiment 2 cells: learning runs per cell and step
  int reps = 10;          // experiment 6: repetitions per omega and step
  int jobs = 1;           // threads
  double max_step_s = 0;  // h (0: the description's)
  bool learning = true;   // false: leave out the learning gates (the costly part)
};

struct GateResult {
  std::string name;     // e.g. "success wave 8 cm learned", "rho1* wave 11 cm", "P_t omega 10"
  std::string metric;   // what is compared
  std::string rule;     // the agreement rule (GateStats.h)
  double at_h = 0, at_half = 0;  // the metric at h and at h/2 (mean or rate)
  double spread_h = 0, spread_half = 0;  // SD of the runs, or the Wilson interval's half-width
  int n = 0;            // samples per step
  int successes_h = -1, successes_half = -1;  // success-rate gates (-1: n/a)
  bool pass = false;
  nlohmann::json toJson() const;
};

struct AccuracyReport {
  double h_s = 0, half_s = 0;  // the physics steps at 10 Hz (the 27 Hz ones are in the gates)
  double iq_h_a = 0, iq_half_a = 0;  // the quiescent current fitted at each step (27 Hz)
  std::vector<GateResult> gates;
  double cpu_s = 0;
  bool pass() const;
  nlohmann::json toJson() const;
};

// The gates for the description file at `descriptionPath` (every run loads it, so the
// report is of one model).
AccuracyReport runAccuracyGates(const std::string& descriptionPath, const AccuracyOptions& o);

}  // namespace amos::app
