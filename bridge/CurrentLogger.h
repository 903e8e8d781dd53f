// Per-cycle CSV log of the robot's measured current (and everything else on the link).
//
// Columns (header line first; units in the names):
//   t_s            monotonic time since the robot was opened [s]
//   cycle          control cycle number
//   fresh          1 if this cycle's sensor answer was valid, 0 if the previous one was kept
//   current_raw    ZAP 25 ADC count [0..255]
//   current_a      I = (raw·5/256 − 2.5)/0.037 [A]
//   power_w        P = U·I with U = supply_voltage_v [W]
//   cmd_TR0 .. cmd_BJ        the 19 commands the controller gave, normalised [-1, 1]
//   ch01_<name>_adc .. ch32  all 32 raw sensor channels [ADC counts]
// The file is flushed to the kernel after the first record and then whenever a record is
// at least flush_interval_s (default 1 s, by its t_s) after the last flush, so a crash of the
// program loses at most that much. finish() writes the summary next to it
// (<path>.summary.json) and returns it.
#pragma once

#include <cstdint>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "bridge/Codec.h"
#include "robot/RobotIO.h"

namespace amos::bridge {

struct CurrentSummary {
  std::uint64_t records = 0;
  std::uint64_t fresh_records = 0;
  std::uint64_t measured_records = 0;  // from the first valid answer on (the current figures' records)
  double duration_s = 0.0;       // last t_s − first t_s
  // Over the measured records only (0, null in JSON, when there are none):
  double energy_ws = 0.0;        // ∫ P dt, trapezoidal over consecutive records
  double charge_as = 0.0;        // ∫ I dt
  double mean_current_a = 0.0;   // charge / measured duration (the single value if only one record)
  double mean_power_w = 0.0;
  double peak_current_a = 0.0;
};

// The summary as JSON (FILE.summary.json, amos robot --json's log_summary): the current
// figures are null when no answer was valid.
nlohmann::json summaryJson(const CurrentSummary& s);

class CurrentLogger {
 public:
  // Opens (truncates) path and writes the header; throws std::runtime_error if it cannot.
  CurrentLogger(const std::string& path, const SerialConfig& cfg, double flush_interval_s = 1.0);
  ~CurrentLogger();
  CurrentLogger(const CurrentLogger&) = delete;
  CurrentLogger& operator=(const CurrentLogger&) = delete;

  void log(double t_s, std::uint64_t cycle, bool fresh, const MotorFrame& cmd, const RawSensors& raw);
  // Flushes, closes, writes <path>.summary.json; idempotent (later calls return the same).
  CurrentSummary finish();
  CurrentSummary summary() const { return sum_; }
  const std::string& path() const { return path_; }
  std::uint64_t flushes() const { return flushes_; }

 private:
  std::string path_;
  Codec codec_;
  double supply_v_;
  double flush_interval_s_;
  std::ofstream out_;
  bool finished_ = false;
  bool have_prev_ = false;
  bool measuring_ = false;  // a valid answer has come
  double measured_t0_ = 0.0;
  double first_t_ = 0.0, prev_t_ = 0.0, prev_i_ = 0.0, prev_p_ = 0.0, last_flush_t_ = 0.0;
  std::uint64_t flushes_ = 0;
  CurrentSummary sum_;
};

}  // namespace amos::bridge
