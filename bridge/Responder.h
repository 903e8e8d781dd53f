// The robot's side of the link: the core of the AMOS II emulator.
//
// ProtocolResponder reads the host's bytes from a descriptor (normally a pty master), parses
// them with CommandParser, hands every valid motor frame to the backend and answers every
// sensor request with the backend's current SensorFrame encoded into 33 bytes. Optional fault
// injection (seeded std::mt19937, deterministic for a given sequence of requests) corrupts
// the answers and the received stream, delays answers, or cuts the line.
//
// Threading: run() / serviceOnce() on one thread; stats() may be called from any thread.
// The backend is called from the servicing thread only.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <random>
#include <vector>

#include "bridge/Codec.h"
#include "bridge/Framer.h"
#include "bridge/SerialPort.h"
#include "robot/RobotIO.h"

namespace amos::bridge {

class RobotBackend {
 public:
  virtual ~RobotBackend() = default;
  // A valid motor frame arrived; commands are the servo commands in [-1, 1] (trim included).
  virtual void onMotorCommands(const MotorFrame& m) = 0;
  // The sensors to report now (fc/us/ir/current_a, and roll/pitch if calibrated).
  virtual SensorFrame currentSensorFrame() = 0;
  // Last word on the raw channels (light sensors, a raw current byte, ...); default: none.
  virtual void adjustRawSensors(RawSensors& raw) { (void)raw; }
};

struct FaultInjection {
  std::uint32_t seed = 1;
  // Answers (robot -> host).
  double noise_prob = 0.0;        // per answer: insert 1..noise_max_bytes random bytes at random places
  int noise_max_bytes = 3;
  double drop_prob = 0.0;         // per answer byte: leave it out
  double delay_prob = 0.0;        // per answer: sleep delay_s before sending it
  double delay_s = 0.0;
  double silence_prob = 0.0;      // per request: do not answer at all
  // Received stream (host -> robot).
  double rx_drop_prob = 0.0;      // per received byte: lose it before parsing
  // Line.
  double disconnect_after_s = -1.0;  // close the descriptor this long after construction (<0: never)
  bool any() const {
    return noise_prob > 0 || drop_prob > 0 || delay_prob > 0 || silence_prob > 0 || rx_drop_prob > 0 ||
           disconnect_after_s >= 0;
  }
};

struct ResponderStats {
  std::uint64_t requests = 0;
  std::uint64_t answers_sent = 0;
  std::uint64_t motor_frames = 0;
  std::uint64_t rejected_motor_candidates = 0;
  std::uint64_t garbage_bytes = 0;
  std::uint64_t padding_bytes = 0;
  std::uint64_t bytes_received = 0;
  std::uint64_t noise_bytes_injected = 0;
  std::uint64_t answer_bytes_dropped = 0;
  std::uint64_t answers_delayed = 0;
  std::uint64_t answers_silenced = 0;
  std::uint64_t rx_bytes_dropped = 0;
  std::uint64_t partials_dropped = 0;  // incomplete commands dropped after a silence
  bool disconnected = false;
};

class ProtocolResponder {
 public:
  // partial_timeout_s: an incomplete command still waiting after this much silence is
  // dropped before new bytes are parsed (the host writes whole frames; a tail that old is
  // the remains of a damaged one).
  ProtocolResponder(UniqueFd fd, const SerialConfig& cfg, RobotBackend& backend, FaultInjection faults = {},
                    bool strict_unused_slots = true, double partial_timeout_s = 0.05);
  // Waits up to timeout_s for bytes and handles them. Returns false once the line is closed
  // (disconnect fault, or close()); a pty master without an open slave just waits.
  bool serviceOnce(double timeout_s);
  // Services until stop becomes true or the line closes.
  void run(const std::atomic<bool>& stop, double poll_s = 0.005);
  void close();
  ResponderStats stats() const;
  const Codec& codec() const { return codec_; }

 private:
  void answer();
  bool chance(double p);
  double elapsed() const;
  SerialPort port_;
  Codec codec_;
  RobotBackend& backend_;
  FaultInjection faults_;
  CommandParser parser_;
  std::mt19937 rng_;
  double t0_;
  double partial_timeout_s_;
  double last_rx_ = 0.0;
  std::vector<ParsedCommand> cmds_;
  mutable std::mutex mu_;
  ResponderStats stats_;
};

}  // namespace amos::bridge
