// A directory that is complete or absent: built under a temporary name beside its final
// path (FINAL.tmp-XXXXXX) and renamed onto it at the end (rename(2) is atomic, and replaces
// an empty directory). A process killed or out of space midway leaves the final path as it
// was (absent or empty) and a temporary, which the next staging of that path removes.
#pragma once

#include <stdexcept>
#include <string>

namespace amos::records {

class StagedDir {
 public:
  struct Busy : std::runtime_error {
    using std::runtime_error::runtime_error;
  };
  // Refuses a final path that exists and is not an empty directory (std::runtime_error
  // naming it and its first entries; `what` says what it would hold). Creates it (empty) and
  // holds flock on it, so one process stages it at a time (Busy); then removes temporaries
  // of earlier, killed, stagings and makes its own.
  StagedDir(const std::string& final_path, const std::string& what);
  ~StagedDir();  // the temporary is removed unless committed
  StagedDir(const StagedDir&) = delete;
  StagedDir& operator=(const StagedDir&) = delete;
  const std::string& path() const { return tmp_; }  // where to write
  // Renames the temporary onto the final path (mode 0755); throws WriteError naming both.
  void commit();

 private:
  std::string final_, tmp_;
  int lock_fd_ = -1;
  bool committed_ = false;
};

}  // namespace amos::records
