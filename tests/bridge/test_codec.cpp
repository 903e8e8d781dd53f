#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "BridgeTestUtil.h"
#include "bridge/Codec.h"

using namespace amos;
using namespace amos::bridge;

namespace {
const Codec& codec() {
  static const Codec c(test::defaultConfig());
  return c;
}
int slotOf(int motor) { return codec().config().motors[motor].slot; }
}  // namespace

TEST(Codec, MotorFrameLayout) {
  MotorFrame m;
  const MotorBytes f = codec().encodeMotors(m);
  EXPECT_EQ(f.size(), 34u);
  EXPECT_EQ(f[0], 0x01);
  EXPECT_EQ(f[33], 0x00);
  const auto mos = codec().config().motorOfSlot();
  for (int s = 1; s <= 32; ++s) {
    EXPECT_NE(f[s], 0x00) << "slot " << s;
    if (mos[s] < 0) {
      EXPECT_EQ(f[s], 128) << "unused slot " << s;
    }
  }
}

TEST(Codec, PositionBytesAtTheEnds) {
  const Codec& c = codec();
  for (int i = 0; i < kMotors; ++i)
    for (double m = -1.0; m <= 1.0; m += 0.001) ASSERT_NE(c.positionByte(i, m), 0x01) << motorName(i);
  // m = -1 -> min, m = +1 -> max (after trim; CTr has trim -0.1).
  EXPECT_EQ(c.positionByte(motorIndex(JointKind::TC, R0), -1.0), 243);
  EXPECT_EQ(c.positionByte(motorIndex(JointKind::TC, R0), 1.0), 6);
  EXPECT_EQ(c.positionByte(motorIndex(JointKind::TC, L0), -1.0), 9);
  EXPECT_EQ(c.positionByte(motorIndex(JointKind::TC, L0), 1.0), 243);
  EXPECT_EQ(c.positionByte(18, -1.0), 250);
  // BJ's +1 end is byte 1 = the motor command byte: sent as 2 instead (one count).
  EXPECT_EQ(c.positionByte(18, 1.0), 2);
  EXPECT_EQ(c.positionByte(motorIndex(JointKind::FTi, R0), 1.0), 10);
  // Clipping.
  EXPECT_EQ(c.positionByte(18, 7.0), 2);
  EXPECT_EQ(c.positionByte(18, -7.0), 250);
  EXPECT_EQ(c.positionByte(18, INFINITY), 2);
  // NaN -> mid range.
  EXPECT_EQ(c.positionByte(18, std::nan("")), c.positionByte(18, 0.0));
  // Mid: ((0+1)/2)*(1-250)+250 = 125.5 -> rounds to 126 (the original truncated to 125).
  EXPECT_EQ(c.positionByte(18, 0.0), 126);
  // Trim on CTr: CR0 (6 -> 250) at m = 0 is m' = -0.1: 0.45*244+6 = 115.8 -> 116.
  EXPECT_EQ(c.positionByte(motorIndex(JointKind::CTr, R0), 0.0), 116);
  EXPECT_EQ(c.positionByte(motorIndex(JointKind::CTr, R0), 1.0), 238);   // m' = 0.9: 0.95*244+6 = 237.8
  EXPECT_EQ(c.positionByte(motorIndex(JointKind::CTr, R0), -1.0), 6);    // clipped at -1
}

TEST(Codec, MotorRoundTrips) {
  const Codec& c = codec();
  // Every byte in a slot's range decodes to a command that encodes to the same byte.
  for (int i = 0; i < kMotors; ++i) {
    const MotorSlot& s = c.config().motors[i];
    for (int b = s.lowByte(); b <= s.highByte(); ++b) {
      const double m = c.positionCommand(i, static_cast<std::uint8_t>(b)) - s.trim;
      if (m < -1.0 || m > 1.0) continue;  // not reachable through the trim
      if (b == c.config().motor_command_byte) continue;  // never sent (see PositionBytesAtTheEnds)
      EXPECT_EQ(c.positionByte(i, m), b) << motorName(i) << " byte " << b;
    }
  }
  // Commands survive encode -> decode within half a quantisation step.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 500; ++k) {
    MotorFrame m;
    for (double& v : m.cmd) v = u(rng);
    const MotorBytes f = c.encodeMotors(m);
    MotorFrame servo, ctrl;
    std::string why;
    ASSERT_TRUE(c.decodeMotors(f.data(), &servo, &why)) << why;
    ASSERT_TRUE(c.decodeMotors(f.data(), &ctrl, &why, true, /*remove_trim=*/true)) << why;
    for (int i = 0; i < kMotors; ++i) {
      const double trim = c.config().motors[i].trim;
      const double expect = std::max(-1.0, std::min(1.0, m.cmd[i] + trim));
      // One extra count where the command byte was avoided.
      const int b = f[c.config().motors[i].slot];
      const bool nudged = b == c.config().motor_command_byte + 1 || b == c.config().motor_command_byte - 1;
      const double tol = c.commandResolution(i) * (nudged ? 3.0 : 1.0) + 1e-12;
      EXPECT_NEAR(servo.cmd[i], expect, tol) << motorName(i);
      if (m.cmd[i] + trim >= -1.0 && m.cmd[i] + trim <= 1.0) {
        EXPECT_NEAR(ctrl.cmd[i], m.cmd[i], tol) << motorName(i);
      }
    }
  }
}

TEST(Codec, MotorDecodeRejectsBadFrames) {
  const Codec& c = codec();
  MotorFrame m;
  const MotorBytes good = c.encodeMotors(m);
  std::string why;
  ASSERT_TRUE(c.decodeMotors(good.data(), nullptr, &why)) << why;
  MotorBytes f = good;
  f[0] = 0x02;
  EXPECT_FALSE(c.decodeMotors(f.data(), nullptr, &why));
  f = good;
  f[33] = 0x05;
  EXPECT_FALSE(c.decodeMotors(f.data(), nullptr, &why));
  f = good;
  f[slotOf(0)] = 0x00;
  EXPECT_FALSE(c.decodeMotors(f.data(), nullptr, &why));
  EXPECT_NE(why.find("sync byte inside"), std::string::npos);
  f = good;
  f[slotOf(motorIndex(JointKind::FTi, R0))] = 200;  // FR0 range 10..180
  EXPECT_FALSE(c.decodeMotors(f.data(), nullptr, &why));
  EXPECT_NE(why.find("FR0"), std::string::npos);
  f = good;
  f[2] = 77;  // unused slot
  EXPECT_FALSE(c.decodeMotors(f.data(), nullptr, &why));
  EXPECT_TRUE(c.decodeMotors(f.data(), nullptr, &why, /*strict_unused=*/false));
}

TEST(Codec, SensorRequestIsPaddedWithZeros) {
  const std::vector<std::uint8_t> r = codec().encodeSensorRequest();
  ASSERT_EQ(r.size(), static_cast<size_t>(codec().config().request_pad_to));
  EXPECT_EQ(r[0], 0x02);
  EXPECT_EQ(r[1], 0x00);
  for (size_t i = 2; i < r.size(); ++i) EXPECT_EQ(r[i], 0x00);
}

TEST(Codec, AnswerLayout) {
  RawSensors raw;
  for (int i = 0; i < kChannels; ++i) raw[i] = static_cast<std::uint8_t>(i * 7);
  const AnswerBytes a = codec().encodeAnswer(raw);
  ASSERT_EQ(a.size(), 33u);
  EXPECT_EQ(a[32], 0x00);
  EXPECT_TRUE(Codec::answerSyncOk(a.data()));
  EXPECT_EQ(Codec::channelsOf(a.data()), raw);
}

TEST(Codec, SensorScalingMatchesTheOriginal) {
  const Codec& c = codec();
  RawSensors raw;
  raw.fill(0);
  auto ch = [&](int channel) -> std::uint8_t& { return raw[channel - 1]; };
  ch(1) = 1;     // US right: (1-132)/(1-132) = 1
  ch(2) = 200;   // US left: >= 132 -> 0
  ch(13) = 52;   // foot R0: (52-15)/75
  ch(11) = 200;  // foot R1: clipped to 1
  ch(9) = 10;    // foot R2: clipped to 0
  ch(27) = 40;   // IR R0: (40-1)/79
  ch(28) = 30;   // IR R1: (30-5)/50
  ch(29) = 150;  // current: (150*5/256 - 2.5)/0.037
  const SensorFrame s = c.decodeSensors(raw, 1.5);
  EXPECT_DOUBLE_EQ(s.time_s, 1.5);
  EXPECT_DOUBLE_EQ(s.us[0], 1.0);
  EXPECT_DOUBLE_EQ(s.us[1], 0.0);
  EXPECT_DOUBLE_EQ(s.fc[R0], (52.0 - 15.0) / 75.0);
  EXPECT_DOUBLE_EQ(s.fc[R1], 1.0);
  EXPECT_DOUBLE_EQ(s.fc[R2], 0.0);
  EXPECT_DOUBLE_EQ(s.ir[R0], 39.0 / 79.0);
  EXPECT_DOUBLE_EQ(s.ir[R1], 25.0 / 50.0);
  EXPECT_NEAR(s.current_a, (150.0 * 5.0 / 256.0 - 2.5) / 0.037, 1e-12);
  EXPECT_NEAR(c.config().current.amps(128), 0.0, 1e-12);
  // US: 131 is just inside the range, 132 and 0 are the ends.
  ch(1) = 131;
  EXPECT_DOUBLE_EQ(c.decodeSensors(raw, 0).us[0], 1.0 / 131.0);
  ch(1) = 132;
  EXPECT_DOUBLE_EQ(c.decodeSensors(raw, 0).us[0], 0.0);
  ch(1) = 0;
  EXPECT_DOUBLE_EQ(c.decodeSensors(raw, 0).us[0], 1.0);  // clipped (the original gave 1.0076)
  // Not measured by the board.
  EXPECT_TRUE(std::isnan(s.joint[0]));
  EXPECT_TRUE(std::isnan(s.roll));  // inclinometer not calibrated in the data file
  EXPECT_TRUE(std::isnan(s.yaw));
}

TEST(Codec, SensorRoundTrips) {
  const Codec& c = codec();
  const SerialConfig& cfg = c.config();
  // Raw -> frame -> raw is exact for every raw value inside each sensor's calibrated range.
  for (int l = 0; l < kLegs; ++l) {
    for (const LinearSensor* s : {&cfg.foot[l], &cfg.ir[l]}) {
      const int lo = static_cast<int>(std::min(s->lo, s->hi)), hi = static_cast<int>(std::max(s->lo, s->hi));
      for (int v = lo; v <= hi; ++v)
        EXPECT_EQ(Codec::unscaleLinear(*s, Codec::scaleLinear(*s, v)), v) << "channel " << s->channel;
    }
  }
  for (int v = 1; v <= 132; ++v) EXPECT_EQ(Codec::unscaleLinear(cfg.us[0], Codec::scaleLinear(cfg.us[0], v)), v);
  for (int v = 0; v < 256; ++v) {
    RawSensors raw{};
    raw[cfg.current.channel - 1] = static_cast<std::uint8_t>(v);
    EXPECT_EQ(cfg.current.raw(c.currentAmps(raw)), v);
  }
  // Frame -> raw -> frame within one count.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 300; ++k) {
    SensorFrame s;
    for (double& v : s.fc) v = u(rng);
    for (double& v : s.ir) v = u(rng);
    for (double& v : s.us) v = u(rng);
    s.current_a = 20.0 * u(rng) - 2.0;
    const RawSensors raw = c.encodeSensors(s);
    const SensorFrame d = c.decodeSensors(raw, 0.0);
    for (int l = 0; l < kLegs; ++l) {
      EXPECT_NEAR(d.fc[l], s.fc[l], 0.5 / std::abs(cfg.foot[l].hi - cfg.foot[l].lo) + 1e-12);
      EXPECT_NEAR(d.ir[l], s.ir[l], 0.5 / std::abs(cfg.ir[l].hi - cfg.ir[l].lo) + 1e-12);
    }
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(d.us[j], s.us[j], 0.5 / 131.0 + 1e-12);
    EXPECT_NEAR(d.current_a, s.current_a, 0.5 * 5.0 / 256.0 / 0.037 + 1e-9);
    // Channels SensorFrame does not carry hold idle_raw.
    EXPECT_EQ(raw[3 - 1], cfg.idle_raw);
  }
  // NaN current -> the zero-current byte.
  SensorFrame s;
  EXPECT_EQ(c.encodeSensors(s)[cfg.current.channel - 1], 128);
}

TEST(Codec, Plausibility) {
  const Codec& c = codec();
  RawSensors raw{};
  raw[28] = 128;
  std::string why;
  EXPECT_TRUE(c.plausible(raw, &why));
  raw[28] = 20;
  EXPECT_FALSE(c.plausible(raw, &why));
  EXPECT_NE(why.find("channel 29"), std::string::npos);
}
