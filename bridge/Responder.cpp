#include "bridge/Responder.h"

#include <chrono>
#include <thread>

namespace amos::bridge {

namespace {
double steadySeconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}
}  // namespace

ProtocolResponder::ProtocolResponder(UniqueFd fd, const SerialConfig& cfg, RobotBackend& backend,
                                     FaultInjection faults, bool strict_unused_slots, double partial_timeout_s)
    : port_(SerialPort::adopt(std::move(fd), "robot side")),
      codec_(cfg),
      backend_(backend),
      faults_(faults),
      parser_(codec_, strict_unused_slots),
      rng_(faults.seed),
      t0_(steadySeconds()),
      partial_timeout_s_(partial_timeout_s) {}

double ProtocolResponder::elapsed() const { return steadySeconds() - t0_; }

bool ProtocolResponder::chance(double p) {
  if (p <= 0) return false;
  return std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < p;
}

void ProtocolResponder::close() {
  {  // first the flag, then the hang-up: whoever sees the closed line also sees the flag
    std::lock_guard<std::mutex> lk(mu_);
    stats_.disconnected = true;
  }
  port_.close();
}

ResponderStats ProtocolResponder::stats() const {
  std::lock_guard<std::mutex> lk(mu_);
  return stats_;
}

bool ProtocolResponder::serviceOnce(double timeout_s) {
  if (!port_.isOpen()) return false;
  if (faults_.disconnect_after_s >= 0 && elapsed() >= faults_.disconnect_after_s) {
    close();
    return false;
  }
  if (faults_.disconnect_after_s >= 0) timeout_s = std::min(timeout_s, std::max(0.0, faults_.disconnect_after_s - elapsed()));

  std::uint8_t buf[512];
  std::size_t n = 0;
  try {
    n = port_.readSome(buf, sizeof(buf), timeout_s);
  } catch (const DisconnectedError&) {
    // A pty master reads EIO while no slave is open: nobody is connected, keep waiting.
    std::this_thread::sleep_for(std::chrono::duration<double>(std::min(timeout_s, 0.01)));
    return port_.isOpen();
  }
  if (n == 0) return true;
  const double now = elapsed();
  bool dropped_partial = false;
  if (parser_.pending() > 0 && partial_timeout_s_ > 0 && now - last_rx_ > partial_timeout_s_) {
    parser_.dropPartial();
    dropped_partial = true;
  }
  last_rx_ = now;

  std::size_t kept = n;
  if (faults_.rx_drop_prob > 0) {
    kept = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (!chance(faults_.rx_drop_prob)) buf[kept++] = buf[i];
  }
  cmds_.clear();
  parser_.push(buf, kept, cmds_);
  {
    std::lock_guard<std::mutex> lk(mu_);
    stats_.bytes_received += n;
    stats_.rx_bytes_dropped += n - kept;
    if (dropped_partial) ++stats_.partials_dropped;
    const CommandParserStats& ps = parser_.stats();
    stats_.requests = ps.requests;
    stats_.motor_frames = ps.motor_frames;
    stats_.rejected_motor_candidates = ps.rejected_motor_candidates;
    stats_.garbage_bytes = ps.garbage_bytes;
    stats_.padding_bytes = ps.padding_bytes;
  }
  for (const ParsedCommand& c : cmds_) {
    if (c.kind == ParsedCommand::Kind::Motor) {
      backend_.onMotorCommands(c.motors);
    } else {
      answer();
      if (!port_.isOpen()) return false;
    }
  }
  return true;
}

void ProtocolResponder::answer() {
  if (chance(faults_.silence_prob)) {
    std::lock_guard<std::mutex> lk(mu_);
    ++stats_.answers_silenced;
    return;
  }
  RawSensors raw = codec_.encodeSensors(backend_.currentSensorFrame());
  backend_.adjustRawSensors(raw);
  const AnswerBytes a = codec_.encodeAnswer(raw);
  std::vector<std::uint8_t> out(a.begin(), a.end());
  std::uint64_t dropped = 0, noise = 0;
  bool delayed = false;
  if (faults_.drop_prob > 0) {
    std::vector<std::uint8_t> kept;
    for (std::uint8_t b : out) {
      if (chance(faults_.drop_prob)) ++dropped;
      else kept.push_back(b);
    }
    out.swap(kept);
  }
  if (chance(faults_.noise_prob)) {
    const int k = std::uniform_int_distribution<int>(1, std::max(1, faults_.noise_max_bytes))(rng_);
    for (int i = 0; i < k; ++i) {
      const std::size_t at = std::uniform_int_distribution<std::size_t>(0, out.size())(rng_);
      const auto v = static_cast<std::uint8_t>(std::uniform_int_distribution<int>(0, 255)(rng_));
      out.insert(out.begin() + static_cast<std::ptrdiff_t>(at), v);
    }
    noise = static_cast<std::uint64_t>(k);
  }
  if (chance(faults_.delay_prob) && faults_.delay_s > 0) {
    delayed = true;
    std::this_thread::sleep_for(std::chrono::duration<double>(faults_.delay_s));
  }
  try {
    port_.writeAll(out.data(), out.size(), 0.5);
  } catch (const DisconnectedError&) {
    // The host is gone; the next read tells the rest.
  } catch (const SerialError&) {
    // Write timed out (host not reading): the answer is lost, as on a real line.
  }
  std::lock_guard<std::mutex> lk(mu_);
  ++stats_.answers_sent;
  stats_.answer_bytes_dropped += dropped;
  stats_.noise_bytes_injected += noise;
  if (delayed) ++stats_.answers_delayed;
}

void ProtocolResponder::run(const std::atomic<bool>& stop, double poll_s) {
  while (!stop.load()) {
    if (!serviceOnce(poll_s)) break;
  }
}

}  // namespace amos::bridge
