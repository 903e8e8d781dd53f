# render/: the obstacles' side profiles and footprints, the phases of a climb and the frame plan, in-process
# (no gnuplot). amos render itself is tested through the binary in tests/cli/test_render.cpp.
add_executable(test_render_drawing test_render_drawing.cpp test_frame_plan.cpp)
target_link_libraries(test_render_drawing PRIVATE amos_render amos_gtest_main)
gtest_discover_tests(test_render_drawing DISCOVERY_TIMEOUT 30)
