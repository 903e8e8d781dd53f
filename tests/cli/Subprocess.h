// Runs the built amos executable as a child process (stdout/stderr captured, hard timeout).
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace amos::clitest {

struct RunResult {
  int exit_code = -1;   // when the process exited normally
  int signal = 0;       // when it was killed by a signal (0: it was not)
  bool timed_out = false;
  double wall_s = 0;
  std::string out, err;
};

// Runs AMOS_EXE with args in cwd (empty: the current directory); kills it with SIGKILL
// after timeout_s.
RunResult runAmos(const std::vector<std::string>& args, double timeout_s, const std::string& cwd = "");

// Starts AMOS_EXE with args, output to /dev/null; returns the pid (for the kill tests).
pid_t spawnAmos(const std::vector<std::string>& args);

// A fresh directory under $TMPDIR (or /tmp), removed by the destructor.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

std::string readFile(const std::string& path);
void writeFile(const std::string& path, const std::string& text);
bool exists(const std::string& path);
// Every regular file below dir, as paths relative to it (sorted).
std::vector<std::string> listFiles(const std::string& dir);

}  // namespace amos::clitest
