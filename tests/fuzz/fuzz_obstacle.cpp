// Obstacle spec strings (model::makeTerrain, what `--obstacle SPEC` is given to). An
// accepted spec must make finite boxes the contact and the sensors can query.
#include <cmath>
#include <stdexcept>

#include "model/Obstacles.h"
#include "tests/fuzz/FuzzUtil.h"

using namespace amos;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return 0;
  const std::string spec(reinterpret_cast<const char*>(data), size);
  model::Terrain t;
  try {
    t = model::makeTerrain(spec, 0.2);
  } catch (const std::invalid_argument& e) {
    AMOS_FUZZ_CHECK(*e.what() != '\0');
    return 0;
  }
  AMOS_FUZZ_CHECK(std::isfinite(t.faceX));
  for (const model::Box& b : t.boxes())
    for (int k = 0; k < 3; ++k) AMOS_FUZZ_CHECK(std::isfinite(b.lo[k]) && std::isfinite(b.hi[k]) && b.half[k] > 0);
  for (double x : {-1.0, 0.0, 0.5, 1.0, 2.0, 5.0}) {
    const double h = t.heightAt(x, 0.1);
    AMOS_FUZZ_CHECK(std::isfinite(h) && h >= 0);
    const double r = t.rayCast(SimTK::Vec3(x, 0, 0.1), SimTK::Vec3(1, 0, 0), 2.0);
    AMOS_FUZZ_CHECK(r >= 0 && r <= 2.0);
    model::Penetration p;
    for (int s = 0; s < t.surfaceCount(); ++s) (void)t.penetration(s, SimTK::Vec3(x, 0, 0.05), 0.02, p);
  }
  return 0;
}
