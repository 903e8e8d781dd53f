#include "plot/Program.h"

#include <fcntl.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace amos::reports {
namespace {

// What the child reports through its close-on-exec pipe when it cannot start the program:
// nothing arrives when exec succeeded, so a program's own exit 126 or 127 is not mistaken
// for a missing program (issue 33, class 15).
struct StartFailure {
  int stage;  // 1: chdir, 2: exec
  int err;
};

}  // namespace

std::string absoluteProgram(const std::string& exe) {
  // A relative path with a '/' is the user's, from amos's working directory; the child runs
  // in another directory, where it would name another file or none.
  if (exe.empty() || exe[0] == '/' || exe.find('/') == std::string::npos) return exe;
  char* cwd = getcwd(nullptr, 0);
  if (!cwd) return exe;
  const std::string abs = std::string(cwd) + "/" + exe;
  std::free(cwd);
  return abs;
}

std::string programProblem(const std::string& exe, const std::string& hint) {
  if (exe.empty()) return "no program given";
  if (exe.find('/') == std::string::npos) {
    const char* path = std::getenv("PATH");
    std::stringstream ss(path ? path : "/usr/local/bin:/usr/bin:/bin");
    std::string d;
    while (std::getline(ss, d, ':'))
      if (!d.empty() && access((d + "/" + exe).c_str(), X_OK) == 0) return "";
    return "cannot run '" + exe + "': not found in PATH (not installed? " + hint + ")";
  }
  struct stat st;
  if (stat(exe.c_str(), &st) != 0) return "cannot run '" + exe + "': " + std::strerror(errno);
  if (S_ISDIR(st.st_mode)) return "cannot run '" + exe + "': is a directory";
  if (access(exe.c_str(), X_OK) != 0) return "cannot run '" + exe + "': not executable (" + std::strerror(errno) + ")";
  return "";
}

std::string runProgram(const std::vector<std::string>& argv, const std::string& dir, const std::string& hint) {
  if (argv.empty()) throw std::invalid_argument("runProgram: empty argv");
  const std::string exe = absoluteProgram(argv[0]);
  std::vector<char*> args;
  args.push_back(const_cast<char*>(exe.c_str()));
  for (std::size_t i = 1; i < argv.size(); ++i) args.push_back(const_cast<char*>(argv[i].c_str()));
  args.push_back(nullptr);
  int pipefd[2], errfd[2];
  // O_CLOEXEC: no other child inherits the pipes (dup2 in this child clears the flag); the
  // error pipe closes on a successful exec.
  if (pipe2(pipefd, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  if (pipe2(errfd, O_CLOEXEC) != 0) {
    const int err = errno;
    close(pipefd[0]);
    close(pipefd[1]);
    throw std::runtime_error(std::string("pipe: ") + std::strerror(err));
  }
  const pid_t pid = fork();
  if (pid < 0) {
    const int err = errno;
    for (int fd : {pipefd[0], pipefd[1], errfd[0], errfd[1]}) close(fd);
    throw std::runtime_error(std::string("fork: ") + std::strerror(err));
  }
  if (pid == 0) {
    dup2(pipefd[1], 1);
    dup2(pipefd[1], 2);
    close(pipefd[0]);
    close(pipefd[1]);
    close(errfd[0]);
    StartFailure f{1, 0};
    if (chdir(dir.c_str()) == 0) {
      execvp(args[0], args.data());
      f.stage = 2;
    }
    f.err = errno;
    (void)!write(errfd[1], &f, sizeof f);
    _exit(127);
  }
  close(pipefd[1]);
  close(errfd[1]);
  std::string out;
  char buf[4096];
  ssize_t n;
  while ((n = read(pipefd[0], buf, sizeof buf)) > 0 || (n < 0 && errno == EINTR))
    if (n > 0) out.append(buf, static_cast<std::size_t>(n));
  close(pipefd[0]);
  StartFailure f{0, 0};
  ssize_t got;
  while ((got = read(errfd[0], &f, sizeof f)) < 0 && errno == EINTR) {
  }
  close(errfd[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (got == static_cast<ssize_t>(sizeof f)) {
    if (f.stage == 1) throw std::runtime_error("cannot run '" + argv[0] + "' in " + dir + ": " + std::strerror(f.err));
    const std::string p = programProblem(exe, hint);
    if (!p.empty()) throw std::runtime_error(p + (exe != argv[0] ? " (given as '" + argv[0] + "')" : ""));
    throw std::runtime_error("cannot run '" + argv[0] + "': " + std::strerror(f.err));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::ostringstream m;
    m << argv[0] << " failed (" << (WIFEXITED(status) ? "exit " + std::to_string(WEXITSTATUS(status)) : "killed")
      << ") in " << dir << ":\n" << out;
    throw std::runtime_error(m.str());
  }
  return out;
}

bool programExists(const std::string& exe) { return programProblem(exe, "").empty(); }

}  // namespace amos::reports
