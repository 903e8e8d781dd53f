add_executable(energetics_tests
  test_servo_electrical.cpp
  test_params.cpp
  test_current_sensor.cpp
  test_servo_bus.cpp
  test_exact_winding.cpp
  test_energy.cpp
  test_phase_energy.cpp
  test_replay.cpp)
target_link_libraries(energetics_tests PRIVATE amos_energetics amos_gtest_main)
target_compile_definitions(energetics_tests PRIVATE
  AMOS_ENERGETICS_PARAMS_FILE="${AMOS_DATA_DIR}/servo_electrical.json")
gtest_discover_tests(energetics_tests TEST_PREFIX "energetics." DISCOVERY_TIMEOUT 30)
