// NLC module 3: phase switching network (12 tanh neurons). Input I2 = 1 selects the
// forward-walking phase relation; N10 and N11 drive the FTi and CTr/TC pathways.
#pragma once

#include "control/Network.h"

namespace amos::control {

struct Psn {
  Network<12> net;
  Psn();
  // Inputs are the previous-step outputs of the switch input neuron and of the PCPG.
  void step(double i2, double pcpg0, double pcpg1);
  double n10() const { return net.out(10); }
  double n11() const { return net.out(11); }
};

}  // namespace amos::control
