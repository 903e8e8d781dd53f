# amos_energetics: the electrical side of the robot (servo current, bus, current sensor,
# energy and specific resistance). Plain C++17 + SUNDIALS CVODE + nlohmann_json; no Simbody.
add_library(amos_energetics
  ServoElectrical.cpp
  CurrentSensor.cpp
  ServoBus.cpp
  EnergyAccumulator.cpp
  Replay.cpp)
target_include_directories(amos_energetics PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(amos_energetics
  PUBLIC amos_robot nlohmann_json::nlohmann_json
  PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
          SUNDIALS::sunlinsolband_shared SUNDIALS::sunmatrixband_shared)
target_compile_definitions(amos_energetics PRIVATE
  AMOS_ENERGETICS_DEFAULT_PARAMS="${AMOS_DATA_DIR}/servo_electrical.json")
