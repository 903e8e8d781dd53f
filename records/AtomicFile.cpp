#include "records/AtomicFile.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "records/NoFollow.h"

namespace amos::records {

std::string tempNameFor(const std::string& path) {
  static std::atomic<unsigned long> counter{0};
  return path + ".tmp" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

void writeFileAtomic(const std::string& path, const std::string& content) {
  // The rename would replace a link with the file, but a link where an output goes was put
  // there by someone meaning it to be followed: refused, like every output (NoFollow.h).
  refuseLink(path);
  const std::string tmp = tempNameFor(path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) throw WriteError(path + ": cannot write (" + tmp + "): " + std::strerror(errno));
  auto fail = [&](const char* what, int err) {
    if (fd >= 0) ::close(fd);
    std::remove(tmp.c_str());
    return WriteError(path + ": " + what + ": " + std::strerror(err));
  };
  size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw fail("write failed", n < 0 ? errno : ENOSPC);
    done += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0 && errno != EINVAL) throw fail("fsync failed", errno);
  const int rc = ::close(fd);
  if (rc != 0) {
    const int err = errno;
    std::remove(tmp.c_str());
    throw WriteError(path + ": write failed (close): " + std::strerror(err));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(tmp.c_str());
    throw WriteError(path + ": cannot rename temporary file into place: " + std::strerror(err));
  }
}

PartFile::PartFile(const std::string& path) : path_(path) {
  refuseLink(path);  // refused now, not after the work that commit() would rename onto it
  openOutput(out_, path + ".part");
}

void PartFile::commit() {
  out_.flush();
  if (!out_) throw WriteError(path_ + ".part: write failed (disk full?)");
  out_.close();
  if (!out_) throw WriteError(path_ + ".part: write failed (close)");
  if (std::rename((path_ + ".part").c_str(), path_.c_str()) != 0)
    throw WriteError(path_ + ": cannot rename .part file into place: " + std::strerror(errno));
}

}  // namespace amos::records
