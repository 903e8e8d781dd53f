# amos_bridge: serial link to the real AMOS II (protocol, framing, termios port, pty,
# SerialRobot, robot-side responder for the emulator, current logger and the reader of its
# log, RobotLog). No Simbody.
add_library(amos_bridge
  Config.cpp
  Codec.cpp
  Framer.cpp
  SerialPort.cpp
  SerialRobot.cpp
  Responder.cpp
  CurrentLogger.cpp
  RobotLog.cpp)
target_include_directories(amos_bridge PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(amos_bridge
  PUBLIC amos_robot Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json util amos_common amos_records)
