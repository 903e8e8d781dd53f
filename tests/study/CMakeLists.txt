# The report bundles committed under results/study/ regenerate from the committed records
# (issue #14): scripts/check_study_bundles.py runs `amos report` again on each bundle's inputs
# and compares the result file by file (text byte for byte, rasters by size).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME Study.bundles_regenerate
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/check_study_bundles.py
                   $<TARGET_FILE:amos> ${CMAKE_SOURCE_DIR})
else()
  add_test(NAME Study.bundles_regenerate
           COMMAND sh -c "echo 'Study.bundles_regenerate: python3 not found; run scripts/install-deps.sh' >&2; exit 1")
endif()
set_tests_properties(Study.bundles_regenerate PROPERTIES TIMEOUT 300 LABELS study)
