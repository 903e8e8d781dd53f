// Issue 33, class 8, through the built amos: a FIFO given as an input file is read once to its
// end however late its writer (it read as empty: "malformed JSON"); an output that must be a
// regular file refuses a FIFO instead of blocking on it.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>

#include "tests/cli/Subprocess.h"

namespace amos::clitest {

TEST(FifoInput, ADescriptionFromALateWriterIsReadWhole) {
  TempDir dir;
  const std::string fifo = dir.path() + "/desc.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const std::string desc = readFile(std::string(AMOS_DATA_DIR) + "/amos2.json");
  std::thread writer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(700));  // amos is waiting by then
    const int fd = ::open(fifo.c_str(), O_WRONLY);
    ASSERT_GE(fd, 0);
    for (std::size_t at = 0; at < desc.size(); at += 1000) {  // in pieces
      const std::string part = desc.substr(at, 1000);
      ASSERT_EQ(::write(fd, part.data(), part.size()), static_cast<ssize_t>(part.size()));
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ::close(fd);
  });
  const RunResult r = runAmos({"trial", "--description", fifo, "--time-limit", "0.2", "--json"}, 60.0);
  writer.join();
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"outcome\""), std::string::npos) << r.out;
}

TEST(FifoInput, AnOutputThatMustBeAFileRefusesAFifo) {
  TempDir dir;
  const std::string fifo = dir.path() + "/truth.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  // amos emulate --log appends and flushes a file (nothing reads it while it runs)
  const RunResult r = runAmos({"emulate", "--log", fifo, "--pacing", "lockstep"}, 20.0);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(fifo + ": a FIFO with no reader; amos writes a regular file here"), std::string::npos) << r.err;
  EXPECT_LT(r.wall_s, 10.0);
}

}  // namespace amos::clitest
