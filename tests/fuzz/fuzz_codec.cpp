// Codec decoding of single frames: a 34-byte motor frame (strict/lenient, with/without
// trim), a 33-byte sensor answer (sync, plausibility, scaling), and the encode side fed
// with the decoded values (round trips stay inside the ranges).
#include <array>
#include <cmath>
#include <cstring>

#include "bridge/Codec.h"
#include "tests/fuzz/FuzzUtil.h"

using namespace amos::bridge;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Codec codec(loadSerialConfig(defaultSerialConfigPath()));
  if (size < 1) return 0;
  const std::uint8_t mode = data[0];
  ++data;
  --size;
  std::array<std::uint8_t, kMotorFrameBytes> frame{};
  std::memcpy(frame.data(), data, std::min(size, frame.size()));
  if (mode & 4) frame[0] = codec.config().motor_command_byte;  // get past the first check often
  if (mode & 8) frame[kMotorFrameBytes - 1] = codec.config().sync_byte;
  amos::MotorFrame m;
  std::string why;
  const bool strict = mode & 1, trim = mode & 2;
  if (codec.decodeMotors(frame.data(), &m, &why, strict, trim)) {
    for (double v : m.cmd) AMOS_FUZZ_CHECK(std::isfinite(v) && v >= -2 && v <= 2);
    const MotorBytes again = codec.encodeMotors(m);
    AMOS_FUZZ_CHECK(codec.decodeMotors(again.data(), nullptr, nullptr, true));
  } else {
    AMOS_FUZZ_CHECK(!why.empty());
  }

  std::array<std::uint8_t, kAnswerBytes> answer{};
  std::memcpy(answer.data(), data, std::min(size, answer.size()));
  if (Codec::answerSyncOk(answer.data())) {
    const RawSensors raw = Codec::channelsOf(answer.data());
    (void)codec.plausible(raw, &why);
    const amos::SensorFrame s = codec.decodeSensors(raw, 1.0);
    const RawSensors back = codec.encodeSensors(s);
    const amos::SensorFrame s2 = codec.decodeSensors(back, 1.0);
    for (int l = 0; l < amos::kLegs; ++l) {  // within half a count of the channel's scale
      const LinearSensor& ls = codec.config().foot[l];
      AMOS_FUZZ_CHECK(std::abs(s2.fc[l] - s.fc[l]) <= 0.5 / std::abs(ls.hi - ls.lo) + 1e-9);
    }
    (void)codec.encodeAnswer(raw);
  }
  return 0;
}
