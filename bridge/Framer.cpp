#include "bridge/Framer.h"

#include <algorithm>

namespace amos::bridge {

const char* toString(AnswerStatus s) {
  switch (s) {
    case AnswerStatus::Ok: return "ok";
    case AnswerStatus::Incomplete: return "incomplete";
    case AnswerStatus::TooLong: return "too long";
    case AnswerStatus::NoSync: return "no sync";
    case AnswerStatus::Implausible: return "implausible";
  }
  return "?";
}

// ---------------------------------------------------------------- host side

void AnswerFramer::beginCycle(std::size_t stale) {
  received_ = 0;
  stats_.stale_bytes += stale;
}

void AnswerFramer::push(const std::uint8_t* data, std::size_t n) {
  stats_.bytes_received += n;
  const std::size_t keep = sizeof(buf_);
  if (received_ < keep) std::copy(data, data + std::min(n, keep - received_), buf_ + received_);
  received_ += n;
}

AnswerStatus AnswerFramer::finish(RawSensors* out, std::string* why) {
  ++stats_.cycles;
  auto reject = [&](AnswerStatus s, std::uint64_t& counter, const std::string& w) {
    ++counter;
    if (why) *why = w;
    return s;
  };
  const std::size_t n = received_;
  received_ = 0;
  if (n < static_cast<std::size_t>(kAnswerBytes))
    return reject(AnswerStatus::Incomplete, stats_.incomplete, std::to_string(n) + " of 33 bytes");
  if (n > static_cast<std::size_t>(kAnswerBytes))
    return reject(AnswerStatus::TooLong, stats_.too_long, std::to_string(n) + " bytes for one request");
  if (!Codec::answerSyncOk(buf_)) return reject(AnswerStatus::NoSync, stats_.no_sync, "last byte is not 0x00");
  const RawSensors raw = Codec::channelsOf(buf_);
  std::string w;
  if (!codec_.plausible(raw, &w)) return reject(AnswerStatus::Implausible, stats_.implausible, w);
  ++stats_.ok;
  if (out) *out = raw;
  return AnswerStatus::Ok;
}

// ---------------------------------------------------------------- robot side

void CommandParser::push(const std::uint8_t* data, std::size_t n, std::vector<ParsedCommand>& out) {
  if (pos_ > 0 && pos_ >= buf_.size() / 2) {  // compact
    buf_.erase(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(pos_));
    pos_ = 0;
  }
  buf_.insert(buf_.end(), data, data + n);
  parse(out);
}

void CommandParser::dropPartial() {
  stats_.garbage_bytes += buf_.size() - pos_;
  buf_.clear();
  pos_ = 0;
}

void CommandParser::parse(std::vector<ParsedCommand>& out) {
  const SerialConfig& c = codec_.config();
  while (pos_ < buf_.size()) {
    const std::uint8_t* p = buf_.data() + pos_;
    const std::size_t avail = buf_.size() - pos_;
    const std::uint8_t b = p[0];
    if (b == c.sync_byte) {
      ++stats_.padding_bytes;
      ++pos_;
      continue;
    }
    if (b == c.request_byte0) {
      if (avail < 2) return;  // wait for the second byte
      if (p[1] == c.request_byte1) {
        ++stats_.requests;
        out.push_back(ParsedCommand{});
        pos_ += 2;
      } else {
        ++stats_.garbage_bytes;
        ++pos_;
      }
      continue;
    }
    if (b == c.motor_command_byte) {
      // A zero before the 34th byte ends the candidate early: reject without waiting.
      const std::size_t look = std::min<std::size_t>(avail, kMotorFrameBytes - 1);
      bool early_zero = false;
      for (std::size_t i = 1; i < look; ++i)
        if (p[i] == c.sync_byte) {
          early_zero = true;
          break;
        }
      if (!early_zero && avail < static_cast<std::size_t>(kMotorFrameBytes)) return;  // wait
      ParsedCommand cmd;
      cmd.kind = ParsedCommand::Kind::Motor;
      std::string why;
      if (!early_zero && codec_.decodeMotors(p, &cmd.motors, &why, strict_)) {
        ++stats_.motor_frames;
        out.push_back(cmd);
        pos_ += kMotorFrameBytes;
      } else {
        ++stats_.rejected_motor_candidates;
        stats_.last_reject = early_zero ? "0x00 inside the frame" : why;
        ++stats_.garbage_bytes;
        ++pos_;  // rescan from the next byte
      }
      continue;
    }
    ++stats_.garbage_bytes;
    ++pos_;
  }
}

}  // namespace amos::bridge
