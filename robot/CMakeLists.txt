# The robot interface shared by model/, bridge/ and control/ (header only).
add_library(amos_robot INTERFACE)
target_include_directories(amos_robot INTERFACE ${CMAKE_SOURCE_DIR})
