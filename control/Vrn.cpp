#include "control/Vrn.h"

namespace amos::control {

Vrn::Vrn() {
  constexpr double k = 1.7246;
  auto& w = net.w;
  w(2, 0) = k;  w(2, 1) = k;
  w(3, 0) = -k; w(3, 1) = -k;
  w(4, 0) = k;  w(4, 1) = -k;
  w(5, 0) = -k; w(5, 1) = k;
  w(6, 2) = 0.5; w(6, 3) = 0.5; w(6, 4) = -0.5; w(6, 5) = -0.5;
  for (int i = 2; i <= 5; ++i) net.bias(i) = -2.48285;
}

void Vrn::step(double psn11, double steer) {
  net.input.setZero();
  net.input(0) = 1.75 * psn11;
  net.input(1) = 5 * steer;
  net.step();
}

}  // namespace amos::control
