add_executable(test_model test_description.cpp test_obstacles.cpp test_contact.cpp test_simrobot.cpp test_implicit_solve.cpp)
target_link_libraries(test_model PRIVATE amos_model amos_gtest_main)
target_compile_definitions(test_model PRIVATE AMOS_DATA_DIR="${AMOS_DATA_DIR}")
gtest_discover_tests(test_model DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
