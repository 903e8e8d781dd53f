#include "control/MotorNeurons.h"

namespace amos::control {

namespace {
// Source of each motor neuron: 0 VRN of its side, 1 PSN10, 2 PSN11; and weight.
struct Wiring { int src; double w; };
constexpr Wiring kWiring[kMotors - 1] = {
    {0, -2.5}, {0, -2.5}, {0, -2.5}, {0, -2.5}, {0, -2.5}, {0, -2.5},   // TR0..TL2
    {2, 5.0},  {2, -5.0}, {2, 5.0},  {2, -5.0}, {2, 5.0},  {2, -5.0},   // CR0..CL2
    {2, -2.2}, {1, 5.0},  {2, -5.0},                                    // FR0..FR2
    {1, -2.2}, {1, 2.2},  {1, -2.2}};                                   // FL0..FL2
}  // namespace

MotorNeurons::MotorNeurons() {
  for (int m = 6; m < kMotors - 1; ++m) net.bias(m) = -0.5;
}

void MotorNeurons::step(double vrnLeft, double vrnRight, double psn10, double psn11) {
  net.input.setZero();
  for (int m = 0; m < kMotors - 1; ++m) {
    const double vrn = isLeftLeg(motorLeg(m)) ? vrnLeft : vrnRight;
    const double src = kWiring[m].src == 0 ? vrn : (kWiring[m].src == 1 ? psn10 : psn11);
    net.input(m) = kWiring[m].w * src;
  }
  net.step();
}

}  // namespace amos::control
