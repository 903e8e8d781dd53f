// Progress of an experiment on stderr: runs done / total, failures, elapsed, ETA. On a
// terminal one live line (\r); otherwise one plain line per finished run.
#pragma once

#include <chrono>
#include <mutex>
#include <ostream>
#include <string>

namespace amos::app {

class Progress {
 public:
  // total: runs of this invocation's slice; already: of those, done before (resumed).
  Progress(std::ostream& out, bool live, long total, long already);
  void finished(const std::string& key, const std::string& outcome, bool failed, double wall_s);
  void close();  // ends the live line
  static std::string clock(double seconds);  // H:MM:SS

 private:
  std::ostream& out_;
  bool live_;
  long total_, already_, done_ = 0, failed_ = 0;
  std::chrono::steady_clock::time_point start_;
  std::mutex m_;
};

}  // namespace amos::app
