// Reading a file that comes from outside, with a cap on its size (issue 16, class 3).
// A multi-GB file, /dev/zero or a FIFO given as an input must be refused naming the file
// and the limit, not read until std::bad_alloc. Every reader of outside files goes through
// readFileLimited; the limits are generous for real use (docs/reliability.md).
// Header only: bridge, model, control, energetics, reports and app all use it, and they
// share no compiled library.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include "common/StopFlag.h"

namespace amos {

inline constexpr std::uint64_t kMiB = 1024ull * 1024ull;
// JSON files: experiment files, descriptions, serial data files, weights, rho1, controller
// state, electrical parameters, manifests, summaries, report inputs.
inline constexpr std::uint64_t kJsonFileLimit = 16 * kMiB;
// Line-based files: records.jsonl, robot logs, time series, trajectories and other CSVs.
inline constexpr std::uint64_t kLineFileLimit = 1024 * kMiB;

inline std::string sizeText(std::uint64_t bytes) {
  if (bytes % kMiB == 0) {
    const std::uint64_t mib = bytes / kMiB;
    return mib % 1024 == 0 ? std::to_string(mib / 1024) + " GiB" : std::to_string(mib) + " MiB";
  }
  return std::to_string(bytes) + " bytes";
}

// Thrown when a file is larger than its limit; what() names the file and the limit.
struct FileTooLarge : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline FileTooLarge fileTooLarge(const std::string& path, std::uint64_t limit) {
  return FileTooLarge(path + ": too large (more than " + sizeText(limit) + ", the limit for this file)");
}

// PATH read to its end in chunks of at most 64 KiB, each given to chunk(data, n), at most
// LIMIT bytes in all; size(bytes) is called first for a regular file. Throws
// std::runtime_error naming the file: cannot open (with errno's text), a directory, a read
// error, or FileTooLarge. A regular file is judged by its size before anything is read (a
// sparse 100 GB file is refused at once); anything else (a device, a pipe) is read up to the
// limit. A FIFO (or the pipe of a shell's <(...)) is read once, to its end, however late its
// writer comes (issue 33, class 8: it read as empty when the writer was late); the wait and
// the reading give up promptly on a stop signal (Interrupted, common/StopFlag.h).
template <class Size, class Chunk>
void readFileChunks(const std::string& path, std::uint64_t limit, Size&& size, Chunk&& chunk) {
  // O_NONBLOCK: opening a FIFO without a writer must not hang in open(2), where no signal
  // flag is looked at; the wait is in poll(2) below. Cleared for anything else.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) throw std::runtime_error(path + ": cannot open: " + std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw std::runtime_error(path + ": cannot read: " + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw std::runtime_error(path + ": cannot read: is a directory");
  const bool pipe = S_ISFIFO(st.st_mode);
  if (!pipe) {
    const int flags = ::fcntl(fd, F_GETFL);
    if (flags < 0 || ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0)
      throw std::runtime_error(path + ": cannot read: " + std::strerror(errno));
  }
  if (S_ISREG(st.st_mode)) {
    if (static_cast<std::uint64_t>(st.st_size) > limit) throw fileTooLarge(path, limit);
    size(static_cast<std::uint64_t>(st.st_size));
  }
  std::uint64_t total = 0;
  char buf[65536];
  for (std::uint64_t chunks = 0;; ++chunks) {
    if (pipe) {
      // Data or the end (POLLHUP: every writer gone, after one came); until then, wait in
      // slices that look at the stop flag. Linux reports no POLLHUP before a writer came.
      pollfd p{fd, POLLIN, 0};
      for (;;) {
        const int r = ::poll(&p, 1, 200);
        if (r > 0) break;
        if (r < 0 && errno != EINTR) throw std::runtime_error(path + ": cannot read: " + std::strerror(errno));
        throwIfStopRequested(path + ": " + (total == 0 ? "waiting for the FIFO's writer" : "reading the FIFO"));
      }
    } else if (chunks % 256 == 255) {  // every 16 MiB: a stop signal is acted on promptly
      throwIfStopRequested(path + ": reading");
    }
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR || (pipe && errno == EAGAIN)) continue;
      throw std::runtime_error(path + ": cannot read: " + std::strerror(errno));
    }
    if (n == 0) break;
    if (total + static_cast<std::uint64_t>(n) > limit) throw fileTooLarge(path, limit);
    total += static_cast<std::uint64_t>(n);
    chunk(static_cast<const char*>(buf), static_cast<std::size_t>(n));
  }
}

// The whole content of PATH, at most LIMIT bytes (readFileChunks).
inline std::string readFileLimited(const std::string& path, std::uint64_t limit) {
  std::string text;
  readFileChunks(
      path, limit, [&](std::uint64_t bytes) { text.reserve(static_cast<std::size_t>(bytes)); },
      [&](const char* data, std::size_t n) { text.append(data, n); });
  return text;
}

}  // namespace amos
