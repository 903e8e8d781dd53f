// POSIX serial port (termios) and a pseudo-terminal pair for tests and the emulator.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace amos::bridge {

// Any failure of the port (open, configure, I/O).
class SerialError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
// The other end is gone: EOF, EIO, ENXIO, ENODEV or a hang-up (USB cable pulled, pty closed).
class DisconnectedError : public SerialError {
 public:
  using SerialError::SerialError;
};

// Owns one file descriptor; closes it on destruction.
class UniqueFd {
 public:
  UniqueFd() = default;
  explicit UniqueFd(int fd) : fd_(fd) {}
  UniqueFd(UniqueFd&& o) noexcept : fd_(o.release()) {}
  UniqueFd& operator=(UniqueFd&& o) noexcept;
  UniqueFd(const UniqueFd&) = delete;
  UniqueFd& operator=(const UniqueFd&) = delete;
  ~UniqueFd() { reset(); }
  int get() const { return fd_; }
  bool valid() const { return fd_ >= 0; }
  int release() {
    const int f = fd_;
    fd_ = -1;
    return f;
  }
  void reset(int fd = -1);

 private:
  int fd_ = -1;
};

class SerialPort {
 public:
  // Opens a tty device: raw, 8N1, no flow control (neither RTS/CTS nor XON/XOFF), CLOCAL,
  // non-blocking (all waits go through poll), exclusive (TIOCEXCL), buffers flushed.
  static SerialPort open(const std::string& device, int baud = 57600);
  // Wraps an already open descriptor (e.g. a pty master) without touching its termios.
  static SerialPort adopt(UniqueFd fd, std::string name);

  SerialPort() = default;
  SerialPort(SerialPort&&) noexcept = default;
  SerialPort& operator=(SerialPort&&) noexcept = default;

  // Waits up to timeout_s for data, then reads what is there (at most max bytes).
  // Returns 0 on timeout. Throws DisconnectedError on EOF / hang-up, SerialError otherwise.
  std::size_t readSome(std::uint8_t* buf, std::size_t max, double timeout_s);
  // Writes every byte or throws (SerialError on timeout, DisconnectedError on hang-up).
  void writeAll(const std::uint8_t* data, std::size_t n, double timeout_s);
  // Reads and throws away everything already waiting; returns how many bytes.
  std::size_t discardInput();
  // Blocks until everything written has left (tcdrain); no-op for non-ttys.
  void drain();

  bool isOpen() const { return fd_.valid(); }
  int fd() const { return fd_.get(); }
  const std::string& name() const { return name_; }
  void close() { fd_.reset(); }

 private:
  [[noreturn]] void fail(const std::string& what, int err) const;
  UniqueFd fd_;
  std::string name_;
};

// A pseudo-terminal pair (openpty) with the slave already in raw mode. The slave's path can
// be opened with SerialPort::open like a real device. The Pty keeps its own slave descriptor
// open so the master does not see hang-ups while the host side (re)opens the path; closing
// the master makes every slave reader/writer get DisconnectedError.
// Throws SerialError "openpty: REASON" (with a hint when there are no pseudo-terminals at
// all: a chroot or container without devpts on /dev/pts).
class Pty {
 public:
  Pty();
  const std::string& slavePath() const { return slave_path_; }
  int masterFd() const { return master_.get(); }
  UniqueFd takeMaster() { return std::move(master_); }
  void closeSlave() { slave_.reset(); }

 private:
  UniqueFd master_, slave_;
  std::string slave_path_;
};

// Empty when a pseudo-terminal can be opened here now, else why not (Pty's message): amos
// emulate and the tests that run it need one.
std::string ptyUnavailable();

}  // namespace amos::bridge
