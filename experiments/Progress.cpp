#include "experiments/Progress.h"

#include "sim/Heartbeat.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace amos::app {

Progress::Progress(std::ostream& out, bool live, long total, long already)
    : out_(out), live_(live), total_(total), already_(already), start_(std::chrono::steady_clock::now()) {}

std::string Progress::clock(double s) { return sim::clockText(s); }

void Progress::finished(const std::string& key, const std::string& outcome, bool failed, double wall_s) {
  std::lock_guard<std::mutex> lock(m_);
  ++done_;
  if (failed) ++failed_;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const long remaining = total_ - already_ - done_;
  const double eta = remaining > 0 ? elapsed / double(done_) * double(remaining) : 0.0;
  std::ostringstream line;
  line << "done " << already_ + done_ << "/" << total_ << ", failures " << failed_ << ", elapsed " << clock(elapsed)
       << " wall, ETA " << clock(eta) << " wall";
  if (live_) {
    out_ << "\r" << line.str() << " (last: " << key << " " << outcome << ")\033[K" << std::flush;
  } else {
    char w[32];
    std::snprintf(w, sizeof w, "%.1f", wall_s);
    out_ << line.str() << " | " << key << " " << outcome << " in " << w << " s wall\n" << std::flush;
  }
}

void Progress::close() {
  std::lock_guard<std::mutex> lock(m_);
  if (live_ && done_ > 0) out_ << "\n" << std::flush;
}

}  // namespace amos::app
