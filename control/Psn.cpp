#include "control/Psn.h"

namespace amos::control {

Psn::Psn() {
  auto& w = net.w;
  w(2, 0) = w(4, 0) = -5.0;  // N0 gates N2, N4
  w(3, 1) = w(5, 1) = -5.0;  // N1 gates N3, N5
  w(6, 2) = w(7, 3) = w(8, 4) = w(9, 5) = 0.5;
  w(10, 6) = w(10, 7) = 3.0;
  w(11, 8) = w(11, 9) = 3.0;
  net.bias(0) = 1.0;
  for (int i = 6; i <= 9; ++i) net.bias(i) = 0.5;
  net.bias(10) = net.bias(11) = -1.35;
}

void Psn::step(double i2, double pcpg0, double pcpg1) {
  net.input.setZero();
  net.input(0) = -1 * i2;
  net.input(1) = 1 * i2;
  net.input(2) = 0.5 * pcpg0;
  net.input(3) = 0.5 * pcpg1;
  net.input(4) = 0.5 * pcpg1;
  net.input(5) = 0.5 * pcpg0;
  net.step();
}

}  // namespace amos::control
