#include "app/Yardstick.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace amos::app {

double YardstickResult::medianRatio() const {
  std::vector<double> r;
  for (const YardstickPair& p : pairs) r.push_back(p.ratio());
  if (r.empty()) return 0;
  std::sort(r.begin(), r.end());
  const size_t n = r.size();
  return n % 2 ? r[n / 2] : (r[n / 2 - 1] + r[n / 2]) / 2;
}

nlohmann::json YardstickResult::toJson() const {
  nlohmann::json p = nlohmann::json::array();
  for (const YardstickPair& x : pairs)
    p.push_back({{"amos_cpu_s", x.amos_cpu_s}, {"yardstick_cpu_s", x.other_cpu_s}, {"ratio", x.ratio()}});
  return {{"command", command}, {"pairs", p}, {"median_ratio", medianRatio()}};
}

double childCpuSeconds(const std::string& command) {
  std::istringstream in(command);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  if (words.empty()) throw std::runtime_error("yardstick: empty command");
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  int failed[2];
  if (pipe2(failed, O_CLOEXEC) != 0) throw std::runtime_error(std::string("yardstick: pipe: ") + std::strerror(errno));
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("yardstick: fork: ") + std::strerror(errno));
  if (pid == 0) {
    signal(SIGXFSZ, SIG_DFL);  // amos ignores it (its writes report EFBIG); the child gets the default
    const int null = open("/dev/null", O_WRONLY);
    if (null >= 0) {
      dup2(null, STDOUT_FILENO);
      dup2(null, STDERR_FILENO);
      close(null);
    }
    execvp(argv[0], argv.data());
    const int e = errno;
    if (write(failed[1], &e, sizeof e) < 0) _exit(127);
    _exit(127);
  }
  close(failed[1]);
  int execErrno = 0;
  const bool execFailed = read(failed[0], &execErrno, sizeof execErrno) == sizeof execErrno;
  close(failed[0]);
  int status = 0;
  rusage ru{};
  while (wait4(pid, &status, 0, &ru) < 0)
    if (errno != EINTR) throw std::runtime_error(std::string("yardstick: wait: ") + std::strerror(errno));
  if (execFailed) throw std::runtime_error("yardstick: cannot start " + words[0] + ": " + std::strerror(execErrno));
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("yardstick: `" + command + "` " +
                             (WIFEXITED(status) ? "exited with status " + std::to_string(WEXITSTATUS(status))
                                                : "was killed by signal " + std::to_string(WTERMSIG(status))));
  auto sec = [](const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
  return sec(ru.ru_utime) + sec(ru.ru_stime);
}

YardstickResult runYardstick(const std::string& command, int pairs, const std::function<double()>& amosRun) {
  YardstickResult r;
  r.command = command;
  for (int i = 0; i < pairs; ++i) {  // the order alternates, so neither always runs on a warmed cache
    YardstickPair p;
    if (i % 2 == 0) {
      p.amos_cpu_s = amosRun();
      p.other_cpu_s = childCpuSeconds(command);
    } else {
      p.other_cpu_s = childCpuSeconds(command);
      p.amos_cpu_s = amosRun();
    }
    r.pairs.push_back(p);
  }
  return r;
}

}  // namespace amos::app
