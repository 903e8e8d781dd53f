// The learned-weights file (control::loadRho1, what --rho1-file reads).
#include <cmath>

#include "control/StateIO.h"
#include "tests/fuzz/FuzzUtil.h"

using namespace amos;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = fuzz::writeScratch(data, size, ".json");
  if (const auto r = fuzz::loadOrRefused(path, [&] { return control::loadRho1(path); }))
    AMOS_FUZZ_CHECK(std::isfinite(r->right) && std::isfinite(r->left));
  return 0;
}
