#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <functional>
#include <set>

#include "BridgeTestUtil.h"
#include "bridge/Config.h"

using namespace amos;
using namespace amos::bridge;
using nlohmann::json;

namespace {

// Parses a modified copy of the data file; returns the error message ("" if it loaded).
std::string errorOf(const std::function<void(json&)>& edit) {
  json j = json::parse(test::defaultConfigText());
  edit(j);
  try {
    parseSerialConfig(j.dump(), "amos2_serial.json");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SerialConfig, DefaultFileMatchesTheStudy) {
  const SerialConfig& c = test::defaultConfig();
  EXPECT_EQ(c.baud, 57600);
  EXPECT_EQ(c.request_byte0, 0x02);
  EXPECT_EQ(c.request_byte1, 0x00);
  EXPECT_EQ(c.motor_command_byte, 0x01);
  EXPECT_EQ(c.sync_byte, 0x00);
  // Slot map in motor order TR0 TR1 TR2 TL0 TL1 TL2 CR0.. CL2 FR0.. FL2 BJ.
  const int slots[kMotors] = {22, 26, 12, 21, 29, 11, 23, 30, 13, 19, 28, 9, 24, 25, 14, 20, 27, 10, 1};
  for (int i = 0; i < kMotors; ++i) EXPECT_EQ(c.motors[i].slot, slots[i]) << motorName(i);
  // Ranges from the original host code (direction differs by side).
  EXPECT_EQ(c.motors[motorIndex(JointKind::TC, R0)].min_byte, 243);
  EXPECT_EQ(c.motors[motorIndex(JointKind::TC, R0)].max_byte, 6);
  EXPECT_EQ(c.motors[motorIndex(JointKind::TC, L1)].min_byte, 9);
  EXPECT_EQ(c.motors[motorIndex(JointKind::TC, L1)].max_byte, 243);
  EXPECT_EQ(c.motors[motorIndex(JointKind::CTr, R0)].min_byte, 6);
  EXPECT_EQ(c.motors[motorIndex(JointKind::CTr, R0)].max_byte, 250);
  EXPECT_EQ(c.motors[motorIndex(JointKind::FTi, R0)].min_byte, 180);
  EXPECT_EQ(c.motors[motorIndex(JointKind::FTi, R0)].max_byte, 10);
  EXPECT_EQ(c.motors[18].min_byte, 250);
  EXPECT_EQ(c.motors[18].max_byte, 1);
  // Sensor channels.
  const int feet[kLegs] = {13, 11, 9, 14, 12, 10};
  const int irs[kLegs] = {27, 28, 30, 25, 26, 18};
  for (int l = 0; l < kLegs; ++l) {
    EXPECT_EQ(c.foot[l].channel, feet[l]);
    EXPECT_EQ(c.ir[l].channel, irs[l]);
  }
  EXPECT_EQ(c.us[0].channel, 1);
  EXPECT_EQ(c.us[1].channel, 2);
  EXPECT_EQ(c.current.channel, 29);
  EXPECT_EQ(c.incl_x.channel, 8);
  EXPECT_EQ(c.incl_y.channel, 7);
  EXPECT_DOUBLE_EQ(c.foot[R0].lo, 15);
  EXPECT_DOUBLE_EQ(c.foot[R0].hi, 90);
  EXPECT_DOUBLE_EQ(c.foot[L1].hi, 130);
  EXPECT_EQ(c.channelName(29), "current");
  EXPECT_EQ(c.channelName(13), "fc_R0");
  EXPECT_EQ(c.channelName(3), "");
  const auto mos = c.motorOfSlot();
  std::set<int> used;
  for (int s = 1; s <= kSlots; ++s)
    if (mos[s] >= 0) used.insert(mos[s]);
  EXPECT_EQ(used.size(), static_cast<size_t>(kMotors));
}

TEST(SerialConfig, MissingFileNamesThePath) {
  try {
    loadSerialConfig("/nonexistent/amos2_serial.json");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/amos2_serial.json"), std::string::npos);
  }
}

TEST(SerialConfig, MalformedDataIsRejectedWithFileAndField) {
  auto has = [](const std::string& msg, const std::string& part) {
    return msg.find("amos2_serial.json") != std::string::npos && msg.find(part) != std::string::npos;
  };
  EXPECT_EQ(errorOf([](json&) {}), "");
  EXPECT_TRUE(has(errorOf([](json& j) { j["motors"]["TR0"]["slot"] = 33; }), "motors.TR0.slot"));
  EXPECT_TRUE(has(errorOf([](json& j) { j["motors"]["TR0"]["slot"] = 0; }), "outside 1..32"));
  EXPECT_TRUE(has(errorOf([](json& j) { j["motors"]["TR1"]["slot"] = 22; }), "already used by TR0"));
  EXPECT_TRUE(has(errorOf([](json& j) { j["motors"]["BJ"]["min"] = 0; }), "motors.BJ.min"));
  EXPECT_TRUE(has(errorOf([](json& j) { j["motors"]["BJ"]["max"] = 256; }), "motors.BJ.max"));
  EXPECT_TRUE(has(errorOf([](json& j) { j["motors"]["BJ"]["max"] = 250; }), "equals min"));
  EXPECT_TRUE(has(errorOf([](json& j) { j["motors"]["BJ"]["slot"] = "one"; }), "expected an integer"));
  EXPECT_TRUE(has(errorOf([](json& j) { j["motors"].erase("FL2"); }), "motors.FL2: missing"));
  EXPECT_TRUE(has(errorOf([](json& j) { j["motors"]["XX9"] = j["motors"]["BJ"]; }), "unknown motor"));
  EXPECT_TRUE(has(errorOf([](json& j) { j["motors"]["CR0"]["trim"] = 2.0; }), "motors.CR0.trim"));
  EXPECT_TRUE(has(errorOf([](json& j) { j["sensors"]["foot"]["R0"]["channel"] = 29; }), "already used"));
  EXPECT_TRUE(has(errorOf([](json& j) { j["sensors"]["ir"]["L2"]["channel"] = 40; }), "sensors.ir.L2.channel"));
  EXPECT_TRUE(has(errorOf([](json& j) { j["sensors"]["us"]["left"]["hi"] = 132; }), "equals lo"));
  EXPECT_TRUE(has(errorOf([](json& j) { j["safe_posture"].push_back(0); }), "safe_posture"));
  EXPECT_TRUE(has(errorOf([](json& j) { j["safe_posture"][3] = 1.5; }), "safe_posture[3]"));
  EXPECT_TRUE(has(errorOf([](json& j) { j["link"]["baud"] = 12345; }), "link.baud"));
  EXPECT_TRUE(has(errorOf([](json& j) { j["protocol"]["sync_byte"] = 255; }), "protocol.sync_byte"));
  EXPECT_TRUE(has(errorOf([](json& j) { j["protocol"]["channels"] = 16; }), "protocol.channels"));
  EXPECT_TRUE(has(errorOf([](json& j) { j["protocol"]["motor_command_byte"] = 2; }), "motor_command_byte"));
  EXPECT_TRUE(has(errorOf([](json& j) { j["plausibility"][0]["max"] = 10; }), "plausibility[0].max"));
  EXPECT_TRUE(has(errorOf([](json& j) { j["format"] = "v0"; }), "format"));
  try {
    parseSerialConfig("{ not json", "amos2_serial.json");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("amos2_serial.json: not valid JSON"), std::string::npos);
  }
}
