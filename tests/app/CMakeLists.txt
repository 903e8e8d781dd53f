# app: the energy observer, the energy fields of a trial, the energy calibration.
add_executable(test_app_energy test_energy_observer.cpp test_energy_trial.cpp)
target_link_libraries(test_app_energy PRIVATE amos_app amos_gtest_main)
gtest_discover_tests(test_app_energy TEST_PREFIX "app." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
