// The flag a stop signal sets (SIGINT, SIGTERM, SIGHUP: app's StopSignals), visible to the
// readers below app/: a read that can take long (a FIFO whose writer is late, a records file
// of hundreds of MB) looks at it and gives up promptly with Interrupted instead of going on
// until it ends (issue 33, classes 8 and 9). Header only, like ReadFile.h.
#pragma once

#include <atomic>
#include <stdexcept>
#include <string>

namespace amos {

inline std::atomic<bool>& stopRequested() {
  static std::atomic<bool> flag{false};
  return flag;
}

// A read given up for a stop signal; the command exits as stopped by it (128 + signal).
struct Interrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline void throwIfStopRequested(const std::string& what) {
  if (stopRequested().load(std::memory_order_relaxed)) throw Interrupted(what);
}

}  // namespace amos
