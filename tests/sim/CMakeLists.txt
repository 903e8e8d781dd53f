# sim: the one control loop on a fake robot (no Simbody linked): call order, observers,
# the trial judge's outcomes, a NaN sensor, stop requests, the limits.
add_executable(test_sim test_loop.cpp test_trial_judge.cpp)
target_link_libraries(test_sim PRIVATE amos_sim_loop amos_gtest_main)
gtest_discover_tests(test_sim TEST_PREFIX "sim." DISCOVERY_TIMEOUT 60)
