add_executable(amos_control_tests
  VectorData.cpp
  test_network.cpp
  test_loco_vectors.cpp
  test_ico_vectors.cpp
  test_bjc.cpp
  test_replay.cpp
  test_units.cpp
  test_harness.cpp
  test_state.cpp
  test_cpg_rhythm.cpp)
target_link_libraries(amos_control_tests PRIVATE amos_control amos_gtest_main)
target_compile_definitions(amos_control_tests PRIVATE
  AMOS_CONTROL_TEST_DATA="${AMOS_TEST_DATA_DIR}/control")
gtest_discover_tests(amos_control_tests)
