// The energy by phase (docs/energetics.md, "Energy by phase"), computed once for its figure
// and table: per condition (ω, or no obstacle) and per phase of the climb reached, mean ± SD
// over the trials of time, mean power, energy, energy per leg pair and per joint group.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "reports/SectionKit.h"

namespace amos::reports {

struct PhaseStats {
  std::string phase;  // world::climbPhaseName
  Stat duration, power, energy;
  std::array<Stat, 3> pair;   // front, middle, hind
  std::array<Stat, 4> group;  // TC, CTr, FTi, BJ
};

struct PhaseCondition {
  std::string label;  // "ω = 1", "no obstacle", or a single trial's label
  std::string tag;    // short, for the figure: "0.1", "none", the trial's label
  int trials = 0;     // trials behind it
  std::vector<PhaseStats> phases;  // in the climb's order; n of each: the trials that reached it
};

struct PhaseTable {
  std::vector<PhaseCondition> conds;  // empty: no record or trial has phases
  bool single = false;                // from single trials (no energy records with phases)
  std::string failed;                 // trials left out (did not succeed): "1 of 10 at ω = 0.1 (left-lane)"
  int without = 0;                    // energy records without phases (written before they existed)
};

// A phase's place in the climb's order (world::ClimbPhase); names amos does not write after them.
int phaseOrder(const std::string& name);

// From the energy experiment's trial records with phases (the successful ones: the 1 m
// trial, as Table 1; a sweep: ω = 1 on each obstacle and no obstacle, as the breakdown),
// else from single trials' summaries with phases.
PhaseTable phaseTable(const Inputs& in);

}  // namespace amos::reports
