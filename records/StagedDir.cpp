#include "records/StagedDir.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <vector>

#include "records/AtomicFile.h"
#include "records/FileSystem.h"

namespace amos::records {
namespace fs = std::filesystem;

namespace {

// "FINAL.tmp-" + 6 characters of mkdtemp.
bool isTemporaryOf(const std::string& entry, const std::string& base) {
  return entry.size() == base.size() + 11 && entry.compare(0, base.size() + 5, base + ".tmp-") == 0;
}

void refuseNonEmpty(const std::string& path, const std::string& what) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return;
  if (!S_ISDIR(st.st_mode))
    throw std::runtime_error(path + " exists and is not a directory; give a new or empty directory for " + what);
  const std::vector<std::string> entries = directoryEntries(path);
  if (entries.empty()) return;
  std::string names;
  for (size_t i = 0; i < entries.size() && i < 3; ++i) names += (i ? ", " : "") + entries[i];
  if (entries.size() > 3) names += " and " + std::to_string(entries.size() - 3) + " more";
  throw std::runtime_error(path + " is not empty (it holds " + names + "); give a new or empty directory for " + what);
}

}  // namespace

StagedDir::StagedDir(const std::string& final_path, const std::string& what) : final_(final_path) {
  while (final_.size() > 1 && final_.back() == '/') final_.pop_back();  // "dir/" -> "dir"
  refuseNonEmpty(final_, what);
  const fs::path p(final_);
  const std::string parent = p.has_parent_path() ? p.parent_path().string() : ".";
  const std::string base = p.filename().string();
  makeDirectories(parent);
  if (::mkdir(final_.c_str(), 0755) != 0 && errno != EEXIST)
    throw std::runtime_error(final_ + ": cannot create directory: " + std::strerror(errno));
  lock_fd_ = ::open(final_.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (lock_fd_ < 0) throw std::runtime_error(final_ + ": cannot open: " + std::strerror(errno));
  while (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    if (errno == EINTR) continue;
    const int err = errno;
    ::close(lock_fd_);
    lock_fd_ = -1;
    if (err != EWOULDBLOCK) throw std::runtime_error(final_ + ": cannot lock: " + std::strerror(err));
    throw Busy(final_ + " is being written by another process (" + what + "); wait for it to finish");
  }
  // Under the lock: filled meanwhile by another process, or by one that held it before us.
  try {
    refuseNonEmpty(final_, what);
  } catch (...) {
    ::close(lock_fd_);
    throw;
  }
  // A staging of this path killed midway left its temporary; none is in use (the lock).
  std::error_code ec;
  for (const std::string& e : directoryEntries(parent))
    if (isTemporaryOf(e, base)) fs::remove_all(parent + "/" + e, ec);
  std::string tmpl = final_ + ".tmp-XXXXXX";
  if (!::mkdtemp(tmpl.data())) {
    const int err = errno;
    ::close(lock_fd_);
    throw std::runtime_error(tmpl + ": cannot create: " + std::strerror(err));
  }
  tmp_ = tmpl;
}

StagedDir::~StagedDir() {
  std::error_code ec;
  try {  // remove_all allocates; out of memory here leaves the temporary to the next merge
    if (!committed_ && !tmp_.empty()) fs::remove_all(tmp_, ec);
  } catch (...) {
  }
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

void StagedDir::commit() {
  if (::chmod(tmp_.c_str(), 0755) != 0 || ::rename(tmp_.c_str(), final_.c_str()) != 0)
    throw WriteError(final_ + ": cannot move " + tmp_ + " into place: " + std::strerror(errno));
  committed_ = true;
}

}  // namespace amos::records
