// NLC module 4: velocity regulating network, one per body side (7 tanh neurons). It
// approximates the product of x = 1.75*PSN11 and y = 5*steer, so the steer input scales
// (and at +1 reverses) the TC swing of that side: steer -1 = straight forward walking.
#pragma once

#include "control/Network.h"

namespace amos::control {

struct Vrn {
  Network<7> net;
  Vrn();
  void step(double psn11, double steer);  // previous-step outputs
  double output() const { return net.out(6); }
};

}  // namespace amos::control
