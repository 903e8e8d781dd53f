// Shared pieces of the serial-link subcommands (amos emulate, robot, log, validate):
// Ctrl-C / SIGTERM / SIGHUP handling, fault-injection options, data-file options.
#pragma once

#include <atomic>
#include <csignal>
#include <string>

#include "app/Cli.h"
#include "bridge/Config.h"
#include "bridge/Responder.h"

namespace amos::app {

// Installs SIGINT, SIGTERM and SIGHUP handlers that only set a flag (no SA_RESTART, so
// blocking calls see EINTR; the serial port retries them and the loops look at the flag once
// per cycle). SIGHUP (the terminal or the ssh session lost) is a stop like the others: its
// default would kill the process without the safe posture, the manifest or the link's
// removal. SIGPIPE is ignored while it lives. Restores the previous handlers on destruction.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  static bool requested() { return flag().load(); }
  static int signal() { return signo_; }
  static const char* name(int signo);  // "SIGINT", "SIGTERM", "SIGHUP" or "a signal"
  static std::atomic<bool>& flag();

 private:
  static void handler(int sig);
  static volatile std::sig_atomic_t signo_;
  struct sigaction old_int_ {}, old_term_ {}, old_hup_ {}, old_pipe_ {};
};

// --serial-config FILE (default data/amos2_serial.json).
void addSerialConfigOption(po::options_description& o);
bridge::SerialConfig serialConfigFromOptions(const po::variables_map& vm);

// Fault options of amos emulate: --inject SPEC and the single flags (--noise-bytes RATE,
// --drop-bytes RATE, --delay-ms MS, --delay-prob P, --silence RATE, --rx-drop RATE,
// --disconnect-after S). SPEC = comma-separated key=value with the same keys:
// noise, noise-max, drop, delay, delay-prob, silence, rx-drop, disconnect-after.
void addFaultOptions(po::options_description& o);
bridge::FaultInjection faultsFromOptions(const po::variables_map& vm, std::uint32_t seed, const std::string& cmd);
std::string faultHelp();

}  // namespace amos::app
