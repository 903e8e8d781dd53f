# amos_experiments: the floor between sim/ and app/'s commands — the experiment grid
# (Experiment: the file, its cells and seeds), the runner of a cell (ExperimentRuns), the
# results store (ResultsStore: records.jsonl and manifest.json; ManifestConfig: the
# manifest's config checked against its hash; OwnerLock, OwnedLink: one owner per output
# directory or link), the run's tables (ExperimentTables), learned weights
# (Weights), energy runs (EnergyRuns) and the accuracy gates of `amos bench`
# (AccuracyGates), progress lines of a run (Progress). It also holds the readers of the
# files amos takes from outside (experiment files, results directories, weights tables),
# so the fuzz targets (tests/fuzz) link exactly the code the commands run.
# May include sim/, records/, world/, model/, control/, energetics/, bridge/, robot/, plot/ (its CSV reader),
# common/; never app/ (the commands) nor reports/.
add_library(amos_experiments STATIC
  AccuracyGates.cpp GateStats.cpp EnergyRuns.cpp Experiment.cpp ExperimentRuns.cpp TrunkTravel.cpp ExperimentTables.cpp
  OwnedLink.cpp ManifestConfig.cpp OwnerLock.cpp Progress.cpp ResultsStore.cpp Weights.cpp)
target_include_directories(amos_experiments PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(amos_experiments PUBLIC amos_sim amos_records amos_world amos_model amos_control
                      amos_energetics amos_bridge amos_plot amos_common nlohmann_json::nlohmann_json)
