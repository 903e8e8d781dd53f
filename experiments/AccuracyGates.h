// The accuracy gates of `amos bench --accuracy`: a fixed set of trials run at the
// description's step h and at h/2, whose results must agree. Any change of step or
// integrator has to pass them.
//
// The closed-loop trials are chaotic: contact events and the controller's discrete
// decisions amplify any perturbation, so one trajectory at h and at h/2 (or at h and at
// h*1.07) ends a few per cent apart in distance however small h is (docs/experiments.md,
// "Accuracy gates", has the figures). The gates therefore compare seed ensembles (sensor
// noise 0.02, as the original simulation): the mean of a case at h must lie within the
// tolerance of the mean at h/2, or within two standard errors of their difference when
// that is larger (then the cases are statistically indistinguishable at this n). The
// outcome counts (successes of a climb) must agree within one trial. The flat-ground
// energy reference (epsilon of the 1 m wave walk at 27 Hz, which the energy model is
// calibrated to at the default step) is deterministic: the gate is 23.6 +- 1 % at h (a new
// step must not move the calibrated figure); its value at h/2 is reported beside it.
// At the default step the wave walk fails its gate by a hair (docs/experiments.md).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "model/Description.h"

namespace amos::app {

struct AccuracyOptions {
  int seeds = 5;    // trials per case and step
  int jobs = 1;     // threads
  double max_step_s = 0;  // h (0: the description's)
};

struct GateResult {
  std::string name;     // e.g. "walk wave", "climb wave 15 cm", "learn wave 8 cm", "epsilon wave 27 Hz"
  std::string metric;   // what is compared
  double at_h = 0, at_half = 0;  // the metric's mean at h and at h/2
  double change_pct = 0;         // |at_h - at_half| / |at_half| * 100
  double se_pct = 0;             // standard error of the difference, in % of at_half
  double tolerance_pct = 0;
  int successes_h = -1, successes_half = -1;  // climbs: successes out of `seeds` (-1: n/a)
  bool pass = false;
  nlohmann::json toJson() const;
};

std::vector<GateResult> runAccuracyGates(const model::Description& d, const AccuracyOptions& o);

}  // namespace amos::app
