# Tests of amos_bridge: codec, framing, termios/pty, SerialRobot <-> responder end to end, logger.
add_executable(bridge_tests
  test_config.cpp
  test_codec.cpp
  test_framer.cpp
  test_serial_port.cpp
  test_end_to_end.cpp
  test_logger.cpp)
target_link_libraries(bridge_tests PRIVATE amos_bridge GTest::gtest_main Threads::Threads nlohmann_json::nlohmann_json)
target_compile_definitions(bridge_tests PRIVATE
  AMOS_BRIDGE_TEST_CONFIG="${AMOS_DATA_DIR}/amos2_serial.json")
# Every test has a hard bound so that nothing can hang the suite.
gtest_discover_tests(bridge_tests PROPERTIES TIMEOUT 30 LABELS bridge)
