// What the rules of the study's claims (reports/FindingRules.cpp, FindingTrialRules.cpp)
// share: reading a rule's parameters, the verdicts and their words, rank correlation, and the
// counts of the weights and heatmap experiments; and the rules themselves, one per kind.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "reports/Findings.h"
#include "reports/sections/HeatmapCells.h"

namespace amos::reports::findings {

using nlohmann::json;

double param(const json& rule, const char* k, double fallback);
std::string text(const json& rule, const char* k, const std::string& fallback);
// Spearman's rank correlation (ties get their mean rank); NaN for fewer than 3 pairs.
double spearman(const std::vector<double>& x, const std::vector<double>& y);
std::string quick(const Inputs& in, const std::string& experiment);  // "; quick run, ..." or ""
const char* verdict(bool agrees);
Finding notRun(Finding f, const std::string& what);
// Its records are there but cannot decide it (a quick run's two heights, one trial a side).
Finding tooFew(Finding f, const std::string& what, const std::string& n);
std::string withUnit(const Stat& st, const char* fmt, const std::string& unit);  // "2403 ± 508 s", "842 s (n = 1)"
std::string cm(double h_m);                                                       // "8 cm"
// The highest height of a configuration and gait with a success rate above 0.5 (NaN: none).
double highest(const HeatmapCells& hc, const std::string& cfg, const std::string& gait);
std::string heatN(const HeatmapCells& hc);  // "n = 20 trials per cell"

// The rules (data/study_claims.json's kinds; docs/reports.md, "Findings").
Finding cpgRises(Finding f, const json& rule, const Inputs& in);
Finding converges(Finding f, const json& rule, const Inputs& in);
Finding rho1RisesWithH(Finding f, const json& rule, const Inputs& in);
Finding rho1RisesWithC(Finding f, const json& rule, const Inputs& in);
Finding fastGaitsFailHigh(Finding f, const json& rule, const Inputs& in);
Finding limitsCoincide(Finding f, const json& rule, const Inputs& in);
Finding timesWithin(Finding f, const json& rule, const Inputs& in);
Finding allConverge(Finding f, const json& rule, const Inputs& in);
Finding highestClimbed(Finding f, const json& rule, const Inputs& in);
Finding climbsHigher(Finding f, const json& rule, const Inputs& in);
Finding transferSucceeds(Finding f, const json& rule, const Inputs& in);
Finding energyLess(Finding f, const json& rule, const Inputs& in);
Finding energyAlike(Finding f, const json& rule, const Inputs& in);

}  // namespace amos::reports::findings
