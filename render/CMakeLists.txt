# amos_render: drawing the robot from a trial's time series, for amos render and the report's
# climbing section. RobotPose (the robot at one row as 3-D segments and feet), Climb (obstacle
# side profiles, the side-view picture), ClimbPhases (the climb's instants, the phases of world/ClimbPhases.h per row),
# Animation (frame plan, the side and top view script), AnimationFile (GIF or MP4 written
# atomically). May include plot/, world/ and common/; never reports/ (reports/ links this) and
# no Simbody. Namespace amos::reports (as before the move).
add_library(amos_render RobotPose.cpp Climb.cpp ClimbPhases.cpp Animation.cpp AnimationFile.cpp)
target_include_directories(amos_render PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(amos_render PUBLIC amos_plot amos_world nlohmann_json::nlohmann_json PRIVATE amos_common)
