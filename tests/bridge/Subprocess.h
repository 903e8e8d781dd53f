// Minimal subprocess control for the command tests: spawn the amos executable with
// stdout/stderr to files (or stdout to a pipe), read a line with a timeout, wait with a
// timeout (SIGKILL after it), signal. Every wait is bounded so no test can hang.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace amos::bridge::test {

class Subprocess {
 public:
  // stdout_file empty: stdout to a pipe (readLine); stderr always to stderr_file.
  Subprocess(const std::vector<std::string>& args, const std::string& stdout_file, const std::string& stderr_file) {
    int pfd[2] = {-1, -1};
    if (stdout_file.empty() && ::pipe(pfd) != 0) throw std::runtime_error("pipe failed");
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      if (stdout_file.empty()) {
        ::dup2(pfd[1], 1);
        ::close(pfd[0]);
        ::close(pfd[1]);
      } else {
        const int fd = ::open(stdout_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ::dup2(fd, 1);
        ::close(fd);
      }
      const int efd = ::open(stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(efd, 2);
      ::close(efd);
      std::vector<char*> argv;
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    if (stdout_file.empty()) {
      ::close(pfd[1]);
      out_ = pfd[0];
    }
  }
  ~Subprocess() {
    if (pid_ > 0 && !done_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (out_ >= 0) ::close(out_);
  }
  Subprocess(const Subprocess&) = delete;
  Subprocess& operator=(const Subprocess&) = delete;

  // One line from the stdout pipe ("" on timeout or EOF).
  std::string readLine(double timeout_s) {
    std::string line;
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < end) {
      pollfd p{out_, POLLIN, 0};
      const int ms = static_cast<int>(std::chrono::duration<double, std::milli>(end - std::chrono::steady_clock::now()).count());
      if (::poll(&p, 1, ms > 0 ? ms : 0) <= 0) continue;
      char c;
      if (::read(out_, &c, 1) != 1) break;
      if (c == '\n') return line;
      line += c;
    }
    return "";
  }
  void signal(int sig) {
    if (pid_ > 0 && !done_) ::kill(pid_, sig);
  }
  // Exit code; -1 if it had to be killed after timeout_s, -2 if it died of a signal.
  int wait(double timeout_s) {
    if (done_) return code_;
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    int status = 0;
    for (;;) {
      const pid_t r = ::waitpid(pid_, &status, WNOHANG);
      if (r == pid_) break;
      if (std::chrono::steady_clock::now() >= end) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, &status, 0);
        done_ = true;
        code_ = -1;
        return code_;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    done_ = true;
    code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -2;
    return code_;
  }

 private:
  pid_t pid_ = -1;
  int out_ = -1;
  bool done_ = false;
  int code_ = 0;
};

inline std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::string lastLine(const std::string& text) {
  std::string t = text;
  while (!t.empty() && t.back() == '\n') t.pop_back();
  const auto p = t.rfind('\n');
  return p == std::string::npos ? t : t.substr(p + 1);
}

// A CSV file as header + rows of fields.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int col(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    throw std::runtime_error("no column " + name);
  }
};

inline std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> f;
  std::size_t start = 0;
  for (;;) {
    const std::size_t c = line.find(',', start);
    f.push_back(line.substr(start, c == std::string::npos ? std::string::npos : c - start));
    if (c == std::string::npos) break;
    start = c + 1;
  }
  return f;
}

inline Csv readCsv(const std::string& path) {
  Csv c;
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return c;
  c.header = splitCsv(line);
  while (std::getline(in, line))
    if (!line.empty()) c.rows.push_back(splitCsv(line));
  return c;
}

}  // namespace amos::bridge::test
