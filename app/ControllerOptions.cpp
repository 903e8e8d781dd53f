// Command-line options of the neural controller -> control::ControllerConfig.
#include "app/ControllerOptions.h"
#include "model/Bounds.h"

#include "sim/NeuralController.h"
#include "control/Cpg.h"
#include "control/StateIO.h"
#include "common/Number.h"

namespace amos::app {

using sim::kDefaultControlRateHz;

control::ControllerConfig controllerConfigFromOptions(const po::variables_map& vm, const std::string& cmd) {
  control::ControllerConfig cfg;
  if (vm.count("gait") && vm.count("c")) throw UsageError(cmd + ": give --gait or --c, not both");
  try {
    if (vm.count("gait")) cfg.c = control::gaitByName(vm["gait"].as<std::string>());
    if (vm.count("c")) cfg.c = vm["c"].as<double>();
    control::validateC(cfg.c);
  } catch (const std::invalid_argument& e) {
    throw UsageError(cmd + ": " + e.what());
  }
  const double rate = vm.count("control-rate") ? vm["control-rate"].as<double>() : kDefaultControlRateHz;
  if (!model::kControlRateHz.contains(rate)) throw UsageError(cmd + ": --control-rate must be in " + std::string(model::kControlRateHz.text));
  cfg.control_period_s = 1.0 / rate;
  if (vm.count("bjc")) {
    const std::string bjc = vm["bjc"].as<std::string>();
    if (bjc != "ico" && bjc != "off") throw UsageError(cmd + ": --bjc must be ico or off, got '" + bjc + "'");
    cfg.bjc_enabled = bjc == "ico";
  }
  if (vm.count("rho1") && vm.count("rho1-file")) throw UsageError(cmd + ": give --rho1 or --rho1-file, not both");
  if (vm.count("rho1")) {
    cfg.rho1_initial = vm["rho1"].as<double>();
    if (!(cfg.rho1_initial >= 0 && cfg.rho1_initial <= 100)) throw UsageError(cmd + ": --rho1 must be in [0, 100]");
  }
  if (vm.count("rho1-file")) {
    const std::string file = vm["rho1-file"].as<std::string>();
    const auto rho = control::loadRho1(file);
    for (double v : {rho.right, rho.left})  // the same range as --rho1
      if (!(v >= 0 && v <= 100)) throw std::runtime_error(file + ": rho1 must be in [0, 100], got " + amos::shortNumber(v));
    cfg.rho1_initial = 0.5 * (rho.right + rho.left);
  }
  if (vm.count("omega")) {
    cfg.ico.omega = vm["omega"].as<double>();
    if (!(cfg.ico.omega >= 0 && cfg.ico.omega <= 1000)) throw UsageError(cmd + ": --omega must be in [0, 1000]");
  }
  if (vm.count("harness")) {
    try {
      cfg.harness = control::harnessByName(vm["harness"].as<std::string>());
    } catch (const std::invalid_argument& e) {
      throw UsageError(cmd + ": --" + e.what());
    }
  }
  cfg.ico.learning = vm.count("learning") > 0;
  if (vm.count("mu")) {
    cfg.ico.mu = vm["mu"].as<double>();
    if (!(cfg.ico.mu >= 0 && cfg.ico.mu <= 10)) throw UsageError(cmd + ": --mu must be in [0, 10]");
  }
  return cfg;
}

}  // namespace amos::app
