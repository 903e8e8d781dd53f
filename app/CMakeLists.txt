# amos_app: the trial loop and the command-line subcommands (an object library, so every
# subcommand's registration is linked); `amos` is the executable.
file(GLOB AMOS_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM AMOS_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(amos_app OBJECT ${AMOS_APP_SOURCES})
target_include_directories(amos_app PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(amos_app PUBLIC amos_model amos_control Boost::program_options nlohmann_json::nlohmann_json)
foreach(m energetics bridge reports)
  if(TARGET amos_${m})
    target_link_libraries(amos_app PUBLIC amos_${m})
  endif()
endforeach()
target_compile_definitions(amos_app PRIVATE AMOS_VERSION="${PROJECT_VERSION}" AMOS_GIT_COMMIT="${AMOS_GIT_COMMIT}")

add_executable(amos main.cpp)
target_link_libraries(amos PRIVATE amos_app)
