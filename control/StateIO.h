// JSON persistence: the learned rho1 (both sides), and the whole ControllerState
// (a checkpoint that can be resumed bit-exactly). Malformed input throws
// std::runtime_error naming the file and the field.
#pragma once

#include <string>

#include "control/Controller.h"

namespace amos::control {

struct Rho1 { double right = 0.0, left = 0.0; };

void saveRho1(const std::string& path, const Rho1& rho1);
Rho1 loadRho1(const std::string& path);  // {"rho1_right": x, "rho1_left": y}

void saveState(const std::string& path, const ControllerState& s);
// The loaded state must fit the configuration's buffer sizes (checked: delay lines).
ControllerState loadState(const std::string& path, const ControllerConfig& cfg);

}  // namespace amos::control
