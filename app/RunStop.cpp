#include "app/RunStop.h"

#include <csignal>
#include <cstring>

#include "app/BridgeApp.h"
#include "records/AtomicFile.h"
#include "experiments/ResultsStore.h"
#include "common/Plural.h"

namespace amos::app {
namespace {

std::string shellWord(const std::string& w) {
  if (!w.empty() && w.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=/.,:@%") ==
                        std::string::npos)
    return w;
  std::string q = "'";
  for (char c : w) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string resumeCommand(const std::string& exe, const std::vector<std::string>& args) {
  std::string c = shellWord(exe) + " run";
  for (const std::string& a : args) c += " " + shellWord(a);
  return c;
}

int stopRun(nlohmann::json& manifest, const std::string& manifest_path, const StopReport& stop, std::ostream& err) {
  const std::string why = stop.signo ? StopSignals::name(stop.signo) : stop.cause;
  nlohmann::json& session = manifest["sessions"].back();
  session["finished"] = utcNow();
  session["stopped"] = stop.signo ? why : stop.label + ": " + stop.error;
  session["ran"] = stop.ran;
  session["errors"] = stop.failed;
  manifest["finished"] = nullptr;
  manifest["complete"] = false;
  manifest["records"] = stop.recorded;
  for (const std::string& l : stop.errors) err << "amos run: error: " << l << "\n";
  if (!stop.error.empty()) err << "amos run: error: " << stop.error << "\n";
  try {
    records::writeFileAtomic(manifest_path, manifest.dump(2) + "\n");
  } catch (const std::exception& e) {
    // The manifest of the session's start stays (complete false): resuming still works.
    err << "amos run: error: " << e.what() << " (the manifest of this session's start is kept)\n";
  }
  err << "amos run: stopped by " << why << ": " << stop.recorded << "/" << amos::plural(stop.total, "run") << " recorded in "
      << stop.out << " (" << stop.in_flight << "); resume with:\n  " << stop.resume << "\n";
  err.flush();
  return stop.signo ? 128 + stop.signo : 1;
}

}  // namespace amos::app
