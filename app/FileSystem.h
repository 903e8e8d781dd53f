#pragma once

#include <string>

namespace amos::app {

// mkdir -p; throws std::runtime_error naming the directory.
void makeDirectories(const std::string& dir);

}  // namespace amos::app
