// What `amos bench` measures: the trial users run (the neural controller with BJC at a fixed rho1,
// the wave gait over an 8 cm step, all sensors with the original simulation's noise,
// energy at every physics step), where its CPU time goes per physics step, the open-loop
// mechanics alone and a learning run; plus the accuracy gates that any change of step or
// integrator must pass (AccuracyGates.h).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "model/Description.h"
#include "model/SimRobot.h"

namespace amos::sim {

struct BenchTrialSpec {
  double seconds = 60;                          // simulated
  std::string obstacle = "step:h=0.08,d=0.75";  // the heatmap's geometry
  double c = 0.03;                              // wave
  double rho1 = 0.5;                            // BJC weight (learned at 8 cm: ~0.1 to 0.5)
  double noise = 0.02;                          // the original simulation's sensor noise
  double control_rate_hz = 10;
  double max_step_s = 0;                        // 0: the description's
  std::uint64_t seed = 1;
  bool energy = true;
};

struct BenchFigures {
  double simulated_s = 0, wall_s = 0, cpu_s = 0;
  double distance_m = 0;
  std::string outcome;
  model::StepProfile profile;  // incl. the controller time below
  double controller_s = 0;     // the neural controller's step()
  double energy_obs_s = 0;     // the energy observer's per-period work (ADC, sums)
  double step_s = 0;
  nlohmann::json toJson() const;  // rates, breakdown in us per physics step
};

// The closed-loop trial, timed (process CPU and wall), with the per-part breakdown.
BenchFigures benchTrial(const model::Description& d, const BenchTrialSpec& spec);
// Open-loop walking on flat ground (mechanics and sensors, no controller, no energy).
BenchFigures benchOpenLoop(const model::Description& d, double seconds, double max_step_s = 0);
// A learning run (reset mode, wave gait, 8 cm step, mu 0.01) for `seconds` simulated.
BenchFigures benchLearning(const model::Description& d, double seconds, double max_step_s = 0);

}  // namespace amos::sim
