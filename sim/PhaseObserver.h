// The phases of a simulated trial's climb (world/ClimbPhases.h) followed online, at the end
// of every control period, from the bodies' poses against the obstacle's face, and the
// trial's energy split by them (energetics/PhaseEnergy.h). Goes after the EnergyObserver it
// reads in the observer list (it reads that period's totals). Its time-series column
// `phase` is the period's phase as world::ClimbPhase's number (0 approach ... 5 walking).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "energetics/PhaseEnergy.h"
#include "model/SimRobot.h"
#include "sim/EnergyObserver.h"
#include "sim/Loop.h"
#include "world/ClimbPhases.h"

namespace amos::sim {

class PhaseObserver : public TrialObserver {
 public:
  // Both must outlive the observer.
  PhaseObserver(const model::SimRobot& robot, const EnergyObserver& energy);

  void start(const RobotIO& robot) override;
  void afterPeriod(const RobotIO& robot, const SensorFrame&, const MotorFrame&) override;
  std::vector<std::string> logNames() const override { return {"phase"}; }
  std::vector<double> logValues() const override { return {static_cast<double>(static_cast<int>(tracker_.phase()))}; }

  const std::vector<energetics::PhaseEnergy>& phases() const { return split_.phases(); }
  // Adds "phases" (the phases reached, in order; energetics::toJson) to a trial summary.
  void summarize(nlohmann::json& j) const;

 private:
  const model::SimRobot& sim_;
  const EnergyObserver& energy_;
  world::ClimbGeometry geometry_;
  world::ClimbSite site_;
  world::ClimbPhaseTracker tracker_;
  energetics::PhaseEnergySplit split_;
};

}  // namespace amos::sim
