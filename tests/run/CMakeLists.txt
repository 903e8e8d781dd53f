# amos run / amos merge (docs/experiments.md): keys, shards, seeds, the weights table and
# the records store in-process (run_unit_tests); resume after SIGKILL, shard + merge, refusals
# and tables from tiny real runs through the amos executable (run_cli_tests, label cli);
# --quick of an experiment end to end (label long).
add_executable(run_unit_tests test_unit.cpp test_gate_stats.cpp test_json_input.cpp test_fifo.cpp test_owner_lock.cpp
                              test_line_reader.cpp)
target_link_libraries(run_unit_tests PRIVATE amos_app amos_gtest_main)
gtest_discover_tests(run_unit_tests TEST_PREFIX "run." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

add_executable(run_cli_tests test_cli.cpp test_disk_full.cpp test_merge_atomic.cpp test_ownership.cpp test_signals.cpp
                             test_resources.cpp RunHelpers.cpp)
target_link_libraries(run_cli_tests PRIVATE amos_app amos_bridge amos_gtest_main)
target_compile_definitions(run_cli_tests PRIVATE AMOS_EXE="$<TARGET_FILE:amos>" AMOS_DATA_DIR="${AMOS_DATA_DIR}")
add_dependencies(run_cli_tests amos)
gtest_discover_tests(run_cli_tests TEST_PREFIX "run." TEST_FILTER -Quick.* DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS cli)
add_test(NAME RunQuickEndToEnd COMMAND run_cli_tests --gtest_filter=Quick.*)
set_tests_properties(RunQuickEndToEnd PROPERTIES LABELS long TIMEOUT 1800)
