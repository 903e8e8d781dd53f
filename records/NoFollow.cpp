#include "records/NoFollow.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "records/FileSystem.h"

namespace amos::records {

LinkRefused::LinkRefused(const std::string& path)
    : WriteError(path + ": is a symbolic link; amos does not write through links (the output would go wherever it "
                        "points): remove it, or use another directory") {}

void refuseLink(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode)) throw LinkRefused(path);
}

int openNoFollow(const std::string& path, int flags, mode_t mode, bool fifo_ok) {
  // Opened for writing with O_NONBLOCK: a FIFO without a reader fails at once (ENXIO)
  // instead of blocking in open(2) for ever (issue 33, class 8).
  const bool writing = (flags & (O_WRONLY | O_RDWR)) != 0;
  const int fd = ::open(path.c_str(), flags | O_NOFOLLOW | O_CLOEXEC | (writing ? O_NONBLOCK : 0), mode);
  if (fd < 0 && errno == ELOOP) throw LinkRefused(path);
  if (fd < 0 && errno == ENXIO)
    throw WriteError(path + ": a FIFO with no reader" +
                     std::string(fifo_ok ? " (start its reader first, or give a regular file)" : "; amos writes a regular file here: remove it"));
  if (fd < 0 || !writing) return fd;
  struct stat st {};
  if (::fstat(fd, &st) == 0 && (S_ISFIFO(st.st_mode) || S_ISSOCK(st.st_mode)) && !fifo_ok) {
    ::close(fd);
    throw WriteError(path + ": is a FIFO, not a regular file; amos writes a regular file here (it appends, cuts back or "
                            "renames it): remove it, or use another path");
  }
  if (!(flags & O_NONBLOCK)) {
    const int fl = ::fcntl(fd, F_GETFL);
    if (fl >= 0) ::fcntl(fd, F_SETFL, fl & ~O_NONBLOCK);
  }
  return fd;
}

void openOutput(std::ofstream& s, const std::string& path, std::ios::openmode mode) {
  // Created (or truncated) here without following a link; the stream then opens the regular
  // file now there (the directory is the process's own: OwnerLock, or the user's).
  const bool append = (mode & std::ios::app) != 0;
  const int fd = openNoFollow(path, O_WRONLY | O_CREAT | (append ? O_APPEND : O_TRUNC));
  if (fd < 0) throw std::runtime_error(path + ": cannot open for writing: " + std::strerror(errno));
  ::close(fd);
  s.open(path, mode);
  if (!s) throw std::runtime_error(path + ": cannot open for writing: " + std::strerror(errno));
}

void makeDirectoriesInside(const std::string& root, const std::string& rel) {
  makeDirectories(root);
  std::string path = root;
  size_t start = 0;
  while (start <= rel.size()) {
    const size_t slash = rel.find('/', start);
    const std::string part = rel.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
    start = slash == std::string::npos ? rel.size() + 1 : slash + 1;
    if (part.empty() || part == ".") continue;
    if (part == "..") throw std::runtime_error(root + "/" + rel + ": leaves " + root);
    path += "/" + part;
    if (::mkdir(path.c_str(), 0755) != 0 && errno != EEXIST)
      throw std::runtime_error(path + ": cannot create directory: " + std::strerror(errno));
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0) throw std::runtime_error(path + ": " + std::strerror(errno));
    if (S_ISLNK(st.st_mode)) throw LinkRefused(path);
    if (!S_ISDIR(st.st_mode)) throw std::runtime_error(path + ": not a directory");
  }
}

}  // namespace amos::records
