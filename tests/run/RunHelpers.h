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

// How the child starts (the disk-full tests).
struct SpawnOptions {
  std::string stdout_path;         // empty: LOG_PREFIX.out
  long long file_size_limit = -1;  // RLIMIT_FSIZE of the child (writes beyond it fail with EFBIG)
  bool ignore_sigxfsz = true;      // with the limit: SIGXFSZ ignored in the child (false: amos must)
  long long address_space_limit = -1;  // RLIMIT_AS of the child (bytes; allocations beyond fail)
  long long nproc_limit = -1;          // RLIMIT_NPROC: processes and threads of the child's user
  long long uid = -1;  // run as this uid and gid (root only; RLIMIT_NPROC does not bind root); exit 125 if refused
};

// Runs AMOS_EXE args; SIGKILL after timeout_s (then exit_code -1, signal 9).
Result runAmos(const std::vector<std::string>& args, double timeout_s = 600, const SpawnOptions& opts = {});
// Starts it with output to LOG_PREFIX.out and .err (for the kill and signal tests).
pid_t spawnAmos(const std::vector<std::string>& args, const std::string& log_prefix, const SpawnOptions& opts = {});
// Waits for a spawned child (SIGKILL after timeout_s) and collects its output files.
Result waitAmos(pid_t pid, const std::string& log_prefix, double timeout_s);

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
