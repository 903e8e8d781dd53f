# amos_energetics: the electrical side of the robot (servo current, bus, current sensor,
# energy and specific resistance). Plain C++17 + SUNDIALS CVODE + nlohmann_json; no Simbody.
#
# A shared library with SUNDIALS linked in statically and its symbols hidden
# (--exclude-libs): Simbody's libSimTKmath bundles an old SUNDIALS and exports its N_V*
# functions, so in a program that links both (amos) our N_VNew_Serial etc. would bind to
# Simbody's old ABI and CVODE would reject the vectors ("cannot allocate band linear
# solver") or worse. Hidden static copies bind inside this library, whatever the link order.
add_library(amos_energetics SHARED
  ServoElectrical.cpp
  CurrentSensor.cpp
  ServoBus.cpp
  ExactWinding.cpp
  EnergyAccumulator.cpp
  PhaseEnergy.cpp
  Replay.cpp)
target_include_directories(amos_energetics PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(amos_energetics
  PUBLIC amos_robot nlohmann_json::nlohmann_json
  PRIVATE amos_common
  PRIVATE SUNDIALS::cvode_static SUNDIALS::nvecserial_static
          SUNDIALS::sunlinsolband_static SUNDIALS::sunmatrixband_static)
target_link_options(amos_energetics PRIVATE -Wl,--exclude-libs,ALL)
