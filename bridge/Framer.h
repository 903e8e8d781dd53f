// Framing for both directions of the link. See docs/bridge.md, "Framing rules".
//
// Host side (AnswerFramer). The protocol has no checksum and the answer's channel bytes may be
// 0x00, so the sync byte alone cannot find a frame boundary in a stream. But the link is
// request/response: the robot sends one 33-byte answer per request and nothing else. So the
// host resynchronises on every request instead of searching the stream:
//   1. before the request, every byte waiting in the input is discarded (counted as stale);
//   2. after the request, the bytes that arrive within the cycle are collected;
//   3. the answer is accepted only if EXACTLY 33 bytes arrived (none extra within the settle
//      window), the 33rd is the sync byte 0x00, and every plausibility range in the data file
//      holds (default: the current channel 29 must read 100..220, which a frame shifted by a
//      few channels fails because its neighbours are IR sensors).
// Any inserted or lost byte changes the count and the cycle is skipped; the next request
// starts aligned again. What it cannot catch: a changed byte value (no checksum), or an
// insertion and a loss in the same answer that keep 33 bytes, end in 0x00 and stay plausible.
//
// Robot side (CommandParser). Every position byte is 1..255 (the loader forbids 0 in servo
// ranges), so inside a valid motor frame 0x00 occurs only as its last byte. A motor frame is
// accepted iff: motor command byte, 32 non-zero bytes, 0x00, every mapped slot within its byte
// range and (strict) every unused slot equal to unused_slot_byte. A request is
// request_byte0 followed by 0x00. Zero bytes between frames are padding. On any mismatch the
// parser drops one byte and rescans, so it realigns on the next frame after garbage or loss.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "bridge/Codec.h"

namespace amos::bridge {

enum class AnswerStatus { Ok, Incomplete, TooLong, NoSync, Implausible };
const char* toString(AnswerStatus s);

struct AnswerFramerStats {
  std::uint64_t cycles = 0;        // finish() calls
  std::uint64_t ok = 0;
  std::uint64_t incomplete = 0;    // fewer than 33 bytes by the deadline
  std::uint64_t too_long = 0;      // more than 33 bytes
  std::uint64_t no_sync = 0;       // 33 bytes but the last is not 0x00
  std::uint64_t implausible = 0;   // 33 bytes, sync ok, a plausibility range failed
  std::uint64_t stale_bytes = 0;   // discarded before requests
  std::uint64_t bytes_received = 0;
  std::uint64_t rejected() const { return incomplete + too_long + no_sync + implausible; }
};

class AnswerFramer {
 public:
  explicit AnswerFramer(const Codec& codec) : codec_(codec) {}

  // Starts a cycle: call after discarding the input (pass how many bytes were thrown away)
  // and before writing the request.
  void beginCycle(std::size_t stale_discarded = 0);
  void push(const std::uint8_t* data, std::size_t n);
  std::size_t received() const { return received_; }
  bool complete() const { return received_ >= static_cast<std::size_t>(kAnswerBytes); }
  // Decides the cycle. On Ok *out holds the channels. why (optional) gets a reason otherwise.
  AnswerStatus finish(RawSensors* out, std::string* why = nullptr);
  const AnswerFramerStats& stats() const { return stats_; }

 private:
  const Codec& codec_;
  std::uint8_t buf_[kAnswerBytes + 1]{};
  std::size_t received_ = 0;
  AnswerFramerStats stats_;
};

struct ParsedCommand {
  enum class Kind { SensorRequest, Motor } kind = Kind::SensorRequest;
  MotorFrame motors;  // servo commands (trim included) for Kind::Motor
};

struct CommandParserStats {
  std::uint64_t requests = 0;
  std::uint64_t motor_frames = 0;
  std::uint64_t rejected_motor_candidates = 0;  // a motor command byte that did not start a valid frame
  std::uint64_t garbage_bytes = 0;              // non-zero bytes outside any frame
  std::uint64_t padding_bytes = 0;              // zero bytes outside any frame
  std::string last_reject;
};

class CommandParser {
 public:
  explicit CommandParser(const Codec& codec, bool strict_unused_slots = true)
      : codec_(codec), strict_(strict_unused_slots) {}
  // Appends every complete, valid command in data to out; keeps an incomplete tail.
  void push(const std::uint8_t* data, std::size_t n, std::vector<ParsedCommand>& out);
  // Forgets a buffered incomplete tail (counted as garbage), e.g. after a long silence.
  void dropPartial();
  std::size_t pending() const { return buf_.size() - pos_; }
  const CommandParserStats& stats() const { return stats_; }

 private:
  void parse(std::vector<ParsedCommand>& out);
  const Codec& codec_;
  bool strict_;
  std::vector<std::uint8_t> buf_;
  std::size_t pos_ = 0;
  CommandParserStats stats_;
};

}  // namespace amos::bridge
