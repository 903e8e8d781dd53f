// Bytes on the wire <-> amos frames, for both ends of the link.
//
//   host -> robot  sensor request  request_byte0 request_byte1, zero padded to request_pad_to
//   robot -> host  sensor answer   32 channel bytes (channel 1 first), sync 0x00      (33 bytes)
//   host -> robot  motor frame     motor_command_byte, 32 slot bytes (slot 1 first), 0x00 (34)
//
// Position byte for motor i:  m' = clip(m + trim_i, -1, 1),
//                             byte = round(((m'+1)/2)·(max_i − min_i) + min_i)
// (the original truncated instead of rounding; the difference is at most one count).
// Unused slots carry unused_slot_byte (128, as the original initialised them).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "bridge/Config.h"
#include "robot/RobotIO.h"

namespace amos::bridge {

// The 32 sensor channels as received; raw[0] is channel 1.
using RawSensors = std::array<std::uint8_t, kChannels>;
using AnswerBytes = std::array<std::uint8_t, kAnswerBytes>;
using MotorBytes = std::array<std::uint8_t, kMotorFrameBytes>;

class Codec {
 public:
  explicit Codec(SerialConfig cfg);
  const SerialConfig& config() const { return cfg_; }

  // ---- motor frames ----
  // Byte for one motor. NaN commands are treated as 0 (mid range); the caller counts them.
  std::uint8_t positionByte(int motor, double m) const;
  // The command a servo byte stands for, in [-1, 1], trim included (what the servo does).
  double positionCommand(int motor, std::uint8_t byte) const;
  MotorBytes encodeMotors(const MotorFrame& m) const;
  // Checks structure (command byte, no 0x00 inside, sync) and every mapped slot's range;
  // strict_unused also requires unused slots to hold unused_slot_byte. On failure returns
  // false and, if why != nullptr, a reason. On success *out holds the servo commands
  // (trim included). With remove_trim the trim is subtracted again (controller's command;
  // exact only where the original command was not clipped).
  bool decodeMotors(const std::uint8_t* frame, MotorFrame* out, std::string* why = nullptr,
                    bool strict_unused = true, bool remove_trim = false) const;
  // Half the quantisation step of motor i in command units (max error of a round trip).
  double commandResolution(int motor) const;

  // ---- sensor request ----
  std::vector<std::uint8_t> encodeSensorRequest() const;

  // ---- sensor answers ----
  AnswerBytes encodeAnswer(const RawSensors& raw) const;
  // Structure only (sync at the end); plausibility is checked separately.
  static bool answerSyncOk(const std::uint8_t* answer33) { return answer33[kAnswerBytes - 1] == 0x00; }
  static RawSensors channelsOf(const std::uint8_t* answer33);
  // Every configured plausibility range holds; otherwise false with a reason.
  bool plausible(const RawSensors& raw, std::string* why = nullptr) const;

  // Scaled sensors. fc/us/ir in [0, 1]; current_a from the ZAP 25 channel; roll/pitch from a
  // calibrated inclinometer, else NaN; joint angles and yaw NaN (the board reports neither).
  SensorFrame decodeSensors(const RawSensors& raw, double time_s) const;
  // Inverse for the robot side / emulator: fc/us/ir/current (and a calibrated inclinometer)
  // into their channels, every other channel idle_raw. Values are clipped to the ranges.
  RawSensors encodeSensors(const SensorFrame& s) const;

  std::uint8_t rawCurrent(const RawSensors& raw) const { return raw[cfg_.current.channel - 1]; }
  double currentAmps(const RawSensors& raw) const { return cfg_.current.amps(rawCurrent(raw)); }

  static double scaleLinear(const LinearSensor& s, int raw);
  static std::uint8_t unscaleLinear(const LinearSensor& s, double value);

 private:
  SerialConfig cfg_;
  std::array<int, kSlots + 1> motor_of_slot_{};
};

}  // namespace amos::bridge
