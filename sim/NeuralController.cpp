#include "sim/NeuralController.h"

namespace amos::sim {

std::vector<std::string> NeuralController::logNames() const {
  return {"x0_right", "x0_left", "x1_right", "x1_left", "rho1_right", "rho1_left",
          "learner_right", "learner_left", "bjc_in_right", "bjc_in_left", "bj_output", "reflex"};
}

std::vector<double> NeuralController::logValues() const {
  const control::ControllerOutputs& o = c_.outputs();
  return {o.x0[0], o.x0[1], o.x1[0], o.x1[1], o.rho1[0], o.rho1[1], o.learner[0], o.learner[1],
          o.bjc_in[0], o.bjc_in[1], o.bj, o.reflex ? 1.0 : 0.0};
}

}  // namespace amos::sim
