# amos_app: the command-line subcommands only (one *Command.cpp each, plus their shared
# glue: Cli, ControllerOptions, BridgeApp, ResolveWeights, RunSupport, RunStop). An object
# library, so every subcommand's registration is linked; `amos` is the executable. The
# commands map the libraries' errors to exit codes (Cli.h: usage 2, failure 1).
# May include every other folder; nothing includes app/.
file(GLOB AMOS_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM AMOS_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(amos_app OBJECT ${AMOS_APP_SOURCES})
target_include_directories(amos_app PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(amos_app PUBLIC amos_experiments amos_model amos_control Boost::program_options
                      nlohmann_json::nlohmann_json)
foreach(m sim energetics bridge reports)
  if(TARGET amos_${m})
    target_link_libraries(amos_app PUBLIC amos_${m})
  endif()
endforeach()
target_compile_definitions(amos_app PRIVATE AMOS_VERSION="${PROJECT_VERSION}")
target_include_directories(amos_app PRIVATE ${AMOS_GENERATED_DIR})
add_dependencies(amos_app amos_git_commit)

add_executable(amos main.cpp)
target_link_libraries(amos PRIVATE amos_app)
