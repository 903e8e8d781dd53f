# amos_world: the study's world as plain C++17 — the obstacle kinds as one table (keys,
# boxes, faces, heights, profiles), the gaits and the phases of a climb. No Simbody and no other amos folder:
# control/, model/, reports/ and app/ link it (world/README.md).
add_library(amos_world Box.cpp ClimbPhases.cpp Gaits.cpp ObstacleKinds.cpp ObstacleSpec.cpp Obstacles.cpp)
target_include_directories(amos_world PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_features(amos_world PUBLIC cxx_std_17)
