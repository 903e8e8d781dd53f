# amos_sim_loop: the one control loop over RobotIO, its judges of a trial and of limits
# (plain C++17, robot/ only: no Simbody, tests/sim runs it on a fake robot).
add_library(amos_sim_loop STATIC Loop.cpp TrialJudge.cpp)
target_include_directories(amos_sim_loop PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(amos_sim_loop PUBLIC amos_robot)

# amos_sim: what runs on the loop with the simulated robot: trials and their time series,
# learning runs, the energy observer and its split by climb phase, progress lines, the controllers of trials, the bench.
# PartFile comes from records/AtomicFile.h; nothing here includes experiments/ or app/.
add_library(amos_sim STATIC
  Bench.cpp EnergyObserver.cpp Heartbeat.cpp Learning.cpp NeuralController.cpp OpenLoopGait.cpp
  PhaseObserver.cpp TimeSeries.cpp Trial.cpp TrialProgress.cpp)
target_include_directories(amos_sim PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(amos_sim PUBLIC amos_sim_loop amos_control amos_energetics amos_model amos_world amos_records
                      nlohmann_json::nlohmann_json)
