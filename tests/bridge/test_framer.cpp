// Framing under corruption: the host-side answer rule and the robot-side command parser.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "BridgeTestUtil.h"
#include "bridge/Framer.h"

using namespace amos;
using namespace amos::bridge;

namespace {

const Codec& codec() {
  static const Codec c(test::defaultConfig());
  return c;
}

// A plausible answer with many 0x00 channel bytes (channel values may legitimately be 0).
RawSensors sampleRaw(std::mt19937& rng) {
  RawSensors r;
  std::uniform_int_distribution<int> b(0, 255), coin(0, 2);
  for (auto& v : r) v = coin(rng) == 0 ? 0 : static_cast<std::uint8_t>(b(rng));
  // Like the robot: the IR sensors next to the current channel read 0..80, the current
  // channel sits near the ZAP 25's 2.5 V offset plus a few amperes.
  for (int ch : {25, 26, 27, 28, 30, 18}) r[ch - 1] = static_cast<std::uint8_t>(std::uniform_int_distribution<int>(0, 80)(rng));
  r[28] = static_cast<std::uint8_t>(std::uniform_int_distribution<int>(110, 200)(rng));  // current
  return r;
}

AnswerStatus feed(AnswerFramer& f, const std::vector<std::uint8_t>& bytes, RawSensors* out,
                  const std::vector<size_t>& splits = {}) {
  f.beginCycle();
  size_t at = 0;
  for (size_t s : splits) {
    f.push(bytes.data() + at, s - at);
    at = s;
  }
  f.push(bytes.data() + at, bytes.size() - at);
  return f.finish(out);
}

std::vector<std::uint8_t> answerBytes(const RawSensors& r) {
  const AnswerBytes a = codec().encodeAnswer(r);
  return {a.begin(), a.end()};
}

}  // namespace

TEST(AnswerFramer, AcceptsACleanAnswerWithZeroChannels) {
  AnswerFramer f(codec());
  RawSensors raw{};
  raw[28] = 128;  // everything else 0x00, like the sync byte
  RawSensors out;
  EXPECT_EQ(feed(f, answerBytes(raw), &out), AnswerStatus::Ok);
  EXPECT_EQ(out, raw);
}

TEST(AnswerFramer, SplitReadsAreReassembled) {
  std::mt19937 rng(11);
  AnswerFramer f(codec());
  for (int k = 0; k < 200; ++k) {
    const RawSensors raw = sampleRaw(rng);
    std::vector<size_t> splits;
    for (size_t i = 1; i < 33; ++i)
      if (rng() % 4 == 0) splits.push_back(i);
    RawSensors out;
    ASSERT_EQ(feed(f, answerBytes(raw), &out, splits), AnswerStatus::Ok);
    EXPECT_EQ(out, raw);
  }
  EXPECT_EQ(f.stats().ok, 200u);
}

TEST(AnswerFramer, RejectsEveryKindOfDamageAndRecoversOnTheNextRequest) {
  std::mt19937 rng(5);
  AnswerFramer f(codec());
  const RawSensors raw = sampleRaw(rng);
  std::vector<std::uint8_t> a = answerBytes(raw);
  RawSensors out;
  // Garbage prefix (even a single 0x00 in front).
  std::vector<std::uint8_t> g = a;
  g.insert(g.begin(), 0x00);
  EXPECT_EQ(feed(f, g, &out), AnswerStatus::TooLong);
  // Trailing noise.
  g = a;
  g.push_back(0x00);
  EXPECT_EQ(feed(f, g, &out), AnswerStatus::TooLong);
  // A lost byte anywhere.
  for (size_t i = 0; i < a.size(); ++i) {
    g = a;
    g.erase(g.begin() + static_cast<long>(i));
    EXPECT_EQ(feed(f, g, &out), AnswerStatus::Incomplete) << i;
  }
  // Nothing.
  EXPECT_EQ(feed(f, {}, &out), AnswerStatus::Incomplete);
  // 33 bytes but no sync at the end.
  g = a;
  g[32] = 0x17;
  EXPECT_EQ(feed(f, g, &out), AnswerStatus::NoSync);
  // 33 bytes, sync, but shifted by a lost first byte plus a stray 0x00: implausible.
  g = std::vector<std::uint8_t>(a.begin() + 1, a.end());  // first byte lost ...
  g.push_back(0x00);                                    // ... and a stray 0x00 after the sync
  EXPECT_EQ(feed(f, g, &out), AnswerStatus::Implausible);
  // The next clean answer is accepted.
  EXPECT_EQ(feed(f, a, &out), AnswerStatus::Ok);
  EXPECT_EQ(out, raw);
  const AnswerFramerStats& s = f.stats();
  EXPECT_EQ(s.ok, 1u);
  EXPECT_EQ(s.rejected(), s.cycles - 1);
}

TEST(AnswerFramer, NeverAcceptsADamagedAnswerUnderInsertionsOrLosses) {
  // Random insertions only, or losses only, at any place and of any byte value (0x00 too):
  // the count changes, so no damaged answer can be accepted. Clean answers in between must
  // be accepted (resynchronisation happens at every request).
  std::mt19937 rng(2024);
  AnswerFramer f(codec());
  int accepted_clean = 0, damaged = 0;
  for (int k = 0; k < 5000; ++k) {
    const RawSensors raw = sampleRaw(rng);
    std::vector<std::uint8_t> a = answerBytes(raw);
    const int mode = static_cast<int>(rng() % 3);
    const int count = 1 + static_cast<int>(rng() % 4);
    for (int i = 0; i < count && mode != 0; ++i) {
      if (mode == 1) {
        a.insert(a.begin() + static_cast<long>(rng() % (a.size() + 1)), static_cast<std::uint8_t>(rng() % 3 == 0 ? 0 : rng()));
      } else if (!a.empty()) {
        a.erase(a.begin() + static_cast<long>(rng() % a.size()));
      }
    }
    RawSensors out;
    const AnswerStatus st = feed(f, a, &out);
    if (mode == 0) {
      ASSERT_EQ(st, AnswerStatus::Ok);
      ASSERT_EQ(out, raw);
      ++accepted_clean;
    } else {
      ASSERT_NE(st, AnswerStatus::Ok) << "damaged answer accepted, mode " << mode;
      ++damaged;
    }
  }
  EXPECT_GT(accepted_clean, 1000);
  EXPECT_GT(damaged, 2000);
}

TEST(AnswerFramer, DocumentedLimitOneInsertionPlusOneLoss) {
  // Limit of a protocol without a checksum: a loss and an insertion in the same answer keep
  // the length, and when both happen away from the current channel and the sync, nothing can
  // tell (like a changed byte). What the rule still guarantees: such an accepted answer is
  // wrong only in the channels between the two damaged places; everything else is aligned.
  std::mt19937 rng(99);
  AnswerFramer f(codec());
  int undetected = 0;
  const int trials = 20000;
  for (int k = 0; k < trials; ++k) {
    const RawSensors raw = sampleRaw(rng);
    std::vector<std::uint8_t> a = answerBytes(raw);
    const size_t lost = rng() % a.size();
    a.erase(a.begin() + static_cast<long>(lost));
    const size_t ins = rng() % (a.size() + 1);
    a.insert(a.begin() + static_cast<long>(ins), static_cast<std::uint8_t>(rng()));
    RawSensors out;
    if (feed(f, a, &out) != AnswerStatus::Ok || out == raw) continue;
    ++undetected;
    const size_t lo = std::min(lost, ins), hi = std::max(lost, ins);
    for (size_t ch = 0; ch < static_cast<size_t>(kChannels); ++ch)
      if (ch < lo || ch > hi) {
        ASSERT_EQ(out[ch], raw[ch]) << "channel " << ch + 1 << " outside the damage";
      }
  }
  RecordProperty("undetected_per_20000", undetected);
  EXPECT_GT(undetected, 0);  // the limit is real; docs/bridge.md says so
}

// ------------------------------------------------------------------ robot side

namespace {

struct Stream {
  std::vector<std::uint8_t> bytes;
  std::vector<MotorFrame> sent;  // servo commands as the robot must decode them
  int requests = 0;
};

void addMotor(Stream& s, const MotorFrame& m) {
  const MotorBytes f = codec().encodeMotors(m);
  s.bytes.insert(s.bytes.end(), f.begin(), f.end());
  MotorFrame expect;
  codec().decodeMotors(f.data(), &expect);
  s.sent.push_back(expect);
}
void addRequest(Stream& s) {
  const auto r = codec().encodeSensorRequest();
  s.bytes.insert(s.bytes.end(), r.begin(), r.end());
  ++s.requests;
}
MotorFrame randomCommands(std::mt19937& rng) {
  MotorFrame m;
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  for (double& v : m.cmd) v = u(rng);
  return m;
}
bool sameFrame(const MotorFrame& a, const MotorFrame& b) { return a.cmd == b.cmd; }

}  // namespace

TEST(CommandParser, ParsesACleanStreamInAnySplit) {
  std::mt19937 rng(1);
  Stream s;
  for (int k = 0; k < 50; ++k) {
    addMotor(s, randomCommands(rng));
    addRequest(s);
  }
  for (int trial = 0; trial < 20; ++trial) {
    CommandParser p(codec());
    std::vector<ParsedCommand> out;
    size_t at = 0;
    while (at < s.bytes.size()) {
      const size_t n = std::min(s.bytes.size() - at, static_cast<size_t>(1 + rng() % 40));
      p.push(s.bytes.data() + at, n, out);
      at += n;
    }
    ASSERT_EQ(out.size(), 100u);
    for (int k = 0; k < 50; ++k) {
      ASSERT_EQ(out[2 * k].kind, ParsedCommand::Kind::Motor);
      EXPECT_TRUE(sameFrame(out[2 * k].motors, s.sent[k]));
      EXPECT_EQ(out[2 * k + 1].kind, ParsedCommand::Kind::SensorRequest);
    }
    EXPECT_EQ(p.stats().garbage_bytes, 0u);
    EXPECT_EQ(p.stats().padding_bytes, 50u * (codec().config().request_pad_to - 2));
  }
}

TEST(CommandParser, ResynchronisesAfterGarbageAndLoss) {
  std::mt19937 rng(2);
  const MotorFrame a = randomCommands(rng), b = randomCommands(rng);
  Stream s;
  // Garbage prefix including command bytes and zeros.
  s.bytes = {0x37, 0x01, 0x55, 0x00, 0x02, 0x99, 0x01, 0x01};
  addMotor(s, a);
  // Frame with a lost byte in the middle.
  addMotor(s, b);
  s.bytes.erase(s.bytes.end() - 20);
  s.sent.pop_back();
  addRequest(s);
  addMotor(s, b);
  CommandParser p(codec());
  std::vector<ParsedCommand> out;
  p.push(s.bytes.data(), s.bytes.size(), out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_TRUE(sameFrame(out[0].motors, s.sent[0]));
  EXPECT_EQ(out[1].kind, ParsedCommand::Kind::SensorRequest);
  EXPECT_TRUE(sameFrame(out[2].motors, s.sent[1]));
  EXPECT_GT(p.stats().rejected_motor_candidates, 0u);
}

TEST(CommandParser, NeverDecodesAFrameThatWasNotSent) {
  // Random losses, insertions (any value, 0x00 too) and splits over a long stream: every
  // decoded frame must be one that was sent, and most undamaged frames must get through.
  std::mt19937 rng(77);
  for (int mode = 1; mode <= 2; ++mode) {
    Stream s;
    std::vector<std::vector<std::uint8_t>> pieces;
    for (int k = 0; k < 2000; ++k) {
      Stream one;
      addMotor(one, randomCommands(rng));
      addRequest(one);
      std::vector<std::uint8_t> bytes = one.bytes;
      if (rng() % 4 == 0) {  // damage a quarter of the frames
        const int count = 1 + static_cast<int>(rng() % 3);
        for (int i = 0; i < count; ++i) {
          const size_t at = rng() % 34;  // inside the motor frame
          if (mode == 1) bytes.erase(bytes.begin() + static_cast<long>(at));
          else bytes.insert(bytes.begin() + static_cast<long>(at), static_cast<std::uint8_t>(rng() % 5 == 0 ? 0 : rng()));
        }
      }
      s.bytes.insert(s.bytes.end(), bytes.begin(), bytes.end());
      s.sent.push_back(one.sent[0]);
    }
    CommandParser p(codec());
    std::vector<ParsedCommand> out;
    size_t at = 0;
    while (at < s.bytes.size()) {
      const size_t n = std::min(s.bytes.size() - at, static_cast<size_t>(1 + rng() % 64));
      p.push(s.bytes.data() + at, n, out);
      at += n;
    }
    size_t motors = 0, next = 0;
    for (const ParsedCommand& c : out) {
      if (c.kind != ParsedCommand::Kind::Motor) continue;
      ++motors;
      // In order: search forward from the last match.
      size_t j = next;
      while (j < s.sent.size() && !sameFrame(s.sent[j], c.motors)) ++j;
      ASSERT_LT(j, s.sent.size()) << "mode " << mode << ": decoded a frame that was never sent";
      next = j + 1;
    }
    EXPECT_GT(motors, 1400u) << "mode " << mode;
    EXPECT_LE(motors, 2000u);
    EXPECT_GE(p.stats().requests, 1500u);
  }
}
