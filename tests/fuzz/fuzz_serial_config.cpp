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
  const auto parsed = amos::fuzz::loadOrRefused("fuzz.json", [&] { return parseSerialConfig(text, "fuzz.json"); });
  if (!parsed) return 0;
  const SerialConfig& cfg = *parsed;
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
