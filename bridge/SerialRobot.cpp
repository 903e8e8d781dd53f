#include "bridge/SerialRobot.h"

#include <cerrno>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#include <unistd.h>

#include "bridge/CurrentLogger.h"

namespace amos::bridge {

namespace {
double steadySeconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}
const double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

SerialRobot::SerialRobot(SerialPort port, SerialConfig cfg, SerialRobotOptions opt)
    : port_(std::move(port)), codec_(std::move(cfg)), opt_(opt), framer_(codec_) {
  if (!(opt_.period_s > 0)) throw std::invalid_argument("SerialRobot: period_s must be > 0");
  if (!port_.isOpen()) throw SerialError("SerialRobot: port is not open");
  t0_ = steadySeconds();
  request_ = codec_.encodeSensorRequest();
  // Start with every joint at mid range (the original initialised all slots to 128).
  motor_bytes_ = codec_.encodeMotors(cmd_);
  MotorFrame safe;
  safe.cmd = codec_.config().safe_posture;
  safe_bytes_ = codec_.encodeMotors(safe);
  // Nothing measured yet.
  latest_.joint.fill(kNaN);
  latest_.roll = latest_.pitch = latest_.yaw = kNaN;
  latest_.current_a = kNaN;
  last_raw_.fill(0);
}

std::unique_ptr<SerialRobot> SerialRobot::open(const SerialConfig& cfg, const std::string& device,
                                               SerialRobotOptions opt) {
  const std::string dev = device.empty() ? cfg.device : device;
  return std::make_unique<SerialRobot>(SerialPort::open(dev, cfg.baud), cfg, opt);
}

double SerialRobot::now() const { return steadySeconds() - t0_; }
double SerialRobot::time() const { return now(); }

void SerialRobot::command(const MotorFrame& m) {
  cmd_ = m;
  for (double c : m.cmd)
    if (std::isnan(c)) ++stats_.nan_commands;
  motor_bytes_ = codec_.encodeMotors(m);
}

void SerialRobot::advance() {
  const double start = now();
  double deadline = deadline_ < 0 ? start + opt_.period_s : deadline_ + opt_.period_s;
  if (deadline < start + 0.25 * opt_.period_s) {  // we are late: re-anchor the schedule
    if (deadline_ >= 0) ++stats_.overruns;
    deadline = start + opt_.period_s;
  }
  deadline_ = deadline;
  ++cycle_;
  ++stats_.cycles;

  // 1. A fresh start for this cycle's answer.
  framer_.beginCycle(port_.discardInput());
  // 2. Motor frame (unless only listening), then the request.
  if (opt_.send_motor_frames) port_.writeAll(motor_bytes_.data(), motor_bytes_.size(), opt_.write_timeout_s);
  port_.writeAll(request_.data(), request_.size(), opt_.write_timeout_s);
  // 3. The answer, within the period.
  std::uint8_t buf[128];
  while (!framer_.complete()) {
    const double left = deadline - now();
    if (left <= 0) break;
    const std::size_t n = port_.readSome(buf, sizeof(buf), left);
    framer_.push(buf, n);
  }
  // 4. Extra bytes within the settle window make the answer ambiguous.
  if (framer_.complete() && framer_.received() == static_cast<std::size_t>(kAnswerBytes)) {
    const double settle_end = std::min(deadline, now() + opt_.settle_s);
    for (;;) {
      const double left = settle_end - now();
      if (left <= 0) break;
      const std::size_t n = port_.readSome(buf, sizeof(buf), left);
      if (n == 0) break;
      framer_.push(buf, n);
    }
  }
  RawSensors raw;
  std::string why;
  const AnswerStatus st = framer_.finish(&raw, &why);
  stats_.last_status = st;
  if (st == AnswerStatus::Ok) {
    last_raw_ = raw;
    latest_ = codec_.decodeSensors(raw, now());
    last_fresh_ = true;
    ++stats_.valid;
    stats_.consecutive_skipped = 0;
  } else {
    last_fresh_ = false;
    ++stats_.skipped;
    ++stats_.consecutive_skipped;
    stats_.last_reject = std::string(toString(st)) + ": " + why;
  }
  if (logger_) logger_->log(now(), cycle_, last_fresh_, cmd_, last_raw_);
  if (opt_.max_consecutive_skips > 0 &&
      stats_.consecutive_skipped >= static_cast<std::uint64_t>(opt_.max_consecutive_skips))
    throw NoAnswerError(port_.name() + ": no valid sensor answer in " + std::to_string(stats_.consecutive_skipped) +
                        " consecutive cycles (last: " + stats_.last_reject + ")");
  // 5. Keep the rate.
  if (opt_.pace) {
    const double left = deadline - now();
    if (left > 0) std::this_thread::sleep_for(std::chrono::duration<double>(left));
  }
}

TrunkPose SerialRobot::trunkPose() const {
  TrunkPose p;
  p.x = p.y = p.z = p.yaw = kNaN;
  p.roll = latest_.roll;    // NaN unless the inclinometer is calibrated in the data file
  p.pitch = latest_.pitch;
  return p;
}

ServoSample SerialRobot::servoSample() const {
  ServoSample s;
  s.torque_nm.fill(kNaN);
  s.omega_rad_s.fill(kNaN);
  s.duty.fill(kNaN);
  return s;
}

void SerialRobot::safePosture() {
  MotorFrame safe;
  safe.cmd = codec_.config().safe_posture;
  cmd_ = safe;
  motor_bytes_ = safe_bytes_;
  port_.writeAll(safe_bytes_.data(), safe_bytes_.size(), opt_.write_timeout_s);
}

bool SerialRobot::writeSafePostureNoexcept() noexcept {
  const int fd = port_.fd();
  if (fd < 0) return false;
  std::size_t done = 0;
  for (int tries = 0; done < safe_bytes_.size() && tries < 100; ++tries) {
    const ssize_t w = ::write(fd, safe_bytes_.data() + done, safe_bytes_.size() - done);
    if (w > 0) done += static_cast<std::size_t>(w);
    else if (w < 0 && errno != EINTR && errno != EAGAIN) return false;
  }
  return done == safe_bytes_.size();
}

const SerialRobotStats& SerialRobot::stats() const {
  stats_.framer = framer_.stats();
  return stats_;
}

}  // namespace amos::bridge
