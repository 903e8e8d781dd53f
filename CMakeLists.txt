cmake_minimum_required(VERSION 3.20)
project(amos VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Simbody trap: Debian's Simbody is built without NDEBUG and some inline header code
# changes the ABI under NDEBUG (realizeTopology() segfaults). CMake's Release flags add
# -DNDEBUG, so we set optimised flags ourselves, project-wide, without it.
set(CMAKE_CXX_FLAGS_RELEASE "-O2" CACHE STRING "" FORCE)
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g" CACHE STRING "" FORCE)
add_compile_options(-Wall -Wextra)

option(AMOS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(AMOS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Simbody 3.7 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SUNDIALS REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)

# Where the robot description and other data files live: the source tree's data/ for a
# build, AMOS_INSTALL_DATA_SUBDIR under the prefix once installed (common/DataDir.h).
set(AMOS_DATA_DIR "${CMAKE_SOURCE_DIR}/data")
set(AMOS_INSTALL_DATA_SUBDIR "share/amos")

# The commit in `amos --version` and in every record: regenerated at each build.
set(AMOS_GENERATED_DIR "${CMAKE_BINARY_DIR}/generated")
add_custom_target(amos_git_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${AMOS_GENERATED_DIR}/amos_git_commit.h
          -P ${CMAKE_SOURCE_DIR}/cmake/GitCommit.cmake
  BYPRODUCTS ${AMOS_GENERATED_DIR}/amos_git_commit.h
  COMMENT "" VERBATIM)

# AMOS_MODULES narrows the build to some modules (e.g. "control" while working on it
# alone); by default everything is built.
set(AMOS_MODULES "control;energetics;model;bridge;sim;experiments;reports;app" CACHE STRING "Modules to build")
add_subdirectory(common)
add_subdirectory(world)
add_subdirectory(robot)
add_subdirectory(records)
add_subdirectory(plot)
add_subdirectory(render)
# app needs sim and experiments (a build directory configured before they existed keeps
# the old list).
foreach(needed sim experiments)
  if("app" IN_LIST AMOS_MODULES AND NOT needed IN_LIST AMOS_MODULES)
    list(APPEND AMOS_MODULES ${needed})
  endif()
endforeach()
foreach(m control energetics model bridge sim experiments reports app)
  if(m IN_LIST AMOS_MODULES)
    add_subdirectory(${m})
  endif()
endforeach()

# Before the tests: they check the man pages it makes (target amos_man).
include(cmake/Packaging.cmake)
enable_testing()
add_subdirectory(tests)
