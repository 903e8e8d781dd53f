// LRC, searching reflex (one unit per leg). A forward model turns the leg's CTr motor
// signal (efference copy) into an expected foot-contact signal; the error between the
// actual and the expected contact is accumulated while the leg is in stance and shifts
// the leg's CTr and FTi windows down/outward, so that a leg that finds no ground keeps
// extending to search for it. The accumulator resets when the CTr signal rises for the
// next swing (> -0.7).
#pragma once

#include "control/Network.h"

namespace amos::control {

struct ForwardModelWeights { double w_rec, w_in, bias; };
// The original's fixed (pre-learned) weights, legs R0 R1 R2 L0 L1 L2.
extern const ForwardModelWeights kForwardModelWeights[6];

struct SearchingReflex {
  // Forward model: neuron 0 a = w_rec*o0 + bias + w_in*m_CTr, neuron 1 = tanh(50*o0).
  Network<2> model;
  double model_w_in = 0.0;
  double error = 0.0;      // actual - expected contact (of this step)
  double error_old = 0.0;
  double error_neg = 0.0;  // accumulated negative error (elevator trigger when > 6.5)
  double acc_error = 0.0;  // searching-reflex drive

  explicit SearchingReflex(ForwardModelWeights w = {0.0, 0.0, 0.0});
  // ctr: pre-motor CTr signal; fs: preprocessed foot contact (-1 stance, +1 no contact).
  // pureFoot (the original's setting): the expected signal is "always in contact" (-1),
  // i.e. error = fs + 1, and the forward model only runs alongside.
  double step(double ctr, double fs, bool pureFoot);
};

}  // namespace amos::control
