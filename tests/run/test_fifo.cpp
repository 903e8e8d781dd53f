// Issue 33, class 8: FIFOs as inputs and outputs. An input FIFO is read once, to its end,
// however late its writer (it read as empty); the wait gives up promptly on a stop signal.
// An output that must be a regular file refuses a FIFO, and none blocks without a reader.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "common/ReadFile.h"
#include "common/StopFlag.h"
#include "records/AtomicFile.h"
#include "records/Hash.h"
#include "records/NoFollow.h"

namespace {

std::string fifoPath(const std::string& name) {
  const std::string p = ::testing::TempDir() + name;
  ::unlink(p.c_str());
  EXPECT_EQ(::mkfifo(p.c_str(), 0644), 0);
  return p;
}

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

TEST(Fifo, AnInputIsReadToItsEndHoweverLateItsWriter) {
  const std::string p = fifoPath("amos_fifo_late");
  std::thread writer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    const int fd = ::open(p.c_str(), O_WRONLY);
    ASSERT_GE(fd, 0);
    for (int i = 0; i < 3; ++i) {  // in pieces, with pauses
      const std::string part = "{\"part\": " + std::to_string(i) + "}\n";
      ASSERT_EQ(::write(fd, part.data(), part.size()), static_cast<ssize_t>(part.size()));
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    ::close(fd);
  });
  const std::string text = amos::readFileLimited(p, amos::kJsonFileLimit);
  writer.join();
  EXPECT_EQ(text, "{\"part\": 0}\n{\"part\": 1}\n{\"part\": 2}\n");
  ::unlink(p.c_str());
}

TEST(Fifo, TheWaitForAWriterEndsPromptlyOnAStopSignal) {
  const std::string p = fifoPath("amos_fifo_nowriter");
  std::thread stopper([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    amos::stopRequested().store(true);
  });
  const auto t0 = std::chrono::steady_clock::now();
  try {
    amos::readFileLimited(p, amos::kJsonFileLimit);
    ADD_FAILURE() << "read a FIFO without a writer";
  } catch (const amos::Interrupted& e) {
    EXPECT_NE(std::string(e.what()).find(p + ": waiting for the FIFO's writer"), std::string::npos) << e.what();
  }
  stopper.join();
  amos::stopRequested().store(false);
  EXPECT_LT(seconds(t0), 5.0);  // without the stop it waits for ever
  ::unlink(p.c_str());
}

TEST(Fifo, OutputsNeverBlockAndRefuseAFifoWhereAFileIsNeeded) {
  const std::string p = fifoPath("amos_fifo_out");
  const auto t0 = std::chrono::steady_clock::now();
  // No reader: refused at once, whatever the caller.
  for (bool stream : {false, true}) {
    try {
      amos::records::openNoFollow(p, O_WRONLY | O_CREAT | O_TRUNC, 0644, stream);
      ADD_FAILURE() << "opened a FIFO without a reader";
    } catch (const amos::records::WriteError& e) {
      EXPECT_NE(std::string(e.what()).find(p + ": a FIFO with no reader"), std::string::npos) << e.what();
    }
  }
  // With a reader: a stream (fifo_ok) opens it; a file that must be regular is refused.
  const int reader = ::open(p.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  const int fd = amos::records::openNoFollow(p, O_WRONLY | O_CREAT | O_TRUNC, 0644, true);
  EXPECT_GE(fd, 0);
  EXPECT_EQ(::fcntl(fd, F_GETFL) & O_NONBLOCK, 0) << "the stream is left non-blocking";
  ::close(fd);
  try {
    amos::records::openNoFollow(p, O_WRONLY | O_APPEND | O_CREAT);
    ADD_FAILURE() << "a FIFO taken as a regular file";
  } catch (const amos::records::WriteError& e) {
    EXPECT_NE(std::string(e.what()).find(p + ": is a FIFO, not a regular file"), std::string::npos) << e.what();
  }
  std::ofstream s;
  EXPECT_THROW(amos::records::openOutput(s, p), amos::records::WriteError);
  ::close(reader);
  EXPECT_LT(seconds(t0), 5.0);  // a blocking open would wait for ever
  // The fingerprint of an input is a second read: a FIFO is refused, not waited for.
  try {
    amos::records::fileHash(p);
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(p + ": is a FIFO; this command reads it twice"), std::string::npos) << e.what();
  }
  ::unlink(p.c_str());
}
