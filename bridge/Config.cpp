#include "bridge/Config.h"
#include "common/WholeNumber.h"
#include "common/ParseJson.h"
#include "common/ReadFile.h"

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "common/DataDir.h"


namespace amos::bridge {

using nlohmann::json;

std::uint8_t CurrentSensor::raw(double a) const {
  if (std::isnan(a)) a = 0.0;
  const double r = (a * sensitivity_v_per_a + offset_v) * adc_counts / adc_ref_v;
  if (!(r > 0.0)) return 0;
  if (r >= 255.0) return 255;
  return static_cast<std::uint8_t>(std::lround(r));
}

std::array<int, kSlots + 1> SerialConfig::motorOfSlot() const {
  std::array<int, kSlots + 1> m;
  m.fill(-1);
  for (int i = 0; i < kMotors; ++i) m[motors[i].slot] = i;
  return m;
}

std::string SerialConfig::channelName(int channel) const {
  for (int l = 0; l < kLegs; ++l) {
    if (foot[l].channel == channel) return std::string("fc_") + legName(l);
    if (ir[l].channel == channel) return std::string("ir_") + legName(l);
  }
  if (us[0].channel == channel) return "us_right";
  if (us[1].channel == channel) return "us_left";
  if (current.channel == channel) return "current";
  if (incl_x.channel == channel) return "incl_x";
  if (incl_y.channel == channel) return "incl_y";
  for (const auto& o : other_channels)
    if (o.second == channel) return o.first;
  return "";
}

namespace {

// Field access with messages that name the file and the dotted field path.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw std::runtime_error(file_ + ": " + field + ": " + what);
  }

  const json& child(const json& obj, const std::string& path, const std::string& key) const {
    const std::string field = path.empty() ? key : path + "." + key;
    if (!obj.is_object()) fail(path.empty() ? "(root)" : path, "expected an object");
    auto it = obj.find(key);
    if (it == obj.end()) fail(field, "missing");
    return *it;
  }
  const json* optional(const json& obj, const std::string& key) const {
    if (!obj.is_object()) return nullptr;
    auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
  }

  double number(const json& v, const std::string& field) const {
    if (!v.is_number()) fail(field, "expected a number, got " + v.dump());
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(field, "not finite");
    return d;
  }
  double number(const json& obj, const std::string& path, const std::string& key) const {
    return number(child(obj, path, key), join(path, key));
  }
  double inRange(const json& obj, const std::string& path, const std::string& key, double lo,
                 double hi) const {
    const double d = number(obj, path, key);
    if (d < lo || d > hi) fail(join(path, key), fmt(d) + " is outside " + fmt(lo) + ".." + fmt(hi));
    return d;
  }
  int integer(const json& v, const std::string& field, int lo, int hi) const {
    const auto w = wholeNumber(v);  // 20.0 is 20
    if (!w) fail(field, "expected an integer, got " + v.dump());
    const long long i = *w;
    if (i < lo || i > hi)
      fail(field, std::to_string(i) + " is outside " + std::to_string(lo) + ".." + std::to_string(hi));
    return static_cast<int>(i);
  }
  int integer(const json& obj, const std::string& path, const std::string& key, int lo, int hi) const {
    return integer(child(obj, path, key), join(path, key), lo, hi);
  }
  bool boolean(const json& obj, const std::string& path, const std::string& key) const {
    const json& v = child(obj, path, key);
    if (!v.is_boolean()) fail(join(path, key), "expected true or false, got " + v.dump());
    return v.get<bool>();
  }
  std::string string(const json& obj, const std::string& path, const std::string& key) const {
    const json& v = child(obj, path, key);
    if (!v.is_string()) fail(join(path, key), "expected a string, got " + v.dump());
    return v.get<std::string>();
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  static std::string fmt(double d) {
    std::ostringstream s;
    s << d;
    return s.str();
  }

 private:
  std::string file_;
};

bool supportedBaud(int b) {
  switch (b) {
    case 9600: case 19200: case 38400: case 57600: case 115200: case 230400:
      return true;
    default:
      return false;
  }
}

// Channel bookkeeping: every scaled sensor needs its own channel.
class ChannelUse {
 public:
  explicit ChannelUse(const Reader& r) : r_(r) {}
  int take(const json& obj, const std::string& path) {
    const int ch = r_.integer(obj, path, "channel", 1, kChannels);
    auto [it, fresh] = used_.emplace(ch, path);
    if (!fresh) r_.fail(path + ".channel", "channel " + std::to_string(ch) + " already used by " + it->second);
    return ch;
  }
  int takeValue(const json& v, const std::string& field) {
    const int ch = r_.integer(v, field, 1, kChannels);
    auto [it, fresh] = used_.emplace(ch, field);
    if (!fresh) r_.fail(field, "channel " + std::to_string(ch) + " already used by " + it->second);
    return ch;
  }

 private:
  const Reader& r_;
  std::map<int, std::string> used_;
};

LinearSensor linear(const Reader& r, ChannelUse& use, const json& obj, const std::string& path) {
  LinearSensor s;
  s.channel = use.take(obj, path);
  s.lo = r.inRange(obj, path, "lo", 0, 255);
  s.hi = r.inRange(obj, path, "hi", 0, 255);
  if (s.lo == s.hi) r.fail(path + ".hi", "equals lo (division by zero)");
  return s;
}

std::uint8_t byteField(const Reader& r, const json& obj, const std::string& path, const std::string& key) {
  return static_cast<std::uint8_t>(r.integer(obj, path, key, 0, 255));
}

}  // namespace

SerialConfig parseSerialConfig(const std::string& text, const std::string& source) {
  Reader r(source);
  json root;
  try {
    root = amos::parseJson(text, source);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for 1e400 (found by fuzzing)
    throw std::runtime_error(source + ": not valid JSON: " + e.what());
  }
  if (!root.is_object()) r.fail("(root)", "expected an object");

  SerialConfig c;
  c.source = source;

  const std::string fmt = r.string(root, "", "format");
  if (fmt != "amos2_serial/1") r.fail("format", "'" + fmt + "' is not amos2_serial/1");

  // Link.
  const json& link = r.child(root, "", "link");
  c.device = r.string(link, "link", "device");
  c.baud = r.integer(link, "link", "baud", 1, 4000000);
  if (!supportedBaud(c.baud)) r.fail("link.baud", std::to_string(c.baud) + " is not a supported rate");
  if (r.integer(link, "link", "data_bits", 5, 8) != 8) r.fail("link.data_bits", "only 8 is supported");
  if (r.string(link, "link", "parity") != "none") r.fail("link.parity", "only \"none\" is supported");
  if (r.integer(link, "link", "stop_bits", 1, 2) != 1) r.fail("link.stop_bits", "only 1 is supported");
  if (r.string(link, "link", "flow_control") != "none")
    r.fail("link.flow_control", "only \"none\" is supported");

  // Protocol.
  const json& p = r.child(root, "", "protocol");
  const json& req = r.child(p, "protocol", "sensor_request");
  if (!req.is_array() || req.size() != 2) r.fail("protocol.sensor_request", "expected two bytes");
  c.request_byte0 = static_cast<std::uint8_t>(r.integer(req[0], "protocol.sensor_request[0]", 1, 255));
  c.request_byte1 = static_cast<std::uint8_t>(r.integer(req[1], "protocol.sensor_request[1]", 0, 255));
  c.request_pad_to = r.integer(p, "protocol", "sensor_request_pad_to", 2, 1024);
  c.motor_command_byte = static_cast<std::uint8_t>(r.integer(p, "protocol", "motor_command_byte", 1, 255));
  c.sync_byte = byteField(r, p, "protocol", "sync_byte");
  if (c.sync_byte != 0x00) r.fail("protocol.sync_byte", "only 0 is supported (the framing relies on it)");
  if (c.request_byte1 != c.sync_byte)
    r.fail("protocol.sensor_request[1]", "must equal the sync byte");
  if (c.motor_command_byte == c.request_byte0)
    r.fail("protocol.motor_command_byte", "equals the sensor request byte");
  if (r.integer(p, "protocol", "channels", 1, 255) != kChannels)
    r.fail("protocol.channels", "only 32 is supported");
  if (r.integer(p, "protocol", "slots", 1, 255) != kSlots) r.fail("protocol.slots", "only 32 is supported");
  c.unused_slot_byte = static_cast<std::uint8_t>(r.integer(p, "protocol", "unused_slot_byte", 1, 255));

  // Motors.
  const json& motors = r.child(root, "", "motors");
  if (!motors.is_object()) r.fail("motors", "expected an object");
  std::map<int, std::string> slot_owner;
  for (int i = 0; i < kMotors; ++i) {
    const std::string name = motorName(i);
    const std::string path = "motors." + name;
    const json& m = r.child(motors, "motors", name);
    MotorSlot s;
    s.slot = r.integer(m, path, "slot", 1, kSlots);
    auto [it, fresh] = slot_owner.emplace(s.slot, name);
    if (!fresh) r.fail(path + ".slot", "slot " + std::to_string(s.slot) + " already used by " + it->second);
    // Byte 0 is the sync byte: a position byte must never be 0 (robot-side framing relies on it).
    s.min_byte = r.integer(m, path, "min", 1, 255);
    s.max_byte = r.integer(m, path, "max", 1, 255);
    if (s.min_byte == s.max_byte) r.fail(path + ".max", "equals min (no range)");
    s.trim = r.inRange(m, path, "trim", -1.0, 1.0);
    c.motors[i] = s;
  }
  for (auto it = motors.begin(); it != motors.end(); ++it) {
    bool known = false;
    for (int i = 0; i < kMotors; ++i) known = known || it.key() == motorName(i);
    if (!known) r.fail("motors." + it.key(), "unknown motor name");
  }
  if (c.unused_slot_byte == c.sync_byte) r.fail("protocol.unused_slot_byte", "must not be the sync byte");

  const json& sp = r.child(root, "", "safe_posture");
  if (!sp.is_array() || sp.size() != static_cast<size_t>(kMotors))
    r.fail("safe_posture", "expected 19 commands in motor order");
  for (int i = 0; i < kMotors; ++i) {
    const std::string f = "safe_posture[" + std::to_string(i) + "]";
    const double v = r.number(sp[i], f);
    if (v < -1.0 || v > 1.0) r.fail(f, Reader::fmt(v) + " is outside -1..1");
    c.safe_posture[i] = v;
  }

  // Sensors.
  const json& sensors = r.child(root, "", "sensors");
  ChannelUse use(r);
  const json& foot = r.child(sensors, "sensors", "foot");
  const json& ir = r.child(sensors, "sensors", "ir");
  for (int l = 0; l < kLegs; ++l) {
    const std::string leg = legName(l);
    c.foot[l] = linear(r, use, r.child(foot, "sensors.foot", leg), "sensors.foot." + leg);
    c.ir[l] = linear(r, use, r.child(ir, "sensors.ir", leg), "sensors.ir." + leg);
  }
  const json& us = r.child(sensors, "sensors", "us");
  c.us[0] = linear(r, use, r.child(us, "sensors.us", "right"), "sensors.us.right");
  c.us[1] = linear(r, use, r.child(us, "sensors.us", "left"), "sensors.us.left");

  const json& cur = r.child(sensors, "sensors", "current");
  c.current.channel = use.take(cur, "sensors.current");
  c.current.adc_ref_v = r.inRange(cur, "sensors.current", "adc_ref_v", 0.1, 100.0);
  c.current.adc_counts = r.inRange(cur, "sensors.current", "adc_counts", 2, 65536);
  c.current.offset_v = r.inRange(cur, "sensors.current", "offset_v", -100.0, 100.0);
  c.current.sensitivity_v_per_a = r.inRange(cur, "sensors.current", "sensitivity_v_per_a", 1e-6, 100.0);

  const json& incl = r.child(sensors, "sensors", "inclinometer");
  auto axis = [&](const std::string& key) {
    const std::string path = "sensors.inclinometer." + key;
    const json& a = r.child(incl, "sensors.inclinometer", key);
    InclinometerAxis ax;
    ax.channel = use.take(a, path);
    ax.calibrated = r.boolean(a, path, "calibrated");
    ax.zero_raw = r.inRange(a, path, "zero_raw", 0, 255);
    ax.rad_per_count = r.inRange(a, path, "rad_per_count", -1.0, 1.0);
    if (ax.calibrated && ax.rad_per_count == 0.0) r.fail(path + ".rad_per_count", "0 for a calibrated axis");
    return ax;
  };
  c.incl_x = axis("x");
  c.incl_y = axis("y");

  if (const json* other = r.optional(sensors, "other")) {
    if (!other->is_object()) r.fail("sensors.other", "expected an object of name: channel");
    for (auto it = other->begin(); it != other->end(); ++it)
      c.other_channels.emplace_back(it.key(), use.takeValue(it.value(), "sensors.other." + it.key()));
  }

  c.supply_voltage_v = r.inRange(root, "", "supply_voltage_v", 0.1, 100.0);

  const json& pl = r.child(root, "", "plausibility");
  if (!pl.is_array()) r.fail("plausibility", "expected an array");
  for (size_t i = 0; i < pl.size(); ++i) {
    const std::string path = "plausibility[" + std::to_string(i) + "]";
    PlausibleRange pr;
    pr.channel = r.integer(pl[i], path, "channel", 1, kChannels);
    pr.min = r.integer(pl[i], path, "min", 0, 255);
    pr.max = r.integer(pl[i], path, "max", 0, 255);
    if (pr.min > pr.max) r.fail(path + ".max", "smaller than min");
    c.plausibility.push_back(pr);
  }
  c.idle_raw = byteField(r, root, "", "idle_raw");
  return c;
}

SerialConfig loadSerialConfig(const std::string& path) {
  return parseSerialConfig(readFileLimited(path, kJsonFileLimit), path);
}

std::string defaultSerialConfigPath() { return amos::dataDir() + "/amos2_serial.json"; }

}  // namespace amos::bridge
