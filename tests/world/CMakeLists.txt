# world/: the obstacle and gait tables and the phases of a climb on their own (no Simbody).
add_executable(test_world test_world.cpp test_climb_phases.cpp)
target_link_libraries(test_world PRIVATE amos_world amos_gtest_main)
gtest_discover_tests(test_world DISCOVERY_TIMEOUT 30)

# The obstacle kinds as model/, reports/ and app/ see them, against the reference written
# before world/ existed (characterisation of the move).
if(TARGET amos_experiments AND TARGET amos_render)
  add_executable(test_obstacle_reference test_obstacle_reference.cpp)
  target_link_libraries(test_obstacle_reference PRIVATE amos_experiments amos_render amos_gtest_main)
  target_compile_definitions(test_obstacle_reference PRIVATE AMOS_TEST_DATA_DIR="${AMOS_TEST_DATA_DIR}")
  gtest_discover_tests(test_obstacle_reference DISCOVERY_TIMEOUT 30)
endif()
