# amos report on results the tests make (a documented toy process and tiny real amos
# trial/learn runs through the built binary); needs gnuplot at run time.
if(TARGET amos)
  add_executable(test_reports test_reports.cpp)
  target_link_libraries(test_reports PRIVATE amos_reports amos_gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(test_reports PRIVATE AMOS_EXE="$<TARGET_FILE:amos>" AMOS_DATA_DIR="${AMOS_DATA_DIR}")
  add_dependencies(test_reports amos)
  gtest_discover_tests(test_reports DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 300 LABELS reports)
endif()

# The statistics of the tables and the findings' verdicts, in-process (no gnuplot).
add_executable(test_report_stats test_welch.cpp test_plural.cpp test_findings.cpp test_energy_table.cpp)
target_link_libraries(test_report_stats PRIVATE amos_reports amos_gtest_main)
gtest_discover_tests(test_report_stats DISCOVERY_TIMEOUT 30)

# Each run counted once across the inputs (reports/RunDedup.h), and a directory naming its
# inputs (reports/InputList.h), in-process.
add_executable(test_report_dedup test_run_dedup.cpp test_linear_inputs.cpp)
target_link_libraries(test_report_dedup PRIVATE amos_reports amos_gtest_main nlohmann_json::nlohmann_json)
gtest_discover_tests(test_report_dedup DISCOVERY_TIMEOUT 30)
