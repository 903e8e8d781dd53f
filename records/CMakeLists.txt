# amos_records: the floor app/ and reports/ both stand on — what a result says, computed
# once: Stats (mean, sample SD, n), the learning and trial records (one struct, one to/from JSON each), the
# aggregation of learned weights rho1*, the tolerant JSON field readers of records, the
# file hasher, files written whole (AtomicFile: atomic writes, .part files) and mkdir -p
# (FileSystem). It may include the C++ standard library, POSIX, nlohmann-json and common/
# headers only (no Simbody, no model, nothing of sim/, experiments/ or app/): reports/ links it.
add_library(amos_records STATIC Stats.cpp LearnRecord.cpp TrialRecord.cpp PhaseRecord.cpp LearnAggregate.cpp JsonFields.cpp Hash.cpp SameRun.cpp
            AtomicFile.cpp FileSystem.cpp NoFollow.cpp StagedDir.cpp RelativePaths.cpp)
target_include_directories(amos_records PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(amos_records PUBLIC nlohmann_json::nlohmann_json amos_common)
set_target_properties(amos_records PROPERTIES POSITION_INDEPENDENT_CODE ON)
