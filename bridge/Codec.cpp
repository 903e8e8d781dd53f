#include "bridge/Codec.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace amos::bridge {

namespace {
double clip(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }
std::uint8_t roundByte(double v) {
  if (!(v > 0.0)) return 0;
  if (v >= 255.0) return 255;
  return static_cast<std::uint8_t>(std::lround(v));
}
const double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

Codec::Codec(SerialConfig cfg) : cfg_(std::move(cfg)), motor_of_slot_(cfg_.motorOfSlot()) {}

std::uint8_t Codec::positionByte(int motor, double m) const {
  const MotorSlot& s = cfg_.motors[motor];
  if (std::isnan(m)) m = 0.0;
  const double mc = clip(m + s.trim, -1.0, 1.0);
  const double b = (mc + 1.0) / 2.0 * (s.max_byte - s.min_byte) + s.min_byte;
  // Rounding keeps b inside [low, high] because both ends are integers.
  std::uint8_t byte = roundByte(b);
  // Never send the motor command byte as a position: the robot side could take it for the
  // start of a frame (BJ's range ends at 1 = 0x01). Move one count into the range instead.
  if (byte == cfg_.motor_command_byte) byte = static_cast<std::uint8_t>(byte == s.lowByte() ? byte + 1 : byte - 1);
  return byte;
}

double Codec::positionCommand(int motor, std::uint8_t byte) const {
  const MotorSlot& s = cfg_.motors[motor];
  return clip(2.0 * (byte - s.min_byte) / double(s.max_byte - s.min_byte) - 1.0, -1.0, 1.0);
}

double Codec::commandResolution(int motor) const {
  const MotorSlot& s = cfg_.motors[motor];
  return 1.0 / std::abs(s.max_byte - s.min_byte);  // half of 2/|range|
}

MotorBytes Codec::encodeMotors(const MotorFrame& m) const {
  MotorBytes f;
  f.fill(cfg_.unused_slot_byte);
  f[0] = cfg_.motor_command_byte;
  f[kMotorFrameBytes - 1] = cfg_.sync_byte;
  for (int i = 0; i < kMotors; ++i) f[cfg_.motors[i].slot] = positionByte(i, m.cmd[i]);
  return f;
}

bool Codec::decodeMotors(const std::uint8_t* f, MotorFrame* out, std::string* why, bool strict_unused,
                         bool remove_trim) const {
  auto fail = [&](const std::string& w) {
    if (why) *why = w;
    return false;
  };
  if (f[0] != cfg_.motor_command_byte) return fail("first byte is not the motor command byte");
  if (f[kMotorFrameBytes - 1] != cfg_.sync_byte) return fail("no sync byte at the end");
  for (int slot = 1; slot <= kSlots; ++slot) {
    if (f[slot] == cfg_.sync_byte) return fail("sync byte inside the frame (slot " + std::to_string(slot) + ")");
    const int m = motor_of_slot_[slot];
    if (m < 0) {
      if (strict_unused && f[slot] != cfg_.unused_slot_byte)
        return fail("unused slot " + std::to_string(slot) + " holds " + std::to_string(f[slot]));
    } else {
      const MotorSlot& s = cfg_.motors[m];
      if (f[slot] < s.lowByte() || f[slot] > s.highByte())
        return fail("slot " + std::to_string(slot) + " (" + motorName(m) + ") byte " + std::to_string(f[slot]) +
                    " outside " + std::to_string(s.lowByte()) + ".." + std::to_string(s.highByte()));
    }
  }
  if (out) {
    for (int i = 0; i < kMotors; ++i) {
      double c = positionCommand(i, f[cfg_.motors[i].slot]);
      if (remove_trim) c -= cfg_.motors[i].trim;
      out->cmd[i] = c;
    }
  }
  return true;
}

std::vector<std::uint8_t> Codec::encodeSensorRequest() const {
  std::vector<std::uint8_t> r(static_cast<size_t>(std::max(2, cfg_.request_pad_to)), 0x00);
  r[0] = cfg_.request_byte0;
  r[1] = cfg_.request_byte1;
  return r;
}

AnswerBytes Codec::encodeAnswer(const RawSensors& raw) const {
  AnswerBytes a;
  std::copy(raw.begin(), raw.end(), a.begin());
  a[kAnswerBytes - 1] = cfg_.sync_byte;
  return a;
}

RawSensors Codec::channelsOf(const std::uint8_t* answer) {
  RawSensors r;
  std::copy(answer, answer + kChannels, r.begin());
  return r;
}

bool Codec::plausible(const RawSensors& raw, std::string* why) const {
  for (const PlausibleRange& p : cfg_.plausibility) {
    const int v = raw[p.channel - 1];
    if (v < p.min || v > p.max) {
      if (why)
        *why = "channel " + std::to_string(p.channel) + " = " + std::to_string(v) + " outside " +
               std::to_string(p.min) + ".." + std::to_string(p.max);
      return false;
    }
  }
  return true;
}

double Codec::scaleLinear(const LinearSensor& s, int raw) { return clip((raw - s.lo) / (s.hi - s.lo), 0.0, 1.0); }

std::uint8_t Codec::unscaleLinear(const LinearSensor& s, double v) {
  if (std::isnan(v)) v = 0.0;
  return roundByte(s.lo + clip(v, 0.0, 1.0) * (s.hi - s.lo));
}

SensorFrame Codec::decodeSensors(const RawSensors& raw, double time_s) const {
  SensorFrame s;
  s.time_s = time_s;
  for (int l = 0; l < kLegs; ++l) {
    s.fc[l] = scaleLinear(cfg_.foot[l], raw[cfg_.foot[l].channel - 1]);
    s.ir[l] = scaleLinear(cfg_.ir[l], raw[cfg_.ir[l].channel - 1]);
  }
  for (int k = 0; k < 2; ++k) s.us[k] = scaleLinear(cfg_.us[k], raw[cfg_.us[k].channel - 1]);
  s.joint.fill(kNaN);
  auto angle = [&](const InclinometerAxis& a) {
    return a.calibrated ? (raw[a.channel - 1] - a.zero_raw) * a.rad_per_count : kNaN;
  };
  s.roll = angle(cfg_.incl_x);
  s.pitch = angle(cfg_.incl_y);
  s.yaw = kNaN;
  s.current_a = currentAmps(raw);
  return s;
}

RawSensors Codec::encodeSensors(const SensorFrame& s) const {
  RawSensors r;
  r.fill(cfg_.idle_raw);
  for (int l = 0; l < kLegs; ++l) {
    r[cfg_.foot[l].channel - 1] = unscaleLinear(cfg_.foot[l], s.fc[l]);
    r[cfg_.ir[l].channel - 1] = unscaleLinear(cfg_.ir[l], s.ir[l]);
  }
  for (int k = 0; k < 2; ++k) r[cfg_.us[k].channel - 1] = unscaleLinear(cfg_.us[k], s.us[k]);
  r[cfg_.current.channel - 1] = cfg_.current.raw(s.current_a);
  auto axis = [&](const InclinometerAxis& a, double angle) {
    if (a.calibrated && std::isfinite(angle)) r[a.channel - 1] = roundByte(a.zero_raw + angle / a.rad_per_count);
  };
  axis(cfg_.incl_x, s.roll);
  axis(cfg_.incl_y, s.pitch);
  return r;
}

}  // namespace amos::bridge
