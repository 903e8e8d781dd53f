// Trials with the energy observer for the energy calibration and the energy study
// (amos calibrate-energy, amos energy-study): the neural controller on the Simbody model,
// like `amos trial`, set up in code.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "sim/EnergyObserver.h"
#include "sim/Trial.h"
#include "control/Controller.h"
#include "energetics/ServoElectrical.h"
#include "model/SimRobot.h"

namespace amos::app {

struct EnergyRunSetup {
  std::string description_path;  // empty: data/amos2.json
  model::SimOptions sim;         // obstacle, seed, noise; control_period_s is taken from `controller`
  control::ControllerConfig controller;
  double distance_m = 1.0;
  double time_limit_s = 600;
  energetics::ElectricalParams electrical;
  sim::EnergyResolution resolution = sim::EnergyResolution::PhysicsStep;
  // false: the reflex (x0 > 0.9, "ran into the obstacle") is counted but does not end the
  // trial; the energy study lets the robot push on over the carpet ramp as the real one did.
  bool reflex_ends_trial = true;
  std::string timeseries_path;  // empty: none
  std::string progress_label;   // non-empty: progress lines on stderr (sim/TrialProgress.h)
};

struct EnergyRunResult {
  sim::TrialResult trial;
  energetics::TrialSummary energy;
  nlohmann::json summary;  // like `amos trial --json` (trial + energy fields)
  long reflex_periods = 0;  // control periods in which the reflex signal was on
  double max_bj_rad = 0;    // largest BJ angle reached (leaning up)
  double cpu_s = 0;
};

EnergyRunResult runEnergyTrial(const EnergyRunSetup& setup);

// The flat-ground reference of experiment 6: wave gait, 1 m, no obstacle, 600 s limit,
// the description's noise and seed 1 (= `amos trial --gait wave --distance 1
// --time-limit 600 [--control-rate R]`).
EnergyRunSetup flatReferenceSetup(const energetics::ElectricalParams& ep, double control_rate_hz);

}  // namespace amos::app
