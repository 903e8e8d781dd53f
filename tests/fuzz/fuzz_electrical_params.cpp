// The energetics parameter file (energetics::parseElectricalParams on the parsed JSON, as
// loadElectricalParams does). Accepted parameters must make a servo model with finite,
// physical constants.
#include <cmath>

#include <nlohmann/json.hpp>

#include "energetics/ServoElectrical.h"
#include "tests/fuzz/FuzzUtil.h"

using namespace amos;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(data, data + size);
  } catch (const nlohmann::json::exception&) {
    return 0;
  }
  energetics::ElectricalParams p;
  try {
    p = energetics::parseElectricalParams(j, "fuzz.json");
  } catch (const std::runtime_error& e) {
    AMOS_FUZZ_CHECK(std::string(e.what()).find("fuzz.json") != std::string::npos);
    return 0;
  }
  for (int m : {0, 18}) {
    const energetics::ServoElectricalModel s(p.servoFor(m), p.quiescent_current_a);
    const double i = s.steadySupplyCurrent(0.5, 1.0);
    AMOS_FUZZ_CHECK(std::isfinite(i));
    AMOS_FUZZ_CHECK(std::isfinite(s.currentRate(0.1, 0.5, 1.0)));
  }
  return 0;
}
