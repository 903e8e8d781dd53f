#pragma once

#include <string>

#include "app/Cli.h"
#include "control/Controller.h"

namespace amos::app {

// --gait/--c, --control-rate, --bjc, --rho1/--rho1-file, --omega, --learning, --mu.
// Invalid values throw UsageError naming the option.
control::ControllerConfig controllerConfigFromOptions(const po::variables_map& vm, const std::string& cmd);

}  // namespace amos::app
