// The robot current log read by `amos validate` (the CSV that `amos robot --log` and
// `amos log` write: t_s, cycle, fresh, current_raw, current_a, cmd_<motor> x 19, and
// optionally q_<motor> x 19). Shared by the command and its fuzz target
// (tests/fuzz/fuzz_robot_log.cpp).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "bridge/Config.h"
#include "robot/RobotIO.h"

namespace amos::bridge {

struct RobotLog {
  std::vector<double> t;                       // strictly increasing, finite
  std::vector<long long> cycle;
  std::vector<int> fresh, raw;                 // fresh 0/1, raw ADC count 0..255
  std::vector<double> current;                 // raw through the sensor's calibration [A]
  std::vector<MotorFrame> cmd;                 // NaN where nothing was commanded
  std::vector<std::array<double, kMotors>> q;  // empty unless logged
  long partial_bytes = 0;                      // a cut last line (no newline) skipped: its bytes
};

// Reads and checks a log; errors (std::runtime_error) start with "PATH:LINE: " (or "PATH: ")
// and name the column. A last line without its newline (a crash while logging) is skipped
// and its size put in partial_bytes; the caller warns. At least 2 records and at least one command that is not NaN.
RobotLog readRobotLog(const std::string& path, const bridge::SerialConfig& cfg);

// The log's control period [s]: the median record spacing, taken as 1/N exactly for a whole
// number N of Hz within 0.5 %. Throws std::runtime_error naming the file unless it is in
// [1 ms, 1 s] (control rates of 1..1000 Hz, as --control-rate).
double logPeriod(const RobotLog& log, const std::string& path);

}  // namespace amos::bridge
