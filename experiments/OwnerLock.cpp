#include "experiments/OwnerLock.h"

#include <fcntl.h>
#include <sys/file.h>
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

OwnerLock::OwnerLock(const std::string& lock_path, const std::string& what) {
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
  std::ostringstream who;
  who << "pid " << ::getpid() << " on " << hostName() << " since " << utcNow() << " (" << commandLine() << ")\n";
  const std::string text = who.str();
  // Best effort: the lock itself is the flock; the text is only for the message.
  if (::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, text.data(), text.size(), 0) < 0) {
  }
}

OwnerLock::~OwnerLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace amos::app
