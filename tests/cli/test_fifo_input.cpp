// Issue 33, class 8, through the built amos: a FIFO given as an input file is read once to its
// end however late its writer (it read as empty: "malformed JSON"); an output that must be a
// regular file refuses a FIFO instead of blocking on it.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>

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

namespace amos::clitest {

// Issue 33, class 9: SIGTERM while amos report reads a large records file ends it promptly
// (it was acted on only when reading ended), with the stop's exit code and no bundle.
TEST(StopWhileReading, ReportStopsPromptlyOnSigterm) {
  TempDir dir;
  const std::string res = dir.path() + "/big";
  ASSERT_EQ(::mkdir(res.c_str(), 0755), 0);
  writeFile(res + "/manifest.json", R"({"experiment": "weights", "config_hash": "x"})");
  {
    std::string line = R"({"key": "k", "experiment": "weights", "kind": "learn", "rho1": 0.1, "pad": ")" + std::string(1500, 'x') + "\"}";
    std::string text;
    for (int k = 0; k < 60000; ++k) text += R"({"key": "k)" + std::to_string(k) + line.substr(9) + "\n";
    writeFile(res + "/records.jsonl", text);  // about 100 MB
  }
  const pid_t pid = spawnAmos({"report", res, "--out", dir.path() + "/bundle"});
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  int status = 0;
  for (int i = 0; i < 100 && ::waitpid(pid, &status, WNOHANG) == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (took >= 5) ::kill(pid, SIGKILL), ::waitpid(pid, &status, 0);
  EXPECT_LT(took, 5.0);  // without the stop it waits for ever
  ASSERT_TRUE(WIFEXITED(status)) << "killed by a signal";
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  EXPECT_FALSE(exists(dir.path() + "/bundle"));
}

}  // namespace amos::clitest
