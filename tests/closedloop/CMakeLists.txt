add_executable(test_closedloop test_gaits.cpp test_climbing.cpp test_learning.cpp)
target_link_libraries(test_closedloop PRIVATE amos_app GTest::gtest_main)
target_compile_definitions(test_closedloop PRIVATE AMOS_DATA_DIR="${AMOS_DATA_DIR}")
gtest_discover_tests(test_closedloop DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200)
# Learning runs take tens of seconds each: labelled long (ctest -L long).
add_test(NAME ClosedLoopLearning COMMAND test_closedloop --gtest_filter=Learning.*)
set_tests_properties(ClosedLoopLearning PROPERTIES LABELS long TIMEOUT 1800)
