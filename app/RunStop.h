// The end of an `amos run` stopped early, by SIGINT/SIGTERM/SIGHUP, a failed write (disk full),
// no memory or no worker thread that could start:
// the manifest marked incomplete (written atomically), and on stderr what was done and the
// exact command that resumes.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

namespace amos::app {

struct StopReport {
  int signo = 0;            // the signal, or 0
  std::string error;        // without a signal: what stopped the run (the failed write, ...)
  std::string cause = "a failed write";  // for "stopped by ..."
  std::string label = "write error";     // the session's "stopped": "LABEL: ERROR"
  std::string in_flight = "runs in flight were dropped";
  std::vector<std::string> errors;  // runs that failed before the stop
  long recorded = 0, total = 0;     // records in the directory / runs of the slice
  long ran = 0, failed = 0;         // of this session
  std::string out, resume;
};

// Updates the manifest (complete false, finished null, the session's stop), prints the
// report; returns the exit code: 128 + signo after a signal, else 1.
int stopRun(nlohmann::json& manifest, const std::string& manifest_path, const StopReport& stop, std::ostream& err);

// EXE run ARGS..., each word quoted for a POSIX shell where needed.
std::string resumeCommand(const std::string& exe, const std::vector<std::string>& args);

}  // namespace amos::app
