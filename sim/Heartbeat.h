// Progress of one long computation (a learning run, a long trial) on stderr, so that a
// run of minutes is not silent: on a terminal one live line (\r) rewritten at most twice a
// second; otherwise (a pipe, a log file, a cluster job) one plain line per interval of wall
// time, 10 s by default ($AMOS_PROGRESS_INTERVAL seconds; 0 turns the lines off).
#pragma once

#include <chrono>
#include <ostream>
#include <string>


namespace amos::sim {

class Heartbeat {
 public:
  explicit Heartbeat(std::ostream& out);  // live when `out` is std::cerr and stderr a terminal
  Heartbeat(std::ostream& out, bool live, double interval_s);
  ~Heartbeat() { close(); }
  Heartbeat(const Heartbeat&) = delete;
  Heartbeat& operator=(const Heartbeat&) = delete;

  bool due();                          // a line is due now (reads the clock; cheap)
  void show(const std::string& line);  // prints it (call when due())
  void close();                        // ends a live line
  double wallSeconds() const;          // since construction

  // "... 34 s wall, ETA 0:04:12 wall" for `done` of `total` (simulated seconds).
  std::string timing(double done, double total) const;

 private:
  std::ostream& out_;
  bool live_;
  double interval_s_;
  std::chrono::steady_clock::time_point start_, next_;
  bool shown_ = false;
};

double progressIntervalFromEnv();  // $AMOS_PROGRESS_INTERVAL, default 10 [s]
std::string clockText(double seconds);  // H:MM:SS of a wall time, "?" if negative or not finite

}  // namespace amos::sim
