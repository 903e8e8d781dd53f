#include "bridge/SerialPort.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <ctime>

#include <fcntl.h>
#include <sys/file.h>
#include <poll.h>
#include <pty.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

namespace amos::bridge {

UniqueFd& UniqueFd::operator=(UniqueFd&& o) noexcept {
  if (this != &o) reset(o.release());
  return *this;
}

void UniqueFd::reset(int fd) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = fd;
}

namespace {

bool isHangupErrno(int e) { return e == EIO || e == ENXIO || e == ENODEV || e == EPIPE || e == ECONNRESET; }

speed_t speedOf(int baud) {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    default: return 0;
  }
}

timespec toTimespec(double s) {
  if (!(s > 0.0)) return timespec{0, 0};
  timespec ts;
  ts.tv_sec = static_cast<time_t>(std::floor(s));
  ts.tv_nsec = static_cast<long>((s - std::floor(s)) * 1e9);
  if (ts.tv_nsec >= 1000000000L) {
    ts.tv_sec += 1;
    ts.tv_nsec -= 1000000000L;
  }
  return ts;
}

double monotonicNow() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

// poll for one event, retrying on EINTR; returns revents (0 on timeout).
short waitFor(int fd, short events, double timeout_s, int* err) {
  const double end = monotonicNow() + std::max(0.0, timeout_s);
  for (;;) {
    pollfd p{fd, events, 0};
    const timespec ts = toTimespec(end - monotonicNow());
    const int r = ::ppoll(&p, 1, &ts, nullptr);
    if (r > 0) return p.revents;
    if (r == 0) return 0;
    if (errno != EINTR) {
      *err = errno;
      return -1;
    }
  }
}

}  // namespace

void SerialPort::fail(const std::string& what, int err) const {
  std::string msg = name_ + ": " + what;
  if (err) msg += ": " + std::string(std::strerror(err));
  if (err && isHangupErrno(err)) throw DisconnectedError(msg);
  throw SerialError(msg);
}

SerialPort SerialPort::open(const std::string& device, int baud) {
  SerialPort p;
  p.name_ = device;
  const speed_t speed = speedOf(baud);
  if (speed == 0) throw SerialError(device + ": unsupported baud rate " + std::to_string(baud));
  const int fd = ::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int e = errno;
    if (e == EBUSY)  // TIOCEXCL of another process
      throw SerialError(device + ": in use by another process (opened in exclusive mode); one host per robot");
    throw SerialError(device + ": cannot open: " + std::strerror(e));
  }
  p.fd_.reset(fd);
  if (!::isatty(fd)) throw SerialError(device + ": not a terminal device");
  // One host per robot (issue 33, class 5): two processes writing motor frames to one port
  // interleave them. TIOCEXCL does not stop root; a flock on the device does, whatever path
  // (a /dev/serial/by-id link) names it. Released when the descriptor closes, also on a crash.
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int e = errno;
    if (e == EWOULDBLOCK)
      throw SerialError(device + ": in use by another process (another amos robot or amos log holds its lock); one host per robot");
    throw SerialError(device + ": cannot lock: " + std::strerror(e));
  }
  ::ioctl(fd, TIOCEXCL);  // best effort: keep other programs off the robot's port

  termios t;
  if (::tcgetattr(fd, &t) != 0) p.fail("tcgetattr", errno);
  ::cfmakeraw(&t);
  t.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY | INPCK | ISTRIP | PARMRK);
  t.c_iflag |= IGNBRK;
  t.c_cflag &= ~static_cast<tcflag_t>(CSIZE | PARENB | CSTOPB | CRTSCTS | HUPCL);
  t.c_cflag |= CS8 | CREAD | CLOCAL;
  // VMIN 1 / VTIME 0 with O_NONBLOCK: read() gives EAGAIN when nothing is there and 0 only on
  // hang-up (with VMIN 0 the tty layer would return 0 for "no data" and EOF would be ambiguous).
  t.c_cc[VMIN] = 1;
  t.c_cc[VTIME] = 0;
  if (::cfsetispeed(&t, speed) != 0 || ::cfsetospeed(&t, speed) != 0) p.fail("cfsetspeed", errno);
  if (::tcsetattr(fd, TCSANOW, &t) != 0) p.fail("tcsetattr", errno);
  termios check;
  if (::tcgetattr(fd, &check) != 0) p.fail("tcgetattr", errno);
  if ((check.c_cflag & CSIZE) != CS8 || (check.c_cflag & PARENB) || (check.c_lflag & (ICANON | ECHO)))
    throw SerialError(device + ": the driver did not accept raw 8N1");
  ::tcflush(fd, TCIOFLUSH);
  return p;
}

SerialPort SerialPort::adopt(UniqueFd fd, std::string name) {
  SerialPort p;
  p.fd_ = std::move(fd);
  p.name_ = std::move(name);
  if (!p.fd_.valid()) throw SerialError(p.name_ + ": invalid descriptor");
  const int fl = ::fcntl(p.fd_.get(), F_GETFL);
  if (fl < 0 || ::fcntl(p.fd_.get(), F_SETFL, fl | O_NONBLOCK) < 0) p.fail("fcntl O_NONBLOCK", errno);
  return p;
}

std::size_t SerialPort::readSome(std::uint8_t* buf, std::size_t max, double timeout_s) {
  if (!isOpen()) throw SerialError(name_ + ": port is closed");
  if (max == 0) return 0;
  int err = 0;
  const short ev = waitFor(fd_.get(), POLLIN, timeout_s, &err);
  if (ev < 0) fail("poll", err);
  if (ev == 0) return 0;
  if (ev & POLLNVAL) fail("descriptor not open", 0);
  // POLLIN, POLLHUP or POLLERR: read tells which (data first, then EOF / EIO).
  for (;;) {
    const ssize_t r = ::read(fd_.get(), buf, max);
    if (r > 0) return static_cast<std::size_t>(r);
    if (r == 0) throw DisconnectedError(name_ + ": end of file (the other side closed)");
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) {
      if (ev & (POLLHUP | POLLERR)) throw DisconnectedError(name_ + ": hang-up");
      return 0;
    }
    fail("read", errno);
  }
}

void SerialPort::writeAll(const std::uint8_t* data, std::size_t n, double timeout_s) {
  if (!isOpen()) throw SerialError(name_ + ": port is closed");
  const double end = monotonicNow() + timeout_s;
  std::size_t done = 0;
  while (done < n) {
    const ssize_t w = ::write(fd_.get(), data + done, n - done);
    if (w > 0) {
      done += static_cast<std::size_t>(w);
      continue;
    }
    if (w < 0 && errno == EINTR) continue;
    if (w < 0 && errno != EAGAIN && errno != EWOULDBLOCK) fail("write", errno);
    const double left = end - monotonicNow();
    if (left <= 0) throw SerialError(name_ + ": write timed out after " + std::to_string(done) + " of " +
                                     std::to_string(n) + " bytes");
    int err = 0;
    const short ev = waitFor(fd_.get(), POLLOUT, left, &err);
    if (ev < 0) fail("poll", err);
    if (ev & (POLLHUP | POLLERR)) throw DisconnectedError(name_ + ": hang-up while writing");
    if (ev & POLLNVAL) fail("descriptor not open", 0);
  }
}

std::size_t SerialPort::discardInput() {
  if (!isOpen()) throw SerialError(name_ + ": port is closed");
  std::uint8_t tmp[256];
  std::size_t total = 0;
  for (;;) {
    const ssize_t r = ::read(fd_.get(), tmp, sizeof(tmp));
    if (r > 0) {
      total += static_cast<std::size_t>(r);
      continue;
    }
    if (r == 0) throw DisconnectedError(name_ + ": end of file (the other side closed)");
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) return total;
    fail("read", errno);
  }
}

void SerialPort::drain() {
  if (isOpen() && ::isatty(fd_.get())) {
    while (::tcdrain(fd_.get()) != 0) {
      if (errno == EINTR) continue;
      fail("tcdrain", errno);
    }
  }
}

Pty::Pty() {
  int m = -1, s = -1;
  if (::openpty(&m, &s, nullptr, nullptr, nullptr) != 0) {
    const int e = errno;
    // ENODEV/ENOENT: /dev/ptmx has no devpts instance behind it, or there is no /dev/ptmx.
    const bool none = e == ENODEV || e == ENOENT;
    throw SerialError(std::string("openpty: ") + std::strerror(e) +
                      (none ? " (no pseudo-terminals here: devpts must be mounted on /dev/pts)" : ""));
  }
  master_.reset(m);
  slave_.reset(s);
  ::fcntl(m, F_SETFD, FD_CLOEXEC);
  ::fcntl(s, F_SETFD, FD_CLOEXEC);
  termios t;
  if (::tcgetattr(s, &t) != 0 || (::cfmakeraw(&t), ::tcsetattr(s, TCSANOW, &t)) != 0) {
    const int e = errno;
    throw SerialError(std::string("pty raw mode: ") + std::strerror(e));
  }
  char name[256];
  if (::ttyname_r(s, name, sizeof(name)) != 0) throw SerialError("ttyname_r on the pty slave failed");
  slave_path_ = name;
  const int fl = ::fcntl(m, F_GETFL);
  ::fcntl(m, F_SETFL, fl | O_NONBLOCK);
}

std::string ptyUnavailable() {
  try {
    Pty probe;
  } catch (const SerialError& e) {
    return e.what();
  }
  return "";
}

}  // namespace amos::bridge
