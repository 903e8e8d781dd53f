// BJC, backbone joint control network (behaviour-based, hierarchical; paper Fig. 5).
//   0 UP  linear      leaning: mean learner output of both US sides (highest priority)
//   1 SD  threshold   flexion down: both front feet off the ground (AND gate)
//   7 SU  threshold   flexion up: both middle feet off the ground (paper only)
//   2 NU  threshold   normalizing up:   fed back from the output when the BJ is down
//   3 ND  threshold   normalizing down: fed back from the output when the BJ is up
//   4, 5  linear      post-processing: two low-pass stages (pole 0.95) of the binary
//                     flexion/normalizing signals
//   6     linear      output = UP + post-processed signal -> BJ command
// Higher levels inhibit lower ones with weight -10. Thresholds 0.9, NU/ND bias 0.8.
// Indices 0..6 are the original code's neurons; SU is appended as 7.
#pragma once

#include "control/Network.h"

namespace amos::control {

// Paper: the network as described in the paper (SU present, normalizing neurons fire
// when |BJ| > 0.1). OriginalCode: the code's network, which has no SU and whose NU gets
// neg(o5) with weight +1 (so it can never fire); it reproduces the reference vectors.
enum class BjcVariant { Paper, OriginalCode };

struct BjcInputs {
  double up = 0.0;       // mean BJC input of the two learners
  double front_fs = 0.0; // mean preprocessed contact of R0, L0 (+1 = both in the air)
  double middle_fs = 0.0;// mean preprocessed contact of R1, L1
};

struct Bjc {
  Network<8> net;
  BjcVariant variant = BjcVariant::Paper;
  explicit Bjc(BjcVariant v = BjcVariant::Paper);
  // One step; returns the BJ command (output neuron 6).
  double step(const BjcInputs& in);
  double output() const { return net.out(6); }
};

}  // namespace amos::control
