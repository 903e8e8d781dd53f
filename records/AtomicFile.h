// Files that are either complete or absent: written to a temporary beside the target
// and renamed into place (rename is atomic on POSIX file systems).
#pragma once

#include <fstream>
#include <stdexcept>
#include <string>

namespace amos::records {

// A write that did not reach the disk (ENOSPC, EIO, EFBIG, ...): what was being written is
// not there (cut back or removed), and the command must stop rather than go on.
struct WriteError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// "PATH.tmp<pid>-<n>": unique per process and call, so two processes (or two writers in
// one) never share a temporary.
std::string tempNameFor(const std::string& path);

// Writes, fsyncs and renames a temporary into place; on any failure the temporary is
// removed and WriteError names the file and the errno text. A path that is a symbolic link
// is refused (LinkRefused, records/NoFollow.h).
void writeFileAtomic(const std::string& path, const std::string& content);

// A stream to `path + ".part"` (opened without following a link; either name a link is
// refused) that becomes `path` on commit(); an uncommitted file is
// left as .part (never mistaken for a finished one). The output directory is owned by one
// process (OwnerLock), so the .part name needs no pid.
class PartFile {
 public:
  explicit PartFile(const std::string& path);
  std::ofstream& out() { return out_; }
  void commit();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ofstream out_;
};

}  // namespace amos::records
