#include <gtest/gtest.h>

#include <chrono>
#include <unistd.h>

#include "bridge/SerialPort.h"
#include "tests/bridge/PtySkip.h"

using namespace amos::bridge;

namespace {
double seconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}
}  // namespace

TEST(SerialPort, OpenErrorsAreClear) {
  try {
    SerialPort::open("/dev/does-not-exist-amos");
    FAIL();
  } catch (const SerialError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/does-not-exist-amos"), std::string::npos);
  }
  EXPECT_THROW(SerialPort::open("/dev/null"), SerialError);  // not a terminal
  AMOS_SKIP_WITHOUT_PTY();  // the rest needs one
  Pty pty;
  EXPECT_THROW(SerialPort::open(pty.slavePath(), 12345), SerialError);
}

// Issue 33, class 5: one host per port. The second open (as root too, which TIOCEXCL does not
// stop; by another path to the same device too) is refused while the first holds it.
TEST(SerialPort, ASecondOpenOfTheSamePortIsRefusedWhileTheFirstHoldsIt) {
  AMOS_SKIP_WITHOUT_PTY();
  Pty pty;
  const std::string link = ::testing::TempDir() + "amos_port_link";
  ::unlink(link.c_str());
  ASSERT_EQ(::symlink(pty.slavePath().c_str(), link.c_str()), 0);
  {
    SerialPort first = SerialPort::open(pty.slavePath());
    for (const std::string& path : {pty.slavePath(), link}) {
      try {
        SerialPort second = SerialPort::open(path);
        ADD_FAILURE() << path << " opened twice";
      } catch (const SerialError& e) {
        EXPECT_NE(std::string(e.what()).find(path + ": in use by another process"), std::string::npos) << e.what();
      }
    }
  }
  EXPECT_NO_THROW(SerialPort::open(link));  // released with the first
  ::unlink(link.c_str());
}

TEST(SerialPort, RawBytesBothWaysOverAPty) {
  AMOS_SKIP_WITHOUT_PTY();
  Pty pty;
  SerialPort port = SerialPort::open(pty.slavePath(), 57600);
  // Every byte value, including the ones a cooked tty would translate (CR, ^C, ^S, 0xFF).
  std::uint8_t all[256];
  for (int i = 0; i < 256; ++i) all[i] = static_cast<std::uint8_t>(i);
  ASSERT_EQ(::write(pty.masterFd(), all, sizeof(all)), 256);
  std::uint8_t got[256];
  size_t n = 0;
  const double end = seconds() + 2.0;
  while (n < 256 && seconds() < end) n += port.readSome(got + n, sizeof(got) - n, 0.1);
  ASSERT_EQ(n, 256u);
  for (int i = 0; i < 256; ++i) EXPECT_EQ(got[i], i);

  port.writeAll(all, sizeof(all), 1.0);
  n = 0;
  while (n < 256 && seconds() < end) {
    const ssize_t r = ::read(pty.masterFd(), got + n, sizeof(got) - n);
    if (r > 0) n += static_cast<size_t>(r);
    else ::usleep(1000);
  }
  ASSERT_EQ(n, 256u);
  for (int i = 0; i < 256; ++i) EXPECT_EQ(got[i], i);  // no echo, no translation

  // discardInput drops what is waiting.
  ASSERT_EQ(::write(pty.masterFd(), all, 40), 40);
  ::usleep(20000);
  EXPECT_EQ(port.discardInput(), 40u);
  EXPECT_EQ(port.discardInput(), 0u);
}

TEST(SerialPort, ReadTimesOut) {
  AMOS_SKIP_WITHOUT_PTY();
  Pty pty;
  SerialPort port = SerialPort::open(pty.slavePath());
  std::uint8_t b[8];
  const double t0 = seconds();
  EXPECT_EQ(port.readSome(b, sizeof(b), 0.05), 0u);
  const double dt = seconds() - t0;
  EXPECT_GE(dt, 0.045);
  EXPECT_LT(dt, 1.0);
}

TEST(SerialPort, ClosingTheOtherSideIsADisconnect) {
  AMOS_SKIP_WITHOUT_PTY();
  Pty pty;
  SerialPort port = SerialPort::open(pty.slavePath());
  UniqueFd master = pty.takeMaster();
  master.reset();  // the "robot" goes away
  std::uint8_t b[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_THROW(port.readSome(b, sizeof(b), 0.5), DisconnectedError);
  EXPECT_THROW(port.writeAll(b, sizeof(b), 0.5), DisconnectedError);
  EXPECT_THROW(port.discardInput(), DisconnectedError);
}

// The check the pty tests skip on: empty exactly when a Pty opens, else Pty's own message.
TEST(PtyUnavailable, SaysWhyExactlyWhenNoPtyOpens) {
  std::string failure;
  try {
    Pty probe;
  } catch (const SerialError& e) {
    failure = e.what();
  }
  EXPECT_EQ(ptyUnavailable(), failure);
  if (!failure.empty()) {
    EXPECT_EQ(failure.rfind("openpty: ", 0), 0u) << failure;
  }
}
