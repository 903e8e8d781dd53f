// The serial data file loader (parseSerialConfig is what loadSerialConfig calls on the
// file's text). An accepted file must make a working codec: every command encodes to a
// frame that decodes again, and the encoded request starts with the request byte.
#include <cmath>
#include <string>

#include "bridge/Codec.h"
#include "bridge/Config.h"
#include "tests/fuzz/FuzzUtil.h"

using namespace amos::bridge;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  SerialConfig cfg;
  try {
    cfg = parseSerialConfig(text, "fuzz.json");
  } catch (const std::runtime_error& e) {
    AMOS_FUZZ_CHECK(std::string(e.what()).rfind("fuzz.json", 0) == 0);  // names the file
    return 0;
  }
  const Codec codec(cfg);
  for (double v : {-1.0, -0.3, 0.0, 0.5, 1.0}) {
    amos::MotorFrame m;
    m.cmd.fill(v);
    const MotorBytes f = codec.encodeMotors(m);
    std::string why;
    AMOS_FUZZ_CHECK(codec.decodeMotors(f.data(), nullptr, &why, true));
  }
  AMOS_FUZZ_CHECK(codec.encodeSensorRequest().at(0) == cfg.request_byte0);
  RawSensors raw{};
  raw.fill(cfg.idle_raw);
  const amos::SensorFrame s = codec.decodeSensors(raw, 0.0);
  for (double v : s.fc) AMOS_FUZZ_CHECK(v >= 0 && v <= 1);
  for (int ch = 1; ch <= kChannels; ++ch) (void)cfg.channelName(ch);
  return 0;
}
