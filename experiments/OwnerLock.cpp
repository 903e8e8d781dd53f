#include "experiments/OwnerLock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "experiments/ResultsStore.h"
#include "records/NoFollow.h"

namespace amos::app {
namespace {

std::string commandLine() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (char& c : all)
    if (c == '\0') c = ' ';
  while (!all.empty() && all.back() == ' ') all.pop_back();
  return all;
}

std::string hostName() {
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  return host;
}

}  // namespace

bool namesOpenFile(const std::string& path, int fd) {
  struct stat named {}, open {};
  return ::lstat(path.c_str(), &named) == 0 && ::fstat(fd, &open) == 0 && named.st_dev == open.st_dev &&
         named.st_ino == open.st_ino;
}

OwnerLock::OwnerLock(const std::string& lock_path, const std::string& what) : path_(lock_path) {
  // A holder unlinks the file as it ends; a lock taken on the unlinked file is let go and
  // taken again on the file now at the path (a few rounds at most, each an exit racing us).
  for (int round = 0;; ++round) {
    // Not through a link: the holder's text would overwrite whatever file it points to.
    fd_ = records::openNoFollow(lock_path, O_RDWR | O_CREAT);
    if (fd_ < 0) throw std::runtime_error(lock_path + ": cannot open the lock file: " + std::strerror(errno));
    while (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      std::string holder;
      char buf[4096];
      const ssize_t n = ::pread(fd_, buf, sizeof buf - 1, 0);
      if (n > 0) holder.assign(buf, static_cast<size_t>(n));
      while (!holder.empty() && (holder.back() == '\n' || holder.back() == '\0')) holder.pop_back();
      ::close(fd_);
      fd_ = -1;
      if (err != EWOULDBLOCK) throw std::runtime_error(lock_path + ": cannot lock: " + std::strerror(err));
      throw Busy(what + " is in use by " + (holder.empty() ? "another process" : holder) + " (lock " + lock_path +
                 "); wait for it to finish or stop it");
    }
    if (namesOpenFile(lock_path, fd_)) break;
    ::close(fd_);
    fd_ = -1;
    if (round == 100) throw std::runtime_error(lock_path + ": the lock file keeps being replaced");
  }
  std::ostringstream who;
  who << "pid " << ::getpid() << " on " << hostName() << " since " << utcNow() << " (" << commandLine() << ")\n";
  const std::string text = who.str();
  // Best effort: the lock itself is the flock; the text is only for the message.
  if (::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, text.data(), text.size(), 0) < 0) {
  }
}

OwnerLock::~OwnerLock() {
  if (fd_ < 0) return;
  // Still locked here, so no one else holds this file; one who opened it meanwhile finds
  // the path gone or naming another file once it gets the lock, and starts over.
  if (namesOpenFile(path_, fd_)) ::unlink(path_.c_str());
  ::close(fd_);
}

}  // namespace amos::app
