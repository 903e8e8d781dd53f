// Tests that need a pseudo-terminal (a Pty, amos emulate) skip where there is none, with the
// reason, instead of failing: a chroot or container without devpts on /dev/pts.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "bridge/SerialPort.h"

#define AMOS_SKIP_WITHOUT_PTY()                                                          \
  do {                                                                                   \
    if (const std::string amos_why_ = ::amos::bridge::ptyUnavailable(); !amos_why_.empty()) \
      GTEST_SKIP() << "needs a pseudo-terminal: " << amos_why_;                          \
  } while (0)
