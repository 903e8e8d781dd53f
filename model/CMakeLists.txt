# amos_model: AMOS II on Simbody (description, terrain and obstacles, servos, contact,
# sensors) behind the robot interface.
add_library(amos_model
  Description.cpp JsonFields.cpp Terrain.cpp Obstacles.cpp ContactForce.cpp ImplicitContactSolve.cpp Servo.cpp SimRobot.cpp)
target_include_directories(amos_model PUBLIC ${CMAKE_SOURCE_DIR})
target_include_directories(amos_model SYSTEM PUBLIC ${Simbody_INCLUDE_DIR})
target_link_libraries(amos_model PUBLIC amos_world amos_robot amos_common ${Simbody_LIBRARIES} nlohmann_json::nlohmann_json)
# GCC 12 reports -Warray-bounds inside Simbody's inlined Rotation() (Vec.h writes the
# identity's diagonal with stride 4), at our call sites despite SYSTEM: a known false
# positive of that header, silenced for the one file that builds rotations from scratch.
set_source_files_properties(Obstacles.cpp PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)
