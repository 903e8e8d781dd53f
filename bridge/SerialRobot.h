// amos::RobotIO over the serial link to the real AMOS II.
//
// One advance() is one control cycle, paced to controlPeriod() (default 1/27 s) on the
// monotonic clock:
//   discard stale input -> write the motor frame -> write the sensor request ->
//   read the answer until the cycle's deadline (plus a short settle window for extra bytes)
//   -> accept it with the AnswerFramer rule (Framer.h) -> log -> sleep to the period's end.
// A cycle without a valid answer is counted as skipped and the last good SensorFrame is kept.
//
// What the real robot does not measure (documented, not invented):
//   trunkPose(): x, y, z, yaw NaN; roll/pitch from a calibrated inclinometer, else NaN.
//   servoSample(): every torque, speed and duty NaN (no servo feedback on the link).
//   sense().joint: NaN (no joint encoders are read); sense().yaw NaN (no compass read).
//   Until the first valid answer, sense() has fc/us/ir 0, current_a NaN.
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "bridge/Codec.h"
#include "bridge/Config.h"
#include "bridge/Framer.h"
#include "bridge/SerialPort.h"
#include "robot/RobotIO.h"

namespace amos::bridge {

class CurrentLogger;

// Too many consecutive cycles without a valid answer (options.max_consecutive_skips).
class NoAnswerError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SerialRobotOptions {
  double period_s = 1.0 / 27.0;
  double settle_s = 0.003;        // wait this long after the 33rd byte for extra bytes
  double write_timeout_s = 0.5;   // a UART without flow control never blocks this long
  int max_consecutive_skips = 54; // throw NoAnswerError after this many (0 = never); 2 s at 27 Hz
  bool pace = true;               // sleep to the end of each period
  bool send_motor_frames = true;  // false: sensor requests only (amos log: the robot is driven by something else)
};

struct SerialRobotStats {
  std::uint64_t cycles = 0;
  std::uint64_t valid = 0;
  std::uint64_t skipped = 0;               // cycles without a valid answer
  std::uint64_t consecutive_skipped = 0;
  std::uint64_t overruns = 0;              // cycles that started after their deadline
  std::uint64_t nan_commands = 0;          // NaN commands replaced by 0
  AnswerStatus last_status = AnswerStatus::Ok;
  std::string last_reject;                 // reason for the last skipped cycle
  AnswerFramerStats framer;
};

class SerialRobot : public RobotIO {
 public:
  SerialRobot(SerialPort port, SerialConfig cfg, SerialRobotOptions opt = {});
  // Opens device (cfg.device if empty) at cfg.baud.
  static std::unique_ptr<SerialRobot> open(const SerialConfig& cfg, const std::string& device = "",
                                           SerialRobotOptions opt = {});
  ~SerialRobot() override = default;
  SerialRobot(const SerialRobot&) = delete;
  SerialRobot& operator=(const SerialRobot&) = delete;

  SensorFrame sense() override { return latest_; }
  void command(const MotorFrame& m) override;
  // Throws DisconnectedError (port gone), SerialError (port failure), NoAnswerError.
  void advance() override;
  double time() const override;
  double controlPeriod() const override { return opt_.period_s; }
  TrunkPose trunkPose() const override;
  ServoSample servoSample() const override;

  // Writes the safe-posture frame (data file "safe_posture") now and makes it the stored
  // command, so later advance() calls hold it. Call from normal code after a Ctrl-C flag.
  void safePosture();
  // Async-signal-safe variant: one write(2) of a pre-encoded frame, no allocation, no throw.
  bool writeSafePostureNoexcept() noexcept;

  void setLogger(CurrentLogger* logger) { logger_ = logger; }
  const SerialRobotStats& stats() const;
  bool hasValidFrame() const { return stats_.valid > 0; }
  bool lastCycleFresh() const { return last_fresh_; }
  const RawSensors& lastRaw() const { return last_raw_; }
  const MotorBytes& lastMotorBytes() const { return motor_bytes_; }
  const Codec& codec() const { return codec_; }

 private:
  double now() const;  // monotonic seconds since construction
  SerialPort port_;
  Codec codec_;
  SerialRobotOptions opt_;
  AnswerFramer framer_;
  MotorFrame cmd_{};
  MotorBytes motor_bytes_{};
  MotorBytes safe_bytes_{};
  std::vector<std::uint8_t> request_;
  SensorFrame latest_{};
  RawSensors last_raw_{};
  bool last_fresh_ = false;
  double t0_ = 0.0;
  double deadline_ = -1.0;
  std::uint64_t cycle_ = 0;
  mutable SerialRobotStats stats_;
  CurrentLogger* logger_ = nullptr;
};

}  // namespace amos::bridge
