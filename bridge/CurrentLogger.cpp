#include "bridge/CurrentLogger.h"

#include <cmath>
#include <cstdio>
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
  records::openOutput(out_, path);  // not through a link
  out_ << "t_s,cycle,fresh,current_raw,current_a,power_w";
  for (int i = 0; i < kMotors; ++i) out_ << ",cmd_" << motorName(i);
  for (int ch = 1; ch <= kChannels; ++ch) {
    char col[48];
    const std::string n = cfg.channelName(ch);
    std::snprintf(col, sizeof(col), ",ch%02d%s%s_adc", ch, n.empty() ? "" : "_", n.c_str());
    out_ << col;
  }
  out_ << '\n';
  if (!out_) throw std::runtime_error(path + ": write failed");
}

CurrentLogger::~CurrentLogger() {
  try {
    finish();
  } catch (...) {
  }
}

void CurrentLogger::log(double t_s, std::uint64_t cycle, bool fresh, const MotorFrame& cmd, const RawSensors& raw) {
  if (finished_) throw std::runtime_error(path_ + ": log() after finish()");
  const int raw_i = codec_.rawCurrent(raw);
  const double i = codec_.currentAmps(raw);
  const double p = supply_v_ * i;
  char buf[96];
  std::snprintf(buf, sizeof(buf), "%.6f,%llu,%d,%d,%.4f,%.4f", t_s, static_cast<unsigned long long>(cycle),
                fresh ? 1 : 0, raw_i, i, p);
  out_ << buf;
  for (int k = 0; k < kMotors; ++k) {
    std::snprintf(buf, sizeof(buf), ",%.8f", cmd.cmd[k]);  // enough to re-encode the same bytes
    out_ << buf;
  }
  for (int ch = 0; ch < kChannels; ++ch) out_ << ',' << static_cast<int>(raw[ch]);
  out_ << '\n';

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

  if (!have_prev_ || t_s - last_flush_t_ >= flush_interval_s_) {
    out_.flush();
    ++flushes_;
    last_flush_t_ = t_s;
  }
  have_prev_ = true;
  if (!out_) throw std::runtime_error(path_ + ": write failed");
}

CurrentSummary CurrentLogger::finish() {
  if (finished_) return sum_;
  finished_ = true;
  out_.flush();
  out_.close();
  nlohmann::json j = summaryJson(sum_);
  j["supply_voltage_v"] = supply_v_;
  j["log"] = path_;
  std::ofstream s;
  records::openOutput(s, path_ + ".summary.json");
  s << j.dump(2) << '\n';
  s.flush();
  if (!s) throw std::runtime_error(path_ + ".summary.json: write failed");
  return sum_;
}

}  // namespace amos::bridge
