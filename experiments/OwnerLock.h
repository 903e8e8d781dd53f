// One process owns a results directory, a trial output directory or an emulator link:
// flock(2) on a lock file beside what it guards. The file holds the holder's pid, host,
// start time and command line, for the refusal message of a second process. The lock
// goes with the process (also on SIGKILL); the file stays (removing it would race).
#pragma once

#include <stdexcept>
#include <string>

namespace amos::app {

class OwnerLock {
 public:
  struct Busy : std::runtime_error {
    using std::runtime_error::runtime_error;
  };
  // Takes the lock on lock_path (created if absent) or throws Busy: "WHAT is in use by pid
  // N on HOST since T (COMMAND)". Other failures: std::runtime_error naming the file.
  OwnerLock(const std::string& lock_path, const std::string& what);
  ~OwnerLock();
  OwnerLock(const OwnerLock&) = delete;
  OwnerLock& operator=(const OwnerLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace amos::app
