// The study's neural controller (control/) driving a trial, plus what trials log of it.
#pragma once

#include <string>
#include <vector>

#include "sim/Loop.h"
#include "control/Controller.h"

namespace amos::sim {

class NeuralController : public TrialController {
 public:
  explicit NeuralController(const control::ControllerConfig& cfg) : c_(cfg) {}
  MotorFrame step(const SensorFrame& s) override { return c_.step(s); }
  bool reflex() const override { return c_.outputs().reflex; }
  std::vector<std::string> logNames() const override;
  std::vector<double> logValues() const override;
  control::Controller& controller() { return c_; }

 private:
  control::Controller c_;
};

// The default control rate of the neural controller [Hz]. The original simulation ran
// the controller at 10 Hz, and since the CPG, delay lines and filters count steps, 10 Hz
// reproduces its gait periods (8.75 s at c = 0.03) and walking speeds; the real robot's
// serial loop ran at about 27 Hz (use --control-rate 27 to match it).
constexpr double kDefaultControlRateHz = 10.0;

}  // namespace amos::sim
