# The amos executable on bad input, numerical faults and kills, run as a subprocess
# (docs/reliability.md). Every case has a hard timeout inside the test as well.
add_executable(cli_tests Subprocess.cpp test_bad_input.cpp test_each_run_once.cpp test_faults.cpp test_json_output.cpp
  test_help.cpp test_human_lines.cpp test_install_layout.cpp test_progress.cpp test_render.cpp test_fifo_input.cpp)
target_include_directories(cli_tests PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(cli_tests PRIVATE amos_gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE AMOS_EXE="$<TARGET_FILE:amos>" AMOS_DATA_DIR="${AMOS_DATA_DIR}")
add_dependencies(cli_tests amos)
# NO_PRETTY_VALUES: the parameterized cases are named by the tests themselves; without it
# every name gets "  # GetParam() = NAME" appended (twice as wide).
gtest_discover_tests(cli_tests NO_PRETTY_VALUES DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 300 LABELS cli)
# The man pages (cmake/Packaging.cmake makes them when help2man is there): titles, NAME
# lines, the command table, no word cut in two.
if(TARGET amos_man)
  add_test(NAME cli.man_pages COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_BINARY_DIR}/man -DAMOS=$<TARGET_FILE:amos>
                                      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_man_pages.cmake)
  set_tests_properties(cli.man_pages PROPERTIES LABELS cli TIMEOUT 60)
endif()

