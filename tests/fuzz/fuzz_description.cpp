// The robot description loader (model::loadDescription reads a path: the input is written
// to a scratch file). An accepted description must give finite masses and joint ranges.
#include <cmath>

#include "model/Description.h"
#include "robot/RobotIO.h"
#include "tests/fuzz/FuzzUtil.h"

using namespace amos;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = fuzz::writeScratch(data, size, ".json");
  const auto loaded = fuzz::loadOrRefused(path, [&] { return model::loadDescription(path); });
  if (!loaded) return 0;
  const model::Description& d = *loaded;
  AMOS_FUZZ_CHECK(std::isfinite(d.totalMass()) && d.totalMass() > 0);
  // physical ranges (issue 33, class 14); the mounts are what their names say
  AMOS_FUZZ_CHECK(d.trunk.mass >= 1e-4 && d.trunk.mass <= 1000 && d.totalMass() <= 1000 + 6 * 5 * 1000);
  AMOS_FUZZ_CHECK(d.sensors.ir_range <= 10 && d.sensors.us_range <= 10 && d.sensors.ir_distance <= d.legs.foot_distance);
  AMOS_FUZZ_CHECK(d.sensors.us[0].name == "right" && d.sensors.us[1].name == "left");
  for (int m = 0; m < kMotors; ++m) {
    const auto r = d.range(m);
    AMOS_FUZZ_CHECK(r[0] < r[1]);
    for (double c : {-1.0, 0.0, 1.0}) {
      const double a = d.commandToAngle(m, c);
      AMOS_FUZZ_CHECK(std::isfinite(a) && std::abs(d.angleToCommand(m, a) - c) < 1e-9);
    }
  }
  (void)d.servo.reflectedInertia(true);
  return 0;
}
