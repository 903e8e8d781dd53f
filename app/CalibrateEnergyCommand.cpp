// amos calibrate-energy: fits the one electrical parameter no datasheet gives, the servo
// boards' quiescent current I_q, so that the simulated flat-ground reference of experiment
// 6 (wave gait, 1 m, no obstacle) has the real robot's specific resistance 23.6.
//
// Energy is affine in I_q under the default regeneration policy (the mechanics do not
// depend on the electrics): P_t(I_q) = P_t,motors + U*19*I_q*T, so one trial gives the fit;
// a second trial with the fitted value checks it. The record (inputs, trial, result, and
// the same at a comparison control rate) goes to data/calibration/energy_fit.json.
#include <cmath>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "records/AtomicFile.h"
#include "model/Bounds.h"
#include "app/Cli.h"
#include "common/DataDir.h"
#include "experiments/EnergyRuns.h"
#include "records/FileSystem.h"
#include "energetics/EnergyAccumulator.h"
#include "model/Description.h"
#include "records/Hash.h"
#include "common/Number.h"

namespace amos::app {
namespace {

struct FitAtRate {
  double rate_hz = 0;
  EnergyRunResult prior;       // the trial with the file's I_q
  double motors_ws = 0;        // energy without any quiescent current
  double iq_a = 0;             // I_q that hits the target (may be negative: infeasible)
  bool feasible = false;
  std::string verdict;
};

FitAtRate fitAt(const energetics::ElectricalParams& ep, double rate, double target, double maxPlausible) {
  FitAtRate f;
  f.rate_hz = rate;
  EnergyRunSetup su = flatReferenceSetup(ep, rate);
  su.progress_label = "calibrate-energy: reference walk at " + std::to_string(static_cast<int>(rate)) + " Hz";
  f.prior = runEnergyTrial(su);
  const energetics::TrialSummary& s = f.prior.energy;
  if (f.prior.trial.outcome != "success")
    throw std::runtime_error("calibrate-energy: the reference trial at " + amos::shortNumber(rate) +
                             " Hz did not reach 1 m (" + f.prior.trial.outcome + ")");
  const double u = s.supply_voltage_v, T = s.duration_s;
  f.motors_ws = s.energy_ws - u * kMotors * ep.quiescent_current_a * T;
  const double targetWs = target * s.mg_n * s.distance_m;
  f.iq_a = (targetWs - f.motors_ws) / (u * kMotors * T);  // = fitQuiescentCurrent without its throw
  f.feasible = f.iq_a >= 0 && f.iq_a <= maxPlausible;
  if (f.iq_a < 0)
    f.verdict = "infeasible: the motors alone use " + amos::shortNumber(f.motors_ws) + " W s, more than the target " +
                amos::shortNumber(targetWs) + " W s; no non-negative quiescent current can fit";
  else if (f.iq_a > maxPlausible)
    f.verdict = "implausible: above " + amos::shortNumber(maxPlausible) + " A per servo";
  else
    f.verdict = "plausible";
  return f;
}

nlohmann::json fitJson(const FitAtRate& f) {
  const energetics::TrialSummary& s = f.prior.energy;
  return {{"control_rate_hz", f.rate_hz},
          {"trial", {{"outcome", f.prior.trial.outcome},
                     {"time_s", f.prior.trial.time_s},
                     {"distance_m", f.prior.trial.distance_m},
                     {"speed_m_s", f.prior.trial.distance_m / f.prior.trial.time_s},
                     {"mg_n", s.mg_n}}},
          {"with_prior", {{"quiescent_current_a", f.prior.summary["energetics"]["quiescent_current_a"]},
                          {"energy_ws", s.energy_ws},
                          {"specific_resistance", s.specific_resistance},
                          {"sensor_specific_resistance", s.sensor_specific_resistance},
                          {"copper_loss_ws", s.copper_loss_ws},
                          {"mech_energy_ws", s.mech_energy_ws},
                          {"energy_by_group_ws", f.prior.summary["energetics"]["energy_by_group_ws"]}}},
          {"motors_only_energy_ws", f.motors_ws},
          {"motors_only_specific_resistance", f.motors_ws / (s.mg_n * s.distance_m)},
          {"fitted_quiescent_current_a", f.iq_a},
          {"verdict", f.verdict}};
}

// data/calibration/energy_fit.json beside data/servo_electrical.json.
std::string defaultFitRecordPath() {
  const std::string p = energetics::defaultParameterFile();
  const auto slash = p.find_last_of('/');
  return (slash == std::string::npos ? std::string(".") : p.substr(0, slash)) + "/calibration/energy_fit.json";
}

std::string utcNow() {
  std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

}  // namespace

int calibrateEnergyCommand(const std::vector<std::string>& args);
const CommandRegistration kCalibrateEnergyRegistration{
    "calibrate-energy", "fit the servo boards' quiescent current to epsilon = 23.6",
    calibrateEnergyCommand};

int calibrateEnergyCommand(const std::vector<std::string>& args) {
  po::options_description o("calibrate-energy options");
  o.add_options()
      ("target", po::value<double>()->default_value(23.6, "23.6"), "specific resistance of the real robot walking 1 m, wave gait, no obstacle")
      ("control-rate", po::value<double>()->default_value(27.0), "control rate of the fitted trial [Hz] (27: the real robot's serial loop, where the 23.6 was measured)")
      ("compare-rate", po::value<double>()->default_value(10.0), "also report the fit at this rate (10: amos trial's default); 0: skip")
      ("max-plausible", po::value<double>()->default_value(0.2, "0.2"), "largest quiescent current per servo [A] still called plausible")
      ("electrical", po::value<std::string>(), "parameter file with the prior (default: data/servo_electrical.json)")
      ("out", po::value<std::string>()->default_value(defaultFitRecordPath(), "DATA/calibration/energy_fit.json"), "fit record (JSON); DATA: the data directory (share/amos when installed)")
      ("json", "print the record as one JSON object on the last stdout line");
  po::variables_map vm;
  if (!parseOptions("calibrate-energy", "[options]", o, args, vm,
                    "\nRuns `amos trial --gait wave --distance 1 --time-limit 600 --control-rate R` with the\n"
                    "parameter file's quiescent current, solves P_t(I_q) = target*m*g*distance for I_q (energy is\n"
                    "affine in I_q), re-runs with the fitted value to check, and writes the record. It does not edit\n"
                    "the parameter file: copy fitted_quiescent_current_a into board.quiescent_current_a by hand.\n"
                    "Exit code 1 if the fit is infeasible (negative) or implausible (> --max-plausible).\n"))
    return 0;
  const double target = vm["target"].as<double>(), rate = vm["control-rate"].as<double>(),
               compare = vm["compare-rate"].as<double>(), maxPlausible = vm["max-plausible"].as<double>();
  if (!(target > 0 && target < 1e4)) throw UsageError("calibrate-energy: --target must be in (0, 1e4)");
  if (!model::kControlRateHz.contains(rate)) throw UsageError("calibrate-energy: --control-rate must be in " + std::string(model::kControlRateHz.text));
  if (!(compare == 0 || (compare >= 1 && compare <= 1000)))
    throw UsageError("calibrate-energy: --compare-rate must be 0 or in [1, 1000] Hz");
  if (!(maxPlausible > 0 && maxPlausible <= 10))
    throw UsageError("calibrate-energy: --max-plausible must be in (0, 10] A per servo");
  records::checkCanCreate(vm["out"].as<std::string>());  // before the two trials, not after
  const std::string paramPath = vm.count("electrical") ? vm["electrical"].as<std::string>() : energetics::defaultParameterFile();
  const energetics::ElectricalParams ep = energetics::loadElectricalParams(paramPath);

  const FitAtRate fit = fitAt(ep, rate, target, maxPlausible);
  nlohmann::json rec = {{"format", "amos-energy-fit/1"},
                        {"what", "board quiescent current per servo, fitted so that the simulated 1 m wave-gait walk without obstacle has the real robot's specific resistance"},
                        {"target_specific_resistance", target},
                        {"target_source", "experiments.md sec. 6 / paper Table 1: real AMOS II, 1 m, wave gait, no obstacle"},
                        {"fitted_parameter", "board.quiescent_current_a"},
                        {"method", "P_t is affine in I_q (mechanics do not depend on the electrics, regen policy dissipate): I_q = (target*m*g*d - P_t,motors)/(U*19*T); verified by a second trial"},
                        {"command", "amos trial --gait wave --distance 1 --time-limit 600 --control-rate " + amos::shortNumber(rate)},
                        {"date_utc", utcNow()},
                        {"version", versionString()},
                        {"parameters", {{"file", amos::recordedDataPath(paramPath)}, {"fnv1a64", records::fileHash(paramPath)}, {"prior_quiescent_current_a", ep.quiescent_current_a}}},
                        {"description", {{"file", amos::recordedDataPath(model::defaultDescriptionPath())}, {"fnv1a64", records::fileHash(model::defaultDescriptionPath())}}},
                        {"energy_resolution", "step"},
                        {"fit", fitJson(fit)}};
  if (fit.iq_a >= 0) {
    energetics::ElectricalParams fitted = ep;
    fitted.quiescent_current_a = fit.iq_a;
    EnergyRunSetup su = flatReferenceSetup(fitted, rate);
    su.progress_label = "calibrate-energy: check walk";
    const EnergyRunResult check = runEnergyTrial(su);
    rec["check"] = {{"quiescent_current_a", fit.iq_a},
                    {"energy_ws", check.energy.energy_ws},
                    {"mean_current_a", check.energy.mean_current_a},
                    {"mean_power_w", check.energy.mean_power_w},
                    {"specific_resistance", check.energy.specific_resistance},
                    {"sensor_specific_resistance", check.energy.sensor_specific_resistance},
                    {"time_s", check.trial.time_s}};
  }
  if (compare > 0) rec["comparison"] = fitJson(fitAt(ep, compare, target, maxPlausible));
  rec["parameter_file_matches_fit"] = std::abs(ep.quiescent_current_a - fit.iq_a) < 5e-5;

  const std::string out = vm["out"].as<std::string>();
  const auto slash = out.find_last_of('/');
  if (slash != std::string::npos && slash > 0) records::makeDirectories(out.substr(0, slash));
  records::writeFileAtomic(out, rec.dump(2) + "\n");
  // Under --json, stdout is the one JSON document and the human lines go to stderr.
  std::ostream& human = vm.count("json") ? std::cerr : std::cout;
  human << std::fixed << std::setprecision(4) << "fit at " << rate << " Hz: I_q = " << fit.iq_a << " A per servo ("
            << fit.verdict << "); trial " << std::setprecision(2) << fit.prior.trial.time_s << " s for "
            << std::setprecision(3) << fit.prior.trial.distance_m << " m, motors alone "
            << std::setprecision(1) << fit.motors_ws << " W s\n";
  if (rec.contains("check"))
    human << std::setprecision(3) << "check: specific resistance " << rec["check"]["specific_resistance"].get<double>()
              << " with I_q = " << std::setprecision(4) << fit.iq_a << " A\n";
  if (rec.contains("comparison"))
    human << std::setprecision(4) << "at " << compare << " Hz the fit would be I_q = "
              << rec["comparison"]["fitted_quiescent_current_a"].get<double>() << " A ("
              << rec["comparison"]["verdict"].get<std::string>() << ")\n";
  human << "wrote " << out << "\n";
  if (vm.count("json")) std::cout << rec.dump() << "\n";
  return fit.feasible ? 0 : 1;
}

}  // namespace amos::app
