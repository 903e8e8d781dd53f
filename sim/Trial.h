// One trial: the loop (sim/Loop.h) on the simulated robot with the trial judge
// (sim/TrialJudge.h), the caller's observers and optionally the time series.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "model/SimRobot.h"
#include "robot/RobotIO.h"
#include "sim/Loop.h"
#include "sim/TrialJudge.h"

namespace amos::sim {

struct TrialSpec : TrialRules {
  std::string timeseries_path;  // empty: no time series
  std::vector<TrialObserver*> observers;  // called in this order, before the time series
};

// What the trial judge needs of the simulated robot: its trunk and the obstacle's face.
TrialSite siteOf(const model::SimRobot& robot);

TrialResult runTrial(model::SimRobot& robot, TrialController& controller, const TrialSpec& spec);

// The result's fields of a trial summary (outcome ... control_steps), shared by `amos trial`
// and the energy runs so both summaries keep the same names; callers add the rest.
nlohmann::json trialResultJson(const TrialResult& r);

}  // namespace amos::sim
