// The robot current log of amos validate (bridge::readRobotLog on the CSV of amos robot --log)
// and the control period taken from it (bridge::logPeriod).
#include <cmath>

#include "bridge/RobotLog.h"
#include "tests/fuzz/FuzzUtil.h"

using namespace amos;

namespace {
const bridge::SerialConfig& serialConfig() {
  static const bridge::SerialConfig cfg = bridge::loadSerialConfig(bridge::defaultSerialConfigPath());
  return cfg;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = fuzz::writeScratch(data, size, ".csv");
  bridge::RobotLog log;
  auto loaded = fuzz::loadOrRefused(path + ":", [&] { return bridge::readRobotLog(path, serialConfig()); });  // and line
  if (!loaded) return 0;
  log = std::move(*loaded);
  const std::size_t n = log.t.size();
  AMOS_FUZZ_CHECK(n >= 2 && log.cycle.size() == n && log.fresh.size() == n && log.raw.size() == n &&
                  log.current.size() == n && log.cmd.size() == n && (log.q.empty() || log.q.size() == n));
  for (std::size_t k = 0; k < n; ++k) {
    AMOS_FUZZ_CHECK(std::isfinite(log.t[k]) && (k == 0 || log.t[k] > log.t[k - 1]));
    AMOS_FUZZ_CHECK(log.raw[k] >= 0 && log.raw[k] <= 255 && (log.fresh[k] == 0 || log.fresh[k] == 1));
    AMOS_FUZZ_CHECK(std::isfinite(log.current[k]) && log.cycle[k] >= 0);
  }
  try {
    const double p = bridge::logPeriod(log, path);
    AMOS_FUZZ_CHECK(p >= 1e-3 * 0.99 && p <= 1.0 * 1.01);
  } catch (const std::runtime_error& e) {
    AMOS_FUZZ_CHECK(std::string(e.what()).rfind(path + ":", 0) == 0);
  }
  return 0;
}
