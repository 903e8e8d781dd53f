# amos_app_inputs: the readers of the files amos takes from outside (experiment files,
# results directories, learned-weights tables, robot logs) and what they need, as a library
# of its own so that the fuzz targets (tests/fuzz) link exactly the code the commands run.
set(AMOS_APP_INPUT_SOURCES AtomicFile.cpp Experiment.cpp ExperimentTables.cpp FileSystem.cpp ResultsStore.cpp
    RobotLog.cpp Weights.cpp)
list(TRANSFORM AMOS_APP_INPUT_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
add_library(amos_app_inputs STATIC ${AMOS_APP_INPUT_SOURCES})
target_include_directories(amos_app_inputs PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(amos_app_inputs PUBLIC amos_records amos_model amos_control amos_bridge nlohmann_json::nlohmann_json)

# amos_app: the command-line subcommands (an object library, so every
# subcommand's registration is linked); `amos` is the executable.
file(GLOB AMOS_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM AMOS_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${AMOS_APP_INPUT_SOURCES})
add_library(amos_app OBJECT ${AMOS_APP_SOURCES})
target_include_directories(amos_app PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(amos_app PUBLIC amos_app_inputs amos_model amos_control Boost::program_options nlohmann_json::nlohmann_json)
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
