# Tests of amos_bridge: codec, framing, termios/pty, SerialRobot <-> responder end to end, logger.
add_executable(bridge_tests
  test_config.cpp
  test_codec.cpp
  test_framer.cpp
  test_serial_port.cpp
  test_end_to_end.cpp
  test_logger.cpp)
target_link_libraries(bridge_tests PRIVATE amos_bridge amos_gtest_main Threads::Threads nlohmann_json::nlohmann_json)
target_compile_definitions(bridge_tests PRIVATE
  AMOS_BRIDGE_TEST_CONFIG="${AMOS_DATA_DIR}/amos2_serial.json")
# Every test has a hard bound so that nothing can hang the suite.
gtest_discover_tests(bridge_tests PROPERTIES TIMEOUT 30 LABELS bridge)
# The same tests where there are no pseudo-terminals: those that need one skip, saying why.
add_test(NAME bridge.without_pts COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/without_pts.sh $<TARGET_FILE:bridge_tests>)
set_tests_properties(bridge.without_pts PROPERTIES TIMEOUT 120 LABELS bridge SKIP_RETURN_CODE 77)

# amos emulate / robot / log / validate run as subprocesses over a pty (needs the amos
# executable). Each case takes a few seconds (real-time control loops); none is `long`.
if(TARGET amos)
  add_executable(bridge_command_tests test_commands.cpp)
  target_link_libraries(bridge_command_tests PRIVATE amos_bridge amos_gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(bridge_command_tests PRIVATE AMOS_EXE="$<TARGET_FILE:amos>" AMOS_DATA_DIR="${AMOS_DATA_DIR}")
  add_dependencies(bridge_command_tests amos)
  gtest_discover_tests(bridge_command_tests PROPERTIES TIMEOUT 60 LABELS bridge)
endif()
