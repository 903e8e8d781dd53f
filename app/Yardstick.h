// `amos bench --yardstick CMD`: another simulator's run of the same simulated duration
// (e.g. the MuJoCo hexapod of shared/bench), timed as a child process in turn with amos's
// own closed-loop trial, so that the speed ratio comes from one run on one machine: the
// machines are shared and noisy, and only a ratio measured side by side means something.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace amos::app {

struct YardstickPair {
  double amos_cpu_s = 0, other_cpu_s = 0;
  double ratio() const { return other_cpu_s / amos_cpu_s; }  // > 1: amos is faster
};

struct YardstickResult {
  std::string command;
  std::vector<YardstickPair> pairs;
  double medianRatio() const;
  nlohmann::json toJson() const;
};

// CPU seconds (user + system) of `command` (split on blanks, run without a shell, its output
// discarded) as a child process. Throws std::runtime_error when it cannot start or exits
// non-zero.
double childCpuSeconds(const std::string& command);

// `pairs` times amosRun() (returns its CPU seconds) and the command, in alternating order.
YardstickResult runYardstick(const std::string& command, int pairs, const std::function<double()>& amosRun);

}  // namespace amos::app
