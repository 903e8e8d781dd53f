// The serial link's data: slot map, servo byte ranges, sensor channels and scalings.
//
// Everything that describes the real AMOS II board lives in data/amos2_serial.json; this is its
// in-memory form. loadSerialConfig() validates every field and throws std::runtime_error naming
// the file and the field ("amos2_serial.json: motors.TR0.slot: 33 is outside 1..32").
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "robot/RobotIO.h"

namespace amos::bridge {

constexpr int kChannels = 32;          // sensor channels in one answer (1-based on the board)
constexpr int kSlots = 32;             // servo slots in one motor frame (1-based on the board)
constexpr int kAnswerBytes = kChannels + 1;   // 32 channels + sync
constexpr int kMotorFrameBytes = kSlots + 2;  // command byte + 32 slots + sync

// One servo: where its byte goes and how a command maps onto it.
struct MotorSlot {
  int slot = 0;            // 1..32
  int min_byte = 0;        // byte for command -1 (after trim); may be larger than max_byte
  int max_byte = 0;        // byte for command +1
  double trim = 0.0;       // added to the command before clipping (original: -0.1 on CTr)
  int lowByte() const { return min_byte < max_byte ? min_byte : max_byte; }
  int highByte() const { return min_byte < max_byte ? max_byte : min_byte; }
};

// value = clip((raw - lo) / (hi - lo), 0, 1); hi < lo is allowed (US).
struct LinearSensor {
  int channel = 0;  // 1..32
  double lo = 0.0, hi = 1.0;
};

// ZAP 25 current sensor on an 8-bit ADC: I = (raw*ref/counts - offset)/sensitivity [A].
struct CurrentSensor {
  int channel = 0;
  double adc_ref_v = 5.0;
  double adc_counts = 256.0;
  double offset_v = 2.5;
  double sensitivity_v_per_a = 0.037;
  double amps(int raw) const { return (raw * adc_ref_v / adc_counts - offset_v) / sensitivity_v_per_a; }
  // Inverse of amps(), rounded and clamped to 0..255; NaN gives the zero-current byte.
  std::uint8_t raw(double amps) const;
};

// Inclinometer axis; calibrated == false means angle unknown (NaN).
struct InclinometerAxis {
  int channel = 0;
  bool calibrated = false;
  double zero_raw = 128.0;
  double rad_per_count = 0.0;
};

// A channel that must lie in [min, max] for a sensor answer to be accepted.
struct PlausibleRange {
  int channel = 0;
  int min = 0, max = 255;
};

struct SerialConfig {
  std::string source;  // file name, for messages

  // Link.
  std::string device = "/dev/ttyUSB0";
  int baud = 57600;

  // Protocol bytes.
  std::uint8_t request_byte0 = 0x02, request_byte1 = 0x00;
  int request_pad_to = 2;  // total request length; zero padding after the two bytes
  std::uint8_t motor_command_byte = 0x01;
  std::uint8_t sync_byte = 0x00;
  std::uint8_t unused_slot_byte = 128;

  // Motors in amos motor order (TR0 .. FL2, BJ).
  std::array<MotorSlot, kMotors> motors{};
  std::array<double, kMotors> safe_posture{};

  // Sensors.
  std::array<LinearSensor, kLegs> foot{};  // leg order R0 R1 R2 L0 L1 L2
  std::array<LinearSensor, 2> us{};        // [0] right, [1] left
  std::array<LinearSensor, kLegs> ir{};
  CurrentSensor current{};
  InclinometerAxis incl_x{}, incl_y{};     // x -> roll, y -> pitch
  std::vector<std::pair<std::string, int>> other_channels;  // names for logs
  std::vector<PlausibleRange> plausibility;
  std::uint8_t idle_raw = 0;
  double supply_voltage_v = 5.0;

  // Slot (1..32) -> motor index, or -1 for an unused slot.
  std::array<int, kSlots + 1> motorOfSlot() const;
  // A short name for a channel (1..32) such as "fc_R0", "us_right", "current"; "" if unused.
  std::string channelName(int channel) const;
};

// Reads and validates a data file; throws std::runtime_error naming file and field.
SerialConfig loadSerialConfig(const std::string& path);
// Same for JSON text already in memory (source_name is used in messages).
SerialConfig parseSerialConfig(const std::string& json_text, const std::string& source_name);
// amos2_serial.json in amos::dataDir() ($AMOS_DATA_DIR, the installed share/amos, or the
// source tree's data/).
std::string defaultSerialConfigPath();

}  // namespace amos::bridge
