// Host side of the serial link: bytes from the robot through AnswerFramer (cycles of any
// length, split into reads of any size) and every accepted answer decoded to sensors.
#include <cmath>

#include "bridge/Codec.h"
#include "bridge/Framer.h"
#include "tests/fuzz/FuzzUtil.h"

using namespace amos::bridge;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Codec codec(loadSerialConfig(defaultSerialConfigPath()));
  AnswerFramer f(codec);
  // Layout: [cycle length][read size] bytes... repeated; lengths are taken modulo small
  // numbers so that 33-byte cycles (the valid ones) are common.
  std::size_t i = 0;
  while (i + 2 <= size) {
    const std::size_t cycle = data[i] % 40, chunk = 1 + data[i + 1] % 34;
    i += 2;
    f.beginCycle(data[i - 2] & 3);
    std::size_t left = std::min(cycle, size - i);
    while (left > 0) {
      const std::size_t n = std::min(chunk, left);
      f.push(data + i, n);
      i += n;
      left -= n;
    }
    RawSensors raw{};
    std::string why;
    const AnswerStatus st = f.finish(&raw, &why);
    AMOS_FUZZ_CHECK(st == AnswerStatus::Ok || !why.empty());
    if (st == AnswerStatus::Ok) {
      AMOS_FUZZ_CHECK(codec.plausible(raw));
      const amos::SensorFrame s = codec.decodeSensors(raw, 0.0);
      for (double v : s.fc) AMOS_FUZZ_CHECK(v >= 0 && v <= 1);
      for (double v : s.us) AMOS_FUZZ_CHECK(v >= 0 && v <= 1);
      for (double v : s.ir) AMOS_FUZZ_CHECK(v >= 0 && v <= 1);
      AMOS_FUZZ_CHECK(std::isfinite(codec.currentAmps(raw)));
    }
  }
  const AnswerFramerStats& st = f.stats();
  AMOS_FUZZ_CHECK(st.cycles == st.ok + st.rejected());
  return 0;
}
