#pragma once

#include <fstream>
#include <sstream>
#include <string>

#include "bridge/Config.h"

namespace amos::bridge::test {

inline const SerialConfig& defaultConfig() {
  static const SerialConfig c = loadSerialConfig(AMOS_BRIDGE_TEST_CONFIG);
  return c;
}

inline std::string defaultConfigText() {
  std::ifstream in(AMOS_BRIDGE_TEST_CONFIG);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace amos::bridge::test
