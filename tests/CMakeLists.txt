include(GoogleTest)
# Every GoogleTest executable's main(): a fresh temporary directory per test process
# (TestMain.cpp), so that tests leave nothing in /tmp.
add_library(amos_gtest_main STATIC TestMain.cpp)
target_link_libraries(amos_gtest_main PUBLIC GTest::gtest)
# Each module's tests live in their own folder; tests/data holds reference rows
# copied from the study's vectors (tests never read ../shared).
set(AMOS_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
foreach(dir control energetics model bridge sim reports app)
  if(dir IN_LIST AMOS_MODULES AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
# records/: Stats, the rho1* aggregation, hasher, readers; the run's table vs the bundle.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/records/CMakeLists.txt)
  add_subdirectory(records)
endif()
# render/: the side profiles and climb phases, in-process (amos_render has no Simbody).
add_subdirectory(render)
# Across modules: the amos executable run as a subprocess on bad input (cli), and the
# fuzz targets (fuzz: seeds and crash regressions replayed as GoogleTests in every build;
# the libFuzzer executables only with clang and -DAMOS_FUZZ=ON, see scripts/fuzz.sh).
option(AMOS_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)
option(AMOS_CLI_TESTS "Build the subprocess tests of the amos command line" ON)
if(AMOS_CLI_TESTS AND TARGET amos AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
# The JSON Schemas of docs/schemas/ against what the amos executable writes.
if(TARGET amos AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/schemas/CMakeLists.txt)
  add_subdirectory(schemas)
endif()
# The committed bundles of results/study/ against a regeneration from their records.
if(TARGET amos AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/study/CMakeLists.txt)
  add_subdirectory(study)
endif()
# world/: the obstacle and gait tables, and the obstacles as model/, reports/ and app/ see them.
add_subdirectory(world)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
# The neural controller on the Simbody model: gaits, climbing, learning (some `long`).
if(TARGET amos_app AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/closedloop/CMakeLists.txt)
  add_subdirectory(closedloop)
endif()
# amos run / amos merge: experiments, resume, shards (the --quick end to end is `long`).
if(TARGET amos_app AND TARGET amos AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/run/CMakeLists.txt)
  add_subdirectory(run)
endif()
