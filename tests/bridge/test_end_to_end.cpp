// SerialRobot on a pty slave <-> ProtocolResponder (with a trivial backend) on the master.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <memory>
#include <mutex>
#include <thread>

#include "BridgeTestUtil.h"
#include "bridge/CurrentLogger.h"
#include "bridge/Responder.h"
#include "bridge/SerialRobot.h"
#include "tests/bridge/PtySkip.h"

using namespace amos;
using namespace amos::bridge;

namespace {

// Reports a different, known frame for every request and remembers all it sent and got.
class FakeBackend : public RobotBackend {
 public:
  void onMotorCommands(const MotorFrame& m) override {
    std::lock_guard<std::mutex> lk(mu_);
    motors_.push_back(m);
  }
  SensorFrame currentSensorFrame() override {
    std::lock_guard<std::mutex> lk(mu_);
    ++k_;
    SensorFrame s;
    for (int l = 0; l < kLegs; ++l) {
      s.fc[l] = ((k_ * (l + 1)) % 11) / 10.0;
      s.ir[l] = ((k_ + l) % 5) / 4.0;
    }
    s.us[0] = (k_ % 7) / 6.0;
    s.us[1] = (k_ % 3) / 2.0;
    s.current_a = 1.0 + (k_ % 10) * 0.5;
    return s;
  }
  void adjustRawSensors(RawSensors& raw) override {
    std::lock_guard<std::mutex> lk(mu_);
    raw[2] = static_cast<std::uint8_t>(k_ & 0xFF);  // channel 3: a counter (0x00 every 256)
    answers_.push_back(raw);
  }
  std::vector<MotorFrame> motors() {
    std::lock_guard<std::mutex> lk(mu_);
    return motors_;
  }
  bool wasSent(const RawSensors& raw) {
    std::lock_guard<std::mutex> lk(mu_);
    return std::find(answers_.begin(), answers_.end(), raw) != answers_.end();
  }

 private:
  std::mutex mu_;
  int k_ = 0;
  std::vector<MotorFrame> motors_;
  std::vector<RawSensors> answers_;
};

// The robot side on its own thread; stopped and joined on destruction.
struct Rig {
  explicit Rig(FaultInjection f = {}) {
    responder = std::make_unique<ProtocolResponder>(pty.takeMaster(), test::defaultConfig(), backend, f);
    thread = std::thread([this] { responder->run(stop); });
  }
  ~Rig() {
    stop = true;
    thread.join();
  }
  std::unique_ptr<SerialRobot> robot(double period = 0.02, int max_skips = 0) {
    SerialRobotOptions o;
    o.period_s = period;
    o.max_consecutive_skips = max_skips;
    return std::make_unique<SerialRobot>(SerialPort::open(pty.slavePath()), test::defaultConfig(), o);
  }
  Pty pty;
  FakeBackend backend;
  std::unique_ptr<ProtocolResponder> responder;
  std::atomic<bool> stop{false};
  std::thread thread;
};

MotorFrame commandsFor(int k) {
  MotorFrame m;
  for (int i = 0; i < kMotors; ++i) m.cmd[i] = std::sin(0.3 * k + i);
  return m;
}

MotorFrame servoCommands(const Codec& c, const MotorFrame& m) {
  MotorFrame s;
  c.decodeMotors(c.encodeMotors(m).data(), &s);
  return s;
}

struct RunResult {
  int fresh = 0;
  int misdecoded = 0;
  std::vector<MotorFrame> sent;
};

RunResult runCycles(SerialRobot& robot, FakeBackend& backend, int n) {
  RunResult r;
  for (int k = 0; k < n; ++k) {
    const MotorFrame m = commandsFor(k);
    robot.command(m);
    robot.advance();
    r.sent.push_back(servoCommands(robot.codec(), m));
    if (robot.lastCycleFresh()) {
      ++r.fresh;
      if (!backend.wasSent(robot.lastRaw())) ++r.misdecoded;
      const SensorFrame s = robot.sense();
      const SensorFrame d = robot.codec().decodeSensors(robot.lastRaw(), s.time_s);
      EXPECT_EQ(s.fc, d.fc);
      EXPECT_EQ(s.ir, d.ir);
      EXPECT_EQ(s.us, d.us);
      EXPECT_DOUBLE_EQ(s.current_a, d.current_a);
    }
  }
  return r;
}

// Every frame the robot got was sent, in order.
bool receivedInOrder(const std::vector<MotorFrame>& got, const std::vector<MotorFrame>& sent) {
  size_t j = 0;
  for (const MotorFrame& g : got) {
    while (j < sent.size() && sent[j].cmd != g.cmd) ++j;
    if (j == sent.size()) return false;
    ++j;
  }
  return true;
}

}  // namespace

TEST(EndToEnd, CleanLinkCommandsAndSensorsArriveIntact) {
  AMOS_SKIP_WITHOUT_PTY();
  Rig rig;
  auto robot = rig.robot(0.02);
  EXPECT_TRUE(std::isnan(robot->sense().current_a));  // nothing measured yet
  EXPECT_FALSE(robot->hasValidFrame());
  const std::string log = ::testing::TempDir() + "bridge_e2e_current.csv";
  CurrentLogger logger(log, test::defaultConfig());
  robot->setLogger(&logger);
  const int n = 40;
  const double t0 = robot->time();
  const RunResult r = runCycles(*robot, rig.backend, n);
  const double elapsed = robot->time() - t0;
  EXPECT_EQ(r.misdecoded, 0);
  // All cycles should be fresh; a loaded machine may miss a deadline now and then.
  EXPECT_GE(r.fresh, n - 2);
  EXPECT_EQ(robot->stats().valid + robot->stats().skipped, static_cast<std::uint64_t>(n));
  // Paced to the period.
  EXPECT_GE(elapsed, 0.95 * n * 0.02);
  EXPECT_LT(elapsed, 3.0);
  // Every motor frame arrived, intact and in order.
  const auto got = rig.backend.motors();
  ASSERT_EQ(got.size(), static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) EXPECT_EQ(got[k].cmd, r.sent[k].cmd) << "cycle " << k;
  // Real-robot gaps are NaN, not invented.
  EXPECT_TRUE(std::isnan(robot->trunkPose().x));
  EXPECT_TRUE(std::isnan(robot->servoSample().torque_nm[0]));
  EXPECT_TRUE(std::isnan(robot->sense().joint[0]));
  EXPECT_GT(robot->sense().current_a, 0.5);
  // The logger saw every cycle.
  const CurrentSummary sum = logger.finish();
  EXPECT_EQ(sum.records, static_cast<std::uint64_t>(n));
  EXPECT_GT(sum.energy_ws, 0.0);
  std::ifstream in(log);
  int lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  EXPECT_EQ(lines, n + 1);
}

TEST(EndToEnd, SurvivesNoiseBytes) {
  AMOS_SKIP_WITHOUT_PTY();
  FaultInjection f;
  f.seed = 42;
  f.noise_prob = 0.3;
  Rig rig(f);
  auto robot = rig.robot(0.015);
  const int n = 60;
  const RunResult r = runCycles(*robot, rig.backend, n);
  const SerialRobotStats s = robot->stats();
  EXPECT_EQ(r.misdecoded, 0);
  EXPECT_GT(s.skipped, 3u);
  EXPECT_GT(s.valid, 25u);
  EXPECT_GT(s.framer.too_long, 0u);
  EXPECT_GT(rig.responder->stats().noise_bytes_injected, 0u);
  EXPECT_TRUE(receivedInOrder(rig.backend.motors(), r.sent));
  EXPECT_EQ(rig.backend.motors().size(), static_cast<size_t>(n));  // host -> robot was clean
}

TEST(EndToEnd, SurvivesDroppedBytes) {
  AMOS_SKIP_WITHOUT_PTY();
  FaultInjection f;
  f.seed = 7;
  f.drop_prob = 0.02;  // per byte: about half the answers lose one
  Rig rig(f);
  auto robot = rig.robot(0.015);
  const int n = 60;
  const RunResult r = runCycles(*robot, rig.backend, n);
  const SerialRobotStats s = robot->stats();
  EXPECT_EQ(r.misdecoded, 0);
  EXPECT_GT(s.skipped, 5u);
  EXPECT_GT(s.valid, 15u);
  EXPECT_GT(s.framer.incomplete, 0u);
  EXPECT_GT(rig.responder->stats().answer_bytes_dropped, 0u);
}

TEST(EndToEnd, SurvivesLateAnswersAndLostHostBytes) {
  AMOS_SKIP_WITHOUT_PTY();
  FaultInjection f;
  f.seed = 3;
  f.delay_prob = 0.15;
  f.delay_s = 0.03;      // two periods late
  f.rx_drop_prob = 0.004;  // some motor frames / requests lost on the way to the robot
  Rig rig(f);
  auto robot = rig.robot(0.015);
  const int n = 60;
  const RunResult r = runCycles(*robot, rig.backend, n);
  const SerialRobotStats s = robot->stats();
  const ResponderStats rs = rig.responder->stats();
  EXPECT_EQ(r.misdecoded, 0);
  EXPECT_GT(s.skipped, 0u);
  EXPECT_GT(s.valid, 20u);
  EXPECT_GT(rs.answers_delayed, 0u);
  EXPECT_GT(rs.rx_bytes_dropped, 0u);
  // Motor frames that did get through are intact and in order; the damaged ones were dropped.
  const auto got = rig.backend.motors();
  EXPECT_TRUE(receivedInOrder(got, r.sent));
  EXPECT_LT(got.size(), static_cast<size_t>(n));
  EXPECT_GT(got.size(), static_cast<size_t>(n / 2));
}

TEST(EndToEnd, DisconnectGivesTheClearException) {
  AMOS_SKIP_WITHOUT_PTY();
  FaultInjection f;
  f.disconnect_after_s = 0.15;
  Rig rig(f);
  auto robot = rig.robot(0.015);
  const double t0 = robot->time();
  bool thrown = false;
  try {
    for (int k = 0; k < 200; ++k) {
      robot->command(commandsFor(k));
      robot->advance();
    }
  } catch (const DisconnectedError& e) {
    thrown = true;
  }
  EXPECT_TRUE(thrown);
  EXPECT_LT(robot->time() - t0, 1.5);
  EXPECT_GT(robot->stats().valid, 3u);
  EXPECT_TRUE(rig.responder->stats().disconnected);
}

TEST(EndToEnd, SilentRobotGivesNoAnswerErrorAndKeepsTheLastFrame) {
  AMOS_SKIP_WITHOUT_PTY();
  FaultInjection f;
  f.silence_prob = 1.0;
  Rig rig(f);
  auto robot = rig.robot(0.01, /*max_skips=*/5);
  int cycles = 0;
  try {
    for (; cycles < 50; ++cycles) robot->advance();
  } catch (const NoAnswerError&) {
  }
  EXPECT_EQ(cycles, 4);  // the 5th cycle throws
  EXPECT_EQ(robot->stats().skipped, 5u);
  EXPECT_FALSE(robot->hasValidFrame());
}

TEST(EndToEnd, SafePostureReachesTheRobot) {
  AMOS_SKIP_WITHOUT_PTY();
  Rig rig;
  auto robot = rig.robot(0.01);
  robot->command(commandsFor(5));
  robot->advance();
  robot->safePosture();
  robot->advance();  // and it is held
  MotorFrame safe;
  safe.cmd = test::defaultConfig().safe_posture;
  const MotorFrame expect = servoCommands(robot->codec(), safe);
  const auto got = rig.backend.motors();
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[1].cmd, expect.cmd);
  EXPECT_EQ(got[2].cmd, expect.cmd);
  EXPECT_TRUE(robot->writeSafePostureNoexcept());
}

TEST(Responder, AnswersRequestsByteForByteAndDropsStalePartials) {
  AMOS_SKIP_WITHOUT_PTY();
  Rig rig;
  SerialPort host = SerialPort::open(rig.pty.slavePath());
  const Codec& c = rig.responder->codec();
  auto readAnswer = [&](std::vector<std::uint8_t>& got) {
    got.clear();
    std::uint8_t buf[64];
    for (int i = 0; i < 50 && got.size() < 33; ++i) {
      const size_t n = host.readSome(buf, sizeof(buf), 0.02);
      got.insert(got.end(), buf, buf + n);
    }
  };
  // A partial motor frame, a silence longer than the partial timeout, then a request.
  const MotorBytes f = c.encodeMotors(commandsFor(1));
  host.writeAll(f.data(), 12, 0.5);
  std::this_thread::sleep_for(std::chrono::milliseconds(120));
  const auto req = c.encodeSensorRequest();
  host.writeAll(req.data(), req.size(), 0.5);
  std::vector<std::uint8_t> got;
  readAnswer(got);
  ASSERT_EQ(got.size(), 33u);
  EXPECT_EQ(got[32], 0x00);
  RawSensors raw = Codec::channelsOf(got.data());
  EXPECT_TRUE(rig.backend.wasSent(raw));
  EXPECT_TRUE(c.plausible(raw));
  // A full frame and a bare two-byte request (no padding) work too.
  host.writeAll(f.data(), f.size(), 0.5);
  const std::uint8_t bare[2] = {0x02, 0x00};
  host.writeAll(bare, 2, 0.5);
  readAnswer(got);
  ASSERT_EQ(got.size(), 33u);
  const ResponderStats s = rig.responder->stats();
  EXPECT_EQ(s.requests, 2u);
  EXPECT_EQ(s.motor_frames, 1u);
  EXPECT_EQ(s.partials_dropped, 1u);
  ASSERT_EQ(rig.backend.motors().size(), 1u);
  EXPECT_EQ(rig.backend.motors()[0].cmd, servoCommands(c, commandsFor(1)).cmd);
}
