// The figure and table sections of a bundle, one builder each (one file per figure in
// reports/sections/); reports/Sections.cpp lists them in one table with their page order.
// A builder returns its section (with a notice when its inputs are missing) or nothing when
// the section does not apply (e.g. no carpet sweep).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "reports/Bundle.h"
#include "reports/Findings.h"
#include "reports/Inputs.h"
#include "reports/KeyFallback.h"
#include "reports/Report.h"
#include "reports/Section.h"

namespace amos::reports {

struct SectionInput {
  const Inputs& in;
  const ReportOptions& o;
  Bundle& b;
  const std::vector<Finding>& findings;  // the study's claims judged (reports/Findings.h), for the summary
};

std::optional<Section> table1Section(const SectionInput& si);        // SectionEnergy.cpp
std::optional<Section> fig14Section(const SectionInput& si);         // SectionEnergy.cpp
std::optional<Section> energySweepSection(const SectionInput& si);   // SectionEnergySweep.cpp
std::optional<Section> breakdownSection(const SectionInput& si);     // SectionBreakdown.cpp
std::optional<Section> phasesSection(const SectionInput& si);        // SectionPhases.cpp (none without phases)
std::optional<Section> heatmapSection(const SectionInput& si);       // SectionHeatmap.cpp
std::optional<Section> fig9Section(const SectionInput& si);          // SectionWeights.cpp
std::optional<Section> fig10Section(const SectionInput& si);         // SectionWeights.cpp
std::optional<Section> learningSection(const SectionInput& si);      // SectionLearning.cpp
std::optional<Section> complexSection(const SectionInput& si);       // SectionComplex.cpp
std::optional<Section> transferSection(const SectionInput& si);      // SectionTransfer.cpp (none without its records)
std::optional<Section> climbSection(const SectionInput& si);         // SectionClimb.cpp
std::optional<Section> validationSection(const SectionInput& si);    // SectionValidation.cpp
std::optional<Section> cpgSection(const SectionInput& si);           // SectionCpg.cpp
std::optional<Section> summarySection(const SectionInput& si);       // SectionSummary.cpp

}  // namespace amos::reports
