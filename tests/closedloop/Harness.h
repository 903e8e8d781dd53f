// Closed-loop helpers: the neural controller on the Simbody model, as `amos trial` runs it.
#pragma once

#include <string>

#include "sim/NeuralController.h"
#include "sim/Trial.h"
#include "model/SimRobot.h"

namespace amos::test {

inline const model::Description& description() {
  static const model::Description d = model::loadDescription(model::defaultDescriptionPath());
  return d;
}

inline control::ControllerConfig neuralConfig(double c, double rho1 = 0.0, bool bjc = true) {
  control::ControllerConfig cfg;
  cfg.c = c;
  cfg.control_period_s = 1.0 / sim::kDefaultControlRateHz;
  cfg.rho1_initial = rho1;
  cfg.bjc_enabled = bjc;
  cfg.ico.learning = false;
  return cfg;
}

inline sim::TrialResult runNeural(const control::ControllerConfig& cfg, const std::string& obstacle, double timeLimit,
                                  double distance, sim::TrialObserver* observer = nullptr) {
  model::SimOptions so;
  so.obstacle = obstacle;
  so.control_period_s = cfg.control_period_s;
  model::SimRobot robot(description(), so);
  sim::NeuralController controller(cfg);
  sim::TrialSpec spec;
  spec.time_limit_s = timeLimit;
  spec.distance_m = distance;
  if (observer) spec.observers.push_back(observer);
  return sim::runTrial(robot, controller, spec);
}

}  // namespace amos::test
