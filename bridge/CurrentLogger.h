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
// Records are written to the kernel (write(2), no stdio buffer) after the first record and then
// whenever a record is at least flush_interval_s (default 1 s, by its t_s) after the last
// write, so a crash of the program loses at most that much. A write that fails (disk full,
// EIO, a device such as /dev/full) throws LogWriteError: a regular file is cut back to its
// last whole record, and from then on the logger says exactly what is on disk (the records and
// the summary of those records). finish() writes the summary next to a regular file
// (<path>.summary.json, atomically); a log on a device or FIFO gets none (nothing is created
// beside /dev/full).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bridge/Codec.h"
#include "records/AtomicFile.h"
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

// A record that could not be written; what() names the file, the errno text and what the file
// holds.
struct LogWriteError : records::WriteError {
  using records::WriteError::WriteError;
};

class CurrentLogger {
 public:
  // Opens (truncates) path without following a link and writes the header; throws
  // std::runtime_error (LogWriteError for the header's write) if it cannot.
  CurrentLogger(const std::string& path, const SerialConfig& cfg, double flush_interval_s = 1.0);
  ~CurrentLogger();
  CurrentLogger(const CurrentLogger&) = delete;
  CurrentLogger& operator=(const CurrentLogger&) = delete;

  // Throws LogWriteError when a write fails; after that, records are no longer logged
  // (log() returns at once) and summary() is the summary of the records on disk.
  void log(double t_s, std::uint64_t cycle, bool fresh, const MotorFrame& cmd, const RawSensors& raw);
  // Writes what is pending, closes, writes <path>.summary.json beside a regular file; never
  // throws for a failed write (writeError(), summaryError() say what happened); idempotent.
  CurrentSummary finish();
  // The records on disk once a write failed or finish() ran; else every record logged.
  CurrentSummary summary() const { return failed() ? on_disk_ : sum_; }
  const std::string& path() const { return path_; }
  std::uint64_t flushes() const { return flushes_; }

  bool failed() const { return !write_error_.empty(); }
  const std::string& writeError() const { return write_error_; }  // "" unless a write failed
  bool regularFile() const { return regular_; }
  // The summary file, "" when none was written (see summaryError()).
  const std::string& summaryPath() const { return summary_path_; }
  const std::string& summaryError() const { return summary_error_; }
  // Bytes of a cut record left at the end (a device or FIFO, which cannot be cut back).
  std::uint64_t cutBytes() const { return cut_bytes_; }

 private:
  void flushPending();  // throws LogWriteError

  std::string path_;
  Codec codec_;
  double supply_v_;
  double flush_interval_s_;
  int fd_ = -1;
  bool regular_ = false;
  bool finished_ = false;
  bool have_prev_ = false;
  bool measuring_ = false;  // a valid answer has come
  double measured_t0_ = 0.0;
  double first_t_ = 0.0, prev_t_ = 0.0, prev_i_ = 0.0, prev_p_ = 0.0, last_flush_t_ = 0.0;
  std::uint64_t flushes_ = 0;
  CurrentSummary sum_;      // every record logged
  CurrentSummary on_disk_;  // the records written to the file
  std::uint64_t file_bytes_ = 0;  // bytes of whole records (and the header) in the file
  std::string pending_;           // records not yet written
  std::vector<std::pair<std::size_t, CurrentSummary>> pending_ends_;  // end of each pending record, summary after it
  std::string write_error_, summary_path_, summary_error_;
  std::uint64_t cut_bytes_ = 0;
};

}  // namespace amos::bridge
