// The amos executable as a child process, for the run/merge tests.
#pragma once

#include <sys/types.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace amos::runtest {

struct Result {
  int exit_code = -1;
  int signal = 0;
  std::string out, err;
};

// Runs AMOS_EXE args; SIGKILL after timeout_s (then exit_code -1, signal 9).
Result runAmos(const std::vector<std::string>& args, double timeout_s = 600);
// Starts it with output to files in dir (for the kill test).
pid_t spawnAmos(const std::vector<std::string>& args, const std::string& log_prefix);

std::string readFile(const std::string& path);
void writeFile(const std::string& path, const std::string& text);
std::vector<nlohmann::json> records(const std::string& dir);  // complete lines of dir/records.jsonl
long lineCount(const std::string& path);

class TempDir {
 public:
  TempDir();
  ~TempDir();
  const std::string& path() const { return p_; }

 private:
  std::string p_;
};

}  // namespace amos::runtest
