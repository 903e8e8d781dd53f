#include "bridge/CurrentLogger.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "records/NoFollow.h"

namespace amos::bridge {

nlohmann::json summaryJson(const CurrentSummary& s) {
  // Without a valid answer nothing was measured: null, not the zeros of an empty link.
  auto measured = [&](double v) { return s.measured_records > 0 ? nlohmann::json(v) : nlohmann::json(nullptr); };
  return {{"records", s.records},
          {"fresh_records", s.fresh_records},
          {"measured_records", s.measured_records},
          {"duration_s", s.duration_s},
          {"energy_ws", measured(s.energy_ws)},
          {"charge_as", measured(s.charge_as)},
          {"mean_current_a", measured(s.mean_current_a)},
          {"mean_power_w", measured(s.mean_power_w)},
          {"peak_current_a", measured(s.peak_current_a)}};
}

CurrentLogger::CurrentLogger(const std::string& path, const SerialConfig& cfg, double flush_interval_s)
    : path_(path), codec_(cfg), supply_v_(cfg.supply_voltage_v), flush_interval_s_(flush_interval_s) {
  // Not through a link; a FIFO is a stream to its reader (none: refused at once, not a hang).
  fd_ = records::openNoFollow(path, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644, true);
  if (fd_ < 0) throw std::runtime_error(path + ": cannot open for writing: " + std::strerror(errno));
  struct stat st {};
  regular_ = ::fstat(fd_, &st) == 0 && S_ISREG(st.st_mode);
  std::string h = "t_s,cycle,fresh,current_raw,current_a,power_w";
  for (int i = 0; i < kMotors; ++i) h += ",cmd_" + motorName(i);
  for (int ch = 1; ch <= kChannels; ++ch) {
    char col[48];
    const std::string n = cfg.channelName(ch);
    std::snprintf(col, sizeof(col), ",ch%02d%s%s_adc", ch, n.empty() ? "" : "_", n.c_str());
    h += col;
  }
  pending_ = h + '\n';
  pending_ends_.push_back({pending_.size(), sum_});
  try {
    flushPending();
  } catch (...) {
    ::close(fd_);
    fd_ = -1;
    finished_ = true;
    throw;
  }
}

CurrentLogger::~CurrentLogger() {
  try {
    finish();
  } catch (...) {  // out of memory for the summary: a destructor must not throw (std::terminate)
  }
}

void CurrentLogger::log(double t_s, std::uint64_t cycle, bool fresh, const MotorFrame& cmd, const RawSensors& raw) {
  if (finished_) throw std::runtime_error(path_ + ": log() after finish()");
  if (failed()) return;  // the file says what it holds; nothing more is added
  const int raw_i = codec_.rawCurrent(raw);
  const double i = codec_.currentAmps(raw);
  const double p = supply_v_ * i;
  char buf[96];
  std::snprintf(buf, sizeof(buf), "%.6f,%llu,%d,%d,%.4f,%.4f", t_s, static_cast<unsigned long long>(cycle),
                fresh ? 1 : 0, raw_i, i, p);
  pending_ += buf;
  for (int k = 0; k < kMotors; ++k) {
    std::snprintf(buf, sizeof(buf), ",%.8f", cmd.cmd[k]);  // enough to re-encode the same bytes
    pending_ += buf;
  }
  for (int ch = 0; ch < kChannels; ++ch) {
    pending_ += ',';
    pending_ += std::to_string(static_cast<int>(raw[ch]));
  }
  pending_ += '\n';

  // Summary. Before the first valid answer the raw channels are the link's initial zeros,
  // not a measurement (count 0 would read as -67.6 A): those records count, but not in the
  // current and energy figures (issue 33, class 14).
  ++sum_.records;
  if (fresh) ++sum_.fresh_records;
  if (!have_prev_) first_t_ = t_s;
  sum_.duration_s = t_s - first_t_;
  if (fresh || measuring_) {
    if (!measuring_) {
      measured_t0_ = t_s;
      sum_.peak_current_a = i;
    } else {
      const double dt = t_s - prev_t_;
      if (dt > 0) {
        sum_.energy_ws += 0.5 * (p + prev_p_) * dt;
        sum_.charge_as += 0.5 * (i + prev_i_) * dt;
      }
    }
    measuring_ = true;
    ++sum_.measured_records;
    sum_.peak_current_a = std::max(sum_.peak_current_a, i);
    const double measured_s = t_s - measured_t0_;
    if (measured_s > 0) {
      sum_.mean_current_a = sum_.charge_as / measured_s;
      sum_.mean_power_w = sum_.energy_ws / measured_s;
    } else {
      sum_.mean_current_a = i;
      sum_.mean_power_w = p;
    }
  }
  prev_t_ = t_s;
  prev_i_ = i;
  prev_p_ = p;
  pending_ends_.push_back({pending_.size(), sum_});

  const bool due = !have_prev_ || t_s - last_flush_t_ >= flush_interval_s_;
  have_prev_ = true;
  if (due) {
    last_flush_t_ = t_s;
    flushPending();
  }
}

void CurrentLogger::flushPending() {
  std::size_t done = 0;
  int err = 0;
  while (done < pending_.size()) {
    const ssize_t w = ::write(fd_, pending_.data() + done, pending_.size() - done);
    if (w > 0) {
      done += static_cast<std::size_t>(w);
    } else if (w < 0 && errno == EINTR) {
      continue;
    } else {
      err = w < 0 ? errno : ENOSPC;  // a write of 0 bytes: no room
      break;
    }
  }
  if (done == pending_.size()) {
    file_bytes_ += done;
    if (!pending_ends_.empty()) on_disk_ = pending_ends_.back().second;
    pending_.clear();
    pending_ends_.clear();
    ++flushes_;
    return;
  }
  // What of this batch reached the file: its whole records; the cut one is cut back off a
  // regular file (a device or FIFO keeps what it was given).
  std::size_t whole = 0;
  for (const auto& [end, after] : pending_ends_)
    if (end <= done) whole = end, on_disk_ = after;
  const bool header = file_bytes_ == 0 && whole == 0;
  std::string cut;
  if (done > whole) {
    if (regular_ && ::ftruncate(fd_, static_cast<off_t>(file_bytes_ + whole)) == 0) {
      cut = "; the record cut by the failure was removed";
    } else {
      cut_bytes_ = done - whole;
      cut = "; " + std::to_string(cut_bytes_) + " bytes of a cut record follow them" +
            (regular_ ? std::string(" (cannot cut back: ") + std::strerror(errno) + ")" : "");
    }
  }
  file_bytes_ += whole;
  pending_.clear();
  pending_ends_.clear();
  const std::string holds =
      header ? (file_bytes_ == 0 && cut_bytes_ == 0 ? "nothing was written to it" : "not even its header is whole")
             : "it holds the header and the first " + std::to_string(on_disk_.records) + " record" +
                   (on_disk_.records == 1 ? "" : "s") + ", each whole";
  write_error_ = path_ + ": cannot write " + (header ? "the header" : "a record") + ": " + std::strerror(err) + "; " +
                 holds + cut;
  throw LogWriteError(write_error_);
}

CurrentSummary CurrentLogger::finish() {
  if (finished_) return summary();
  finished_ = true;
  if (!failed()) {
    try {
      flushPending();
    } catch (const LogWriteError&) {
    }
  }
  // A regular file is synced: a delayed failure (a full disk seen only at writeback) is
  // still found here, not after amos said it wrote the log.
  if (regular_ && !failed() && ::fsync(fd_) != 0 && errno != EINVAL)
    write_error_ = path_ + ": cannot sync the log to disk: " + std::strerror(errno) + "; it may hold fewer than its " +
                   std::to_string(sum_.records) + " records";
  if (::close(fd_) != 0 && !failed())
    write_error_ = path_ + ": cannot close the log: " + std::strerror(errno) + "; it may hold fewer than its " +
                   std::to_string(sum_.records) + " records";
  fd_ = -1;
  if (!failed()) on_disk_ = sum_;
  if (!regular_) {
    summary_error_ = "not a regular file, so no summary is written beside it";
    return summary();
  }
  nlohmann::json j = summaryJson(summary());
  j["supply_voltage_v"] = supply_v_;
  j["log"] = path_;
  if (failed()) j["write_error"] = write_error_;
  try {
    records::writeFileAtomic(path_ + ".summary.json", j.dump(2) + "\n");  // not through a link
    summary_path_ = path_ + ".summary.json";
  } catch (const std::exception& e) {
    summary_error_ = e.what();
  }
  return summary();
}

}  // namespace amos::bridge
