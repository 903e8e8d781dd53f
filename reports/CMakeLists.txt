# amos_reports: report bundles from result files (amos report). Reads what amos run, trial,
# learn and validate write; never runs a simulation, so it links no model/control/energetics.
# Statistics and record fields come from amos_records (records/), as in app/.
# Figures are drawn by the gnuplot executable (Debian gnuplot-nox) at run time, through
# amos_plot (plot/: the gnuplot driver, the CSV and JSON readers); the climbing section's
# robot comes from amos_render (render/). May include plot/, render/, records/, world/ and
# common/; nothing includes reports/ but app/ and the tests.
# Inputs (readInputs) and InputList (a directory naming its inputs: report_inputs.json).
# The bundle: Report (makeReport), Bundle, PathNames, Pages; the sections: Sections (the
# table {id, order, build}), SectionKit (shared helpers), sections/ (one file per figure).
add_library(amos_reports Inputs.cpp InputList.cpp KeyFallback.cpp RunDedup.cpp Report.cpp Bundle.cpp PathNames.cpp Pages.cpp Section.cpp
            SectionKit.cpp Sections.cpp Welch.cpp Findings.cpp FindingKit.cpp FindingRules.cpp FindingTrialRules.cpp
            sections/SectionEnergy.cpp sections/SectionEnergySweep.cpp sections/SectionBreakdown.cpp sections/SectionPhases.cpp sections/PhaseTable.cpp
            sections/SectionHeatmap.cpp sections/SectionWeights.cpp sections/SectionComplex.cpp sections/SectionTransfer.cpp
            sections/SectionLearning.cpp sections/SectionClimb.cpp sections/SectionValidation.cpp sections/SectionCpg.cpp
            sections/SectionSummary.cpp)
target_include_directories(amos_reports PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(amos_reports PUBLIC amos_plot amos_render amos_world amos_records nlohmann_json::nlohmann_json PRIVATE Boost::headers amos_common)
