#include "RunHelpers.h"

#include <fcntl.h>
#include <grp.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace amos::runtest {

pid_t spawnAmos(const std::vector<std::string>& args, const std::string& prefix, const SpawnOptions& opts) {
  std::vector<std::string> all = {AMOS_EXE};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string outPath = opts.stdout_path.empty() ? prefix + ".out" : opts.stdout_path;
  const std::string errPath = prefix + ".err";
  // fork + exec (only async-signal-safe calls in the child) for the resource limit.
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("cannot start " AMOS_EXE);
  if (pid == 0) {
    const int in = ::open("/dev/null", O_RDONLY);
    const int out = ::open(outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || out < 0 || err < 0) ::_exit(126);
    ::dup2(in, 0), ::dup2(out, 1), ::dup2(err, 2);
    if (opts.file_size_limit >= 0) {
      if (opts.ignore_sigxfsz) ::signal(SIGXFSZ, SIG_IGN);  // kept across exec
      const rlimit rl{static_cast<rlim_t>(opts.file_size_limit), static_cast<rlim_t>(opts.file_size_limit)};
      if (::setrlimit(RLIMIT_FSIZE, &rl) != 0) ::_exit(126);
    }
    if (opts.address_space_limit >= 0) {
      const rlimit rl{static_cast<rlim_t>(opts.address_space_limit), static_cast<rlim_t>(opts.address_space_limit)};
      if (::setrlimit(RLIMIT_AS, &rl) != 0) ::_exit(126);
    }
    if (opts.nproc_limit >= 0) {
      const rlimit rl{static_cast<rlim_t>(opts.nproc_limit), static_cast<rlim_t>(opts.nproc_limit)};
      if (::setrlimit(RLIMIT_NPROC, &rl) != 0) ::_exit(126);
    }
    if (opts.uid >= 0) {
      const auto id = static_cast<uid_t>(opts.uid);
      if (::setgroups(0, nullptr) != 0 || ::setgid(static_cast<gid_t>(id)) != 0 || ::setuid(id) != 0) ::_exit(125);
    }
    ::execve(AMOS_EXE, argv.data(), environ);
    ::_exit(127);
  }
  return pid;
}

Result waitAmos(pid_t pid, const std::string& prefix, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int status = 0;
  Result r;
  while (true) {
    if (::waitpid(pid, &status, WNOHANG) == pid) break;
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.out = readFile(prefix + ".out");
  r.err = readFile(prefix + ".err");
  std::remove((prefix + ".out").c_str());
  std::remove((prefix + ".err").c_str());
  return r;
}

Result runAmos(const std::vector<std::string>& args, double timeout_s, const SpawnOptions& opts) {
  static int n = 0;
  const std::string prefix = std::filesystem::temp_directory_path().string() + "/amos_runtest_" +
                             std::to_string(::getpid()) + "_" + std::to_string(n++);
  return waitAmos(spawnAmos(args, prefix, opts), prefix, timeout_s);
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::vector<nlohmann::json> records(const std::string& dir) {
  std::vector<nlohmann::json> v;
  const std::string s = readFile(dir + "/records.jsonl");
  for (size_t pos = 0, nl; (nl = s.find('\n', pos)) != std::string::npos; pos = nl + 1)
    if (nl > pos) v.push_back(nlohmann::json::parse(s.substr(pos, nl - pos)));
  return v;
}

long lineCount(const std::string& path) {
  const std::string s = readFile(path);
  long n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TempDir::TempDir() {
  std::string tmpl = std::filesystem::temp_directory_path().string() + "/amos_run_XXXXXX";
  if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
  p_ = tmpl;
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(p_, ec);
}

}  // namespace amos::runtest
