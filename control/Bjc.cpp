#include "control/Bjc.h"

namespace amos::control {

namespace {
constexpr int UP = 0, SD = 1, NU = 2, ND = 3, LP1 = 4, LP2 = 5, OUT = 6, SU = 7;
constexpr double kLowpass = 0.95;
constexpr double kInhibit = -10.0;
}  // namespace

Bjc::Bjc(BjcVariant v) : variant(v) {
  auto& w = net.w;
  net.f = Network<8>::filled(Transfer::Linear);
  net.f[SD] = net.f[NU] = net.f[ND] = net.f[SU] = Transfer::Threshold;
  net.theta = 0.9;
  // Hierarchy: leaning > flexion > normalizing.
  w(SD, UP) = kInhibit;
  w(NU, UP) = kInhibit;
  w(NU, SD) = kInhibit;
  w(ND, UP) = kInhibit;
  w(ND, SD) = kInhibit;
  net.bias(NU) = net.bias(ND) = 0.8;
  // Post-processing low-pass; the binary behaviours push it with +-(1 - 0.95).
  w(LP1, SD) = -(1.0 - kLowpass);
  w(LP1, NU) = (1.0 - kLowpass);
  w(LP1, ND) = -(1.0 - kLowpass);
  w(LP1, LP1) = kLowpass;
  w(LP2, LP1) = (1.0 - kLowpass);
  w(LP2, LP2) = kLowpass;
  w(OUT, UP) = 1.0;
  w(OUT, LP2) = 1.0;
  if (variant == BjcVariant::Paper) {
    w(SU, UP) = kInhibit;
    w(NU, SU) = kInhibit;
    w(ND, SU) = kInhibit;
    w(LP1, SU) = (1.0 - kLowpass);
  }
}

double Bjc::step(const BjcInputs& in) {
  const double o5 = net.out(LP2);
  const double neg = o5 < 0.0 ? o5 : 0.0, pos = o5 > 0.0 ? o5 : 0.0;
  net.input.setZero();
  net.input(UP) = in.up;
  net.input(SD) = in.front_fs;
  // Paper: NU sees |BJ| when bent down. Code: it sees the (negative) value itself.
  net.input(NU) = variant == BjcVariant::Paper ? -neg : neg;
  net.input(ND) = pos;
  if (variant == BjcVariant::Paper) net.input(SU) = in.middle_fs;
  net.step();
  // UP only tilts the segment up: a negative leaning signal is discarded after the
  // step, as in the original (it still reached the output neuron's input this step).
  if (net.out(UP) < 0.0) net.out(UP) = 0.0;
  return output();
}

}  // namespace amos::control
