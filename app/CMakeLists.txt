# amos_app: the trial loop and the command-line subcommands; `amos` is the executable.
add_library(amos_app AtomicFile.cpp Cli.cpp OpenLoopGait.cpp Trial.cpp TrialCommand.cpp BenchCommand.cpp)
target_include_directories(amos_app PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(amos_app PUBLIC amos_model Boost::program_options nlohmann_json::nlohmann_json)
target_compile_definitions(amos_app PRIVATE AMOS_VERSION="${PROJECT_VERSION}" AMOS_GIT_COMMIT="${AMOS_GIT_COMMIT}")

add_executable(amos main.cpp)
target_link_libraries(amos PRIVATE amos_app)
