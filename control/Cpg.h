// NLC module 1: SO(2) central pattern generator. Two tanh neurons with self weights 1.4
// and cross weights +-(0.18 + c); c sets the frequency and so the gait.
#pragma once

#include <string>

#include "control/Network.h"

namespace amos::control {

constexpr double kMaxC = 0.19;  // motor bandwidth limit (paper)

// Throws std::invalid_argument naming the value unless 0 < c <= 0.19.
double validateC(double c);

// The c of a named gait of the study (world/Gaits.h: wave 0.03 ... fast-tripod 0.18).
// Unknown names throw std::invalid_argument.
double gaitByName(const std::string& name);

struct Cpg {
  Network<2> net;
  Cpg();                // outputs and activities start at 0.1 (the original's start)
  void step(double c);  // sets the c-dependent weights, then one network step
};

}  // namespace amos::control
