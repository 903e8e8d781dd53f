// Files that are either complete or absent: written to a temporary beside the target
// and renamed into place (rename is atomic on POSIX file systems).
#pragma once

#include <fstream>
#include <string>

namespace amos::app {

void writeFileAtomic(const std::string& path, const std::string& content);

// A stream to `path + ".part"` that becomes `path` on commit(); an uncommitted file is
// left as .part (never mistaken for a finished one).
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

}  // namespace amos::app
