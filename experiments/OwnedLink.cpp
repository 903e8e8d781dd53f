#include "experiments/OwnedLink.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string_view>

namespace amos::app {
namespace {

// Checked before the lock file is made beside it.
const std::string& checkedPath(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0 && !S_ISLNK(st.st_mode))
    throw std::runtime_error(path + ": exists and is not a symbolic link; not replacing it");
  return path;
}

}  // namespace

OwnedLink::OwnedLink(const std::string& path, const std::string& target)
    : path_(path), target_(target), lock_(checkedPath(path) + ".lock", "--link " + path) {
  struct stat st {};
  if (::lstat(path_.c_str(), &st) == 0) {
    if (!S_ISLNK(st.st_mode)) throw std::runtime_error(path_ + ": exists and is not a symbolic link; not replacing it");
    ::unlink(path_.c_str());  // stale: the emulator that made it no longer holds the lock
  }
  if (::symlink(target_.c_str(), path_.c_str()) != 0)
    throw std::runtime_error(path_ + ": cannot create symbolic link: " + std::strerror(errno));
  if (::lstat(path_.c_str(), &st) == 0) dev_ = st.st_dev, ino_ = st.st_ino;
  made_ = true;
}

OwnedLink::~OwnedLink() { remove(); }

void OwnedLink::remove() {
  if (!made_) return;
  made_ = false;
  struct stat st {};
  if (::lstat(path_.c_str(), &st) != 0 || !S_ISLNK(st.st_mode) || st.st_dev != dev_ || st.st_ino != ino_) return;
  char buf[4096];
  const ssize_t n = ::readlink(path_.c_str(), buf, sizeof buf - 1);
  if (n < 0 || std::string_view(buf, static_cast<size_t>(n)) != target_) return;  // no allocation: runs in the destructor
  ::unlink(path_.c_str());
}

}  // namespace amos::app
