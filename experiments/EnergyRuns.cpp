#include "experiments/EnergyRuns.h"
#include "common/ReadFile.h"

#include <cmath>
#include <cstdint>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "sim/PhaseObserver.h"
#include "sim/TrialProgress.h"
#include "sim/NeuralController.h"
#include "control/Cpg.h"
#include "model/Description.h"

namespace amos::app {

using sim::EnergyObserver;
using sim::NeuralController;
using sim::TrialController;
using sim::TrialProgress;
using sim::TrialResult;
using sim::TrialSpec;
using sim::runTrial;
using sim::trialResultJson;
namespace {

// The neural controller; the reflex ends the trial only if asked, and is counted.
class CountingController : public TrialController {
 public:
  CountingController(const control::ControllerConfig& c, bool reflexEnds) : c_(c), ends_(reflexEnds) {}
  MotorFrame step(const SensorFrame& s) override {
    const MotorFrame m = c_.step(s);
    if (c_.reflex()) ++reflex_periods_;
    max_bj_ = std::max(max_bj_, s.joint[kMotors - 1]);
    return m;
  }
  bool reflex() const override { return ends_ && c_.reflex(); }
  std::vector<std::string> logNames() const override { return c_.logNames(); }
  std::vector<double> logValues() const override { return c_.logValues(); }
  long reflexPeriods() const { return reflex_periods_; }
  double maxBj() const { return max_bj_; }

 private:
  NeuralController c_;
  bool ends_;
  long reflex_periods_ = 0;
  double max_bj_ = 0;
};

}  // namespace

EnergyRunResult runEnergyTrial(const EnergyRunSetup& su) {
  const std::clock_t c0 = std::clock();
  const std::string descPath = su.description_path.empty() ? model::defaultDescriptionPath() : su.description_path;
  const model::Description desc = model::loadDescription(descPath);
  model::SimOptions so = su.sim;
  so.control_period_s = su.controller.control_period_s;
  TrialSpec spec;
  spec.distance_m = su.distance_m;
  spec.time_limit_s = su.time_limit_s;
  spec.timeseries_path = su.timeseries_path;

  model::SimRobot robot(desc, so);
  EnergyObserver energy(su.electrical, {}, su.resolution);
  energy.attach(robot);
  spec.observers.push_back(&energy);
  sim::PhaseObserver phases(robot, energy);  // after the energy: it splits that period's totals
  spec.observers.push_back(&phases);
  std::optional<TrialProgress> progress;
  if (!su.progress_label.empty()) {
    progress.emplace(su.progress_label, su.time_limit_s);
    spec.observers.push_back(&*progress);
  }
  control::ControllerConfig ccfg = su.controller;
  control::drawStartPhase(ccfg, so.seed);
  CountingController controller(ccfg, su.reflex_ends_trial);

  EnergyRunResult out;
  out.trial = runTrial(robot, controller, spec);
  if (progress) progress->close();
  out.energy = energy.summary(robot.weight(), out.trial.distance_m);
  out.reflex_periods = controller.reflexPeriods();
  out.max_bj_rad = controller.maxBj();
  const TrialResult& r = out.trial;
  nlohmann::json j = trialResultJson(r);
  // The keys of amos trial's summary (no control_rate_hz beside control_period_s, m g only in
  // "energetics": each fact once, docs/results.md).
  j.update({{"controller", "neural"},
            {"c", su.controller.c},
            {"bjc", su.controller.bjc_enabled ? "ico" : "off"},
            {"harness", control::harnessName(su.controller.harness)},
            {"rho1", su.controller.rho1_initial},
            {"omega", su.controller.ico.omega},
            {"obstacle", so.obstacle},
            {"seed", so.seed},
            {"noise", so.noise < 0 ? desc.sensors.noise_amplitude : so.noise},
            {"reflex_ends_trial", su.reflex_ends_trial},
            {"reflex_periods", out.reflex_periods},
            {"max_bj_deg", out.max_bj_rad * 180 / M_PI},
            {"mass_kg", desc.totalMass()},
            {"step_s", robot.stepSize()},
            {"control_period_s", robot.controlPeriod()},
            {"description", descPath}});
  energy.summarize(robot, r, j);
  phases.summarize(j);
  out.cpu_s = double(std::clock() - c0) / CLOCKS_PER_SEC;
  j["cpu_s"] = out.cpu_s;
  out.summary = j;
  return out;
}

EnergyRunSetup flatReferenceSetup(const energetics::ElectricalParams& ep, double control_rate_hz) {
  EnergyRunSetup s;
  s.sim.obstacle = "none";
  s.sim.seed = 1;
  s.controller.c = control::gaitByName("wave");
  s.controller.control_period_s = 1.0 / control_rate_hz;
  // The real robot's walk (the calibration's ε = 23.6 was measured on it): a new controller
  // at each start, as amos robot runs it.
  s.controller.harness = control::Harness::Fresh;
  s.controller.ico.learning = false;  // as `amos trial` (fixed rho1 = 0)
  s.distance_m = 1.0;
  s.time_limit_s = 600;
  s.electrical = ep;
  return s;
}

}  // namespace amos::app
