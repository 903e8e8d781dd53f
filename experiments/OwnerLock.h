// One process owns a results directory, a trial output directory or an emulator link:
// flock(2) on a lock file beside what it guards. The file holds the holder's pid, host,
// start time and command line, for the refusal message of a second process. The lock
// goes with the process (also on SIGKILL, which leaves the file behind). A holder that ends
// normally unlinks the file while it still holds the lock; a process that opened it just
// before, and locks it just after, then holds an unlinked file: so a lock counts only while
// the path still names the file locked (else open and lock again).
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
  ~OwnerLock();  // unlinks the file if the path still names it, then releases the lock
  OwnerLock(const OwnerLock&) = delete;
  OwnerLock& operator=(const OwnerLock&) = delete;

 private:
  std::string path_;
  int fd_ = -1;
};

// Whether path names (without following a link) the very file open on fd.
bool namesOpenFile(const std::string& path, int fd);

}  // namespace amos::app
