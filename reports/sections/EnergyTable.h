// Table 1's numbers, computed once from the energy records for Table 1, Fig. 14 and the
// summary: per condition (ω, or no obstacle) n, successes, P_t and ε, and Welch's tests.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "reports/SectionKit.h"
#include "reports/sections/Builders.h"

namespace amos::reports {

struct EnergyTable {
  std::string notice;  // non-empty: no table (no records, or none with energy_ws)
  int noEnergy = 0;    // records without energy_ws, left out
  std::string failed;  // trials that did not succeed, left out of the means: "1 of 3 at ω = 0.1 (left-lane); ..."
  std::string failedRemark() const;
  Table md;                                          // Table 1 (Markdown/HTML cells)
  std::vector<std::vector<std::string>> csv, fcsv;   // table1.csv rows; fig14.csv rows
  std::string tex;
  double ref = kNaN, refSd = kNaN;  // no-obstacle ε
  int fx = 0;                       // obstacle conditions (Fig. 14's bars)
  std::string tics;                 // Fig. 14's x tics
  std::vector<std::pair<Condition, std::array<std::vector<double>, 2>>> samples;  // P_t, ε per ω
  bool tested = false;  // Welch's tests (two or more ω)
  Table mt;             // the tests (Markdown/HTML cells)
  std::vector<std::vector<std::string>> tcsv;
  std::string ttex;
  std::string nText() const;  // "n = ... trials per condition"
};

EnergyTable energyTable(const Inputs& in);

}  // namespace amos::reports
