// Controller checkpoints (control::loadState). An accepted state must be safe to resume:
// a few controller steps from it must not read or write out of bounds.
#include <cmath>
#include <cstdlib>

#include "control/StateIO.h"
#include "tests/fuzz/FuzzUtil.h"

using namespace amos;

// AMOS_FUZZ_WRITE_STATE_SEEDS=DIR writes the seed corpus (checkpoints after 0 and 40
// steps of the default controller) to DIR and exits.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* dir = std::getenv("AMOS_FUZZ_WRITE_STATE_SEEDS")) {
    const control::ControllerConfig cfg;
    control::ControllerState s = control::makeState(cfg);
    control::saveState(std::string(dir) + "/step0.json", s);
    SensorFrame in;
    in.current_a = 0.0;
    for (int k = 0; k < 40; ++k) {
      in.fc.fill(k % 7 < 3 ? 1.0 : 0.0);
      (void)control::step(cfg, s, in);
    }
    control::saveState(std::string(dir) + "/step40.json", s);
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const control::ControllerConfig cfg;
  const std::string& path = fuzz::writeScratch(data, size, ".json");
  const auto loaded = fuzz::loadOrRefused(path, [&] { return control::loadState(path, cfg); });
  if (!loaded) return 0;
  control::ControllerState s = *loaded;
  SensorFrame in;
  in.current_a = 0.0;
  for (int k = 0; k < 3; ++k) {
    in.time_s = k * cfg.control_period_s;
    (void)control::step(cfg, s, in);
  }
  return 0;
}
