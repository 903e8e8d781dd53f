# amos_control: the neural control architecture (plain C++17 + Eigen; no Simbody).
add_library(amos_control
  Bjc.cpp
  Controller.cpp
  Cpg.cpp
  CpgRhythm.cpp
  CpgPostprocessing.cpp
  ElevatorReflex.cpp
  IcoLearning.cpp
  MotorDelays.cpp
  MotorMapping.cpp
  MotorNeurons.cpp
  ObstacleAvoidance.cpp
  Preprocessing.cpp
  Psn.cpp
  SearchingReflex.cpp
  Sensors.cpp
  StateIO.cpp
  Vrn.cpp)
target_link_libraries(amos_control PUBLIC amos_robot Eigen3::Eigen
                      PRIVATE amos_world amos_records nlohmann_json::nlohmann_json)
target_compile_features(amos_control PUBLIC cxx_std_17)
