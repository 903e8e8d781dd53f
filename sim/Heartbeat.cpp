#include "sim/Heartbeat.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace amos::sim {

std::string clockText(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = std::lround(s);
  char b[32];
  std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  return b;
}

double progressIntervalFromEnv() {
  if (const char* v = std::getenv("AMOS_PROGRESS_INTERVAL"); v && *v) {
    char* end = nullptr;
    const double s = std::strtod(v, &end);
    if (end && *end == '\0' && std::isfinite(s) && s >= 0) return s;
  }
  return 10.0;
}

Heartbeat::Heartbeat(std::ostream& out)
    : Heartbeat(out, &out == &std::cerr && ::isatty(2) == 1, progressIntervalFromEnv()) {}

Heartbeat::Heartbeat(std::ostream& out, bool live, double interval_s)
    : out_(out), live_(live), interval_s_(live ? 0.5 : interval_s), start_(std::chrono::steady_clock::now()) {
  next_ = start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                       std::chrono::duration<double>(live ? 2.0 : interval_s_));
}

bool Heartbeat::due() {
  if (interval_s_ <= 0 && !live_) return false;
  const auto now = std::chrono::steady_clock::now();
  if (now < next_) return false;
  next_ = now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(interval_s_));
  return true;
}

void Heartbeat::show(const std::string& line) {
  if (live_) out_ << '\r' << line << "\033[K" << std::flush;
  else out_ << line << '\n' << std::flush;
  shown_ = true;
}

void Heartbeat::close() {
  if (live_ && shown_) out_ << '\n' << std::flush;
  shown_ = false;
}

double Heartbeat::wallSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::string Heartbeat::timing(double done, double total) const {
  const double wall = wallSeconds();
  std::ostringstream s;
  s << clockText(wall) << " wall";
  if (done > 0 && total > done) s << ", ETA " << clockText(wall / done * (total - done)) << " wall";
  return s.str();
}

}  // namespace amos::sim
