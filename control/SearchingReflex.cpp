#include "control/SearchingReflex.h"

#include <cmath>

namespace amos::control {

const ForwardModelWeights kForwardModelWeights[6] = {
    {0.906, 0.14, 0.03}, {0.84, 1.828, 1.707}, {0.915, 0.14, 0.03},
    {0.906, 0.14, 0.03}, {0.84, 1.828, 1.707}, {0.944, 0.09, 0.02}};

SearchingReflex::SearchingReflex(ForwardModelWeights w) {
  model.w(0, 0) = w.w_rec;
  model.w(1, 0) = 50.0;
  model.bias(0) = w.bias;
  model.input(1) = 0.0;
  model_w_in = w.w_in;
}

double SearchingReflex::step(double ctr, double fs, bool pureFoot) {
  model.input(0) = model_w_in * ctr;
  model.step();
  error_old = error;
  error = pureFoot ? fs + 1.0 : fs - model.out(1);
  acc_error += std::abs(error);
  if (error_old < 0.0) error_neg += std::abs(error_old);
  if (error_old > 0.0) error_neg = 0.0;
  if (ctr > -0.7) acc_error = 0.0;  // swing: start a new search next stance
  return acc_error;
}

}  // namespace amos::control
