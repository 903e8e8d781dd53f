// Robot side of the serial link: bytes from the host through CommandParser (strict and
// lenient), split into reads of any size, with occasional dropPartial() (a silence).
#include <cmath>
#include <vector>

#include "bridge/Codec.h"
#include "bridge/Framer.h"
#include "tests/fuzz/FuzzUtil.h"

using namespace amos::bridge;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Codec codec(loadSerialConfig(defaultSerialConfigPath()));
  if (size < 1) return 0;
  const bool strict = data[0] & 1;
  const std::size_t chunk = 1 + (data[0] >> 1) % 40;
  CommandParser p(codec, strict);
  std::vector<ParsedCommand> out;
  std::size_t consumed = 0;
  for (std::size_t i = 1; i < size; i += chunk) {
    const std::size_t n = std::min(chunk, size - i);
    p.push(data + i, n, out);
    consumed += n;
    // A 0xFF 0xFE pair marks a silence: the responder forgets the partial frame.
    if (n >= 2 && data[i] == 0xFF && data[i + 1] == 0xFE) p.dropPartial();
    AMOS_FUZZ_CHECK(p.pending() <= consumed);
  }
  for (const ParsedCommand& c : out) {
    if (c.kind != ParsedCommand::Kind::Motor) continue;
    for (double v : c.motors.cmd) AMOS_FUZZ_CHECK(std::isfinite(v) && v >= -1 && v <= 1);
    // An accepted frame re-encodes to a frame the parser accepts again.
    const MotorBytes again = codec.encodeMotors(c.motors);
    AMOS_FUZZ_CHECK(codec.decodeMotors(again.data(), nullptr, nullptr, strict));
  }
  const CommandParserStats& st = p.stats();
  AMOS_FUZZ_CHECK(st.requests + st.motor_frames == out.size());
  return 0;
}
