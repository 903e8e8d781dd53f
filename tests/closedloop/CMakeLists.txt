add_executable(test_closedloop test_gaits.cpp test_climbing.cpp test_autonomous.cpp test_episode_start.cpp)
target_link_libraries(test_closedloop PRIVATE amos_app amos_gtest_main)
target_compile_definitions(test_closedloop PRIVATE AMOS_DATA_DIR="${AMOS_DATA_DIR}")
gtest_discover_tests(test_closedloop DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200)
# Learning runs take a minute or more each: their own executable, labelled long
# (ctest -L long), not part of the default suite.
add_executable(test_closedloop_learning test_learning.cpp)
target_link_libraries(test_closedloop_learning PRIVATE amos_app amos_gtest_main)
target_compile_definitions(test_closedloop_learning PRIVATE AMOS_DATA_DIR="${AMOS_DATA_DIR}")
add_test(NAME ClosedLoopLearning COMMAND test_closedloop_learning)
set_tests_properties(ClosedLoopLearning PROPERTIES LABELS long TIMEOUT 1800)
