// The symbolic link of `amos emulate --link PATH` to its pty: owned by one emulator at a
// time (OwnerLock on PATH.lock), and removed at the end only while it is still the link
// this emulator made (same inode and target), never one that replaced it.
#pragma once

#include <sys/types.h>

#include <string>

#include "experiments/OwnerLock.h"

namespace amos::app {

class OwnedLink {
 public:
  // Refuses a PATH that is not a symbolic link, and a PATH owned by a live emulator
  // (OwnerLock::Busy naming it); replaces a stale link (its emulator is gone).
  OwnedLink(const std::string& path, const std::string& target);
  ~OwnedLink();  // remove()
  OwnedLink(const OwnedLink&) = delete;
  OwnedLink& operator=(const OwnedLink&) = delete;
  void remove();

 private:
  std::string path_, target_;
  OwnerLock lock_;
  dev_t dev_ = 0;
  ino_t ino_ = 0;
  bool made_ = false;
};

}  // namespace amos::app
