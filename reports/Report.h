// amos report: the study's tables and figures from result files, as a static bundle
// (index.html, README.md, tables/, figures/ with gnuplot scripts and their CSV data).
// docs/reports.md describes the inputs it recognises and every file of a bundle.
#pragma once

#include <atomic>
#include <stdexcept>

#include <ostream>
#include <string>
#include <vector>

#include "common/StopFlag.h"

namespace amos::reports {

struct ReportOptions {
  std::vector<std::string> inputs;  // results directories and single-run output directories
  std::string out;                  // the bundle directory (replaced atomically)
  std::string description;          // robot description for the climbing picture ("" = the trial's, else default)
  std::string generator = "amos report";  // version string recorded in the bundle's manifest
  std::string gnuplot = "gnuplot";
  bool dirty_build = false;  // made into the repository's results/ by a -dirty build (--allow-dirty): the manifest says so
  // Set (e.g. by a SIGINT/SIGTERM/SIGHUP handler): makeReport stops at its next file and throws
  // Interrupted, having removed the temporary bundle.
  const std::atomic<bool>* stop = nullptr;
};

// One kind with the readers' (common/StopFlag.h), so that a stop while the inputs are read
// ends the command the same way.
struct Interrupted : amos::Interrupted {
  using amos::Interrupted::Interrupted;
};

struct ReportResult {
  std::vector<std::string> made;     // section ids
  std::vector<std::string> notices;  // skipped sections and skipped partial lines
  std::vector<std::string> files;    // relative paths of every file in the bundle, sorted
};

// Builds the bundle in OUT.tmp-XXXXXX and renames it to OUT (an existing bundle is replaced;
// any other existing non-empty OUT is refused). Notices also go to `log`. Throws InputError
// for malformed inputs (message "FILE:LINE: ...") and std::runtime_error otherwise.
ReportResult makeReport(const ReportOptions& options, std::ostream& log);

// Default robot description (AMOS_DATA_DIR environment variable, else the build's data/).
std::string defaultDescriptionPath();

}  // namespace amos::reports
