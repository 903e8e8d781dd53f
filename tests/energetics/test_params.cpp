#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "energetics/CurrentSensor.h"
#include "energetics/ServoElectrical.h"

using namespace amos::energetics;
using nlohmann::json;

namespace {

json shippedJson() {
  std::ifstream in(AMOS_ENERGETICS_PARAMS_FILE);
  return json::parse(in);
}

// Writes j to a temporary file and returns the loader's error message ("" if none).
std::string loadError(const std::string& text, std::string* path_out = nullptr) {
  // One file per process: ctest -j runs the Params tests side by side.
  const std::string path = ::testing::TempDir() + "servo_electrical_bad_" + std::to_string(::getpid()) + ".json";
  {
    std::ofstream out(path);
    out << text;
  }
  if (path_out) *path_out = path;
  try {
    loadElectricalParams(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

std::string mutatedError(const std::function<void(json&)>& mutate, std::string* path = nullptr) {
  json j = shippedJson();
  mutate(j);
  return loadError(j.dump(2), path);
}

}  // namespace

TEST(Params, ShippedFileLoadsAndMatchesBuiltInDefaults) {
  const ElectricalParams f = loadElectricalParams(AMOS_ENERGETICS_PARAMS_FILE);
  const ElectricalParams d;  // built-in defaults
  EXPECT_EQ(f.origin, AMOS_ENERGETICS_PARAMS_FILE);
  EXPECT_DOUBLE_EQ(f.supply_voltage_v, d.supply_voltage_v);
  EXPECT_DOUBLE_EQ(f.servo.stall_torque_nm, d.servo.stall_torque_nm);
  EXPECT_DOUBLE_EQ(f.servo.no_load_speed_rad_s, d.servo.no_load_speed_rad_s);
  EXPECT_DOUBLE_EQ(f.servo.stall_current_a, d.servo.stall_current_a);
  EXPECT_DOUBLE_EQ(f.servo.no_load_current_a, d.servo.no_load_current_a);
  EXPECT_DOUBLE_EQ(f.servo.idle_current_a, d.servo.idle_current_a);
  EXPECT_DOUBLE_EQ(f.servo.gear_ratio, d.servo.gear_ratio);
  EXPECT_DOUBLE_EQ(f.servo.winding_inductance_h, d.servo.winding_inductance_h);
  EXPECT_DOUBLE_EQ(f.quiescent_current_a, d.quiescent_current_a);
  EXPECT_DOUBLE_EQ(f.bj_extra_gear_ratio, d.bj_extra_gear_ratio);
  EXPECT_DOUBLE_EQ(f.bj_extra_gear_efficiency, d.bj_extra_gear_efficiency);
  EXPECT_EQ(f.regen, d.regen);
  EXPECT_EQ(f.sensor.adc_bits, d.sensor.adc_bits);
  EXPECT_DOUBLE_EQ(f.sensor.vref_v, d.sensor.vref_v);
  EXPECT_DOUBLE_EQ(f.sensor.offset_v, d.sensor.offset_v);
  EXPECT_DOUBLE_EQ(f.sensor.sensitivity_v_per_a, d.sensor.sensitivity_v_per_a);
  EXPECT_DOUBLE_EQ(f.sensor.noise_counts_sd, d.sensor.noise_counts_sd);
  EXPECT_DOUBLE_EQ(f.position_loop.gain_per_rad, d.position_loop.gain_per_rad);
  EXPECT_EQ(defaultParameterFile(), AMOS_ENERGETICS_PARAMS_FILE);
}

TEST(Params, DerivedNotesInTheFileMatchTheCode) {
  const json j = shippedJson();
  const json& n = j.at("derived");
  const ElectricalParams p = loadElectricalParams(AMOS_ENERGETICS_PARAMS_FILE);
  const ServoConstants leg = p.legServo(), bj = p.backboneServo();
  auto rel = [](double note, double code) { return std::abs(note - code) / std::abs(code); };
  EXPECT_LT(rel(n.at("resistance_ohm"), leg.resistance_ohm), 1e-5);
  EXPECT_LT(rel(n.at("friction_current_a"), leg.friction_current_a), 1e-5);
  EXPECT_LT(rel(n.at("emf_constant_joint_v_s_per_rad"), leg.emf_constant_joint), 1e-5);
  EXPECT_LT(rel(n.at("motor_emf_constant_v_s_per_rad"), leg.motor_emf_constant), 1e-5);
  EXPECT_LT(rel(n.at("gear_efficiency"), leg.gear_efficiency), 1e-5);
  EXPECT_LT(rel(n.at("electrical_time_constant_s"), leg.time_constant_s), 1e-5);
  EXPECT_LT(rel(n.at("backbone_emf_constant_joint_v_s_per_rad"), bj.emf_constant_joint), 1e-5);
  EXPECT_LT(rel(n.at("backbone_stall_torque_nm"), bj.stall_torque_nm), 1e-5);
  EXPECT_LT(rel(n.at("backbone_no_load_speed_rad_s"), bj.no_load_speed_rad_s), 1e-5);
  EXPECT_LT(rel(n.at("adc_amps_per_count"), CurrentSensor(p.sensor).ampsPerCount()), 1e-5);
}

TEST(Params, EveryValueCarriesKindAndSource) {
  const json j = shippedJson();
  int values = 0;
  std::function<void(const json&, const std::string&)> walk = [&](const json& o,
                                                                 const std::string& at) {
    for (auto it = o.begin(); it != o.end(); ++it) {
      if (!it->is_object() || it.key() == "derived") continue;
      if (it->contains("value")) {
        ++values;
        EXPECT_TRUE(it->contains("source")) << at + it.key();
        EXPECT_TRUE(it->contains("kind")) << at + it.key();
      } else {
        walk(*it, at + it.key() + ".");
      }
    }
  };
  walk(j, "");
  EXPECT_EQ(values, 19);
  EXPECT_EQ(j["board"]["quiescent_current_a"]["kind"], "fitted");
}

TEST(Params, MissingFileNamesTheFile) {
  try {
    loadElectricalParams("/nonexistent/servo_electrical.json");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/servo_electrical.json"), std::string::npos);
  }
}

TEST(Params, InvalidJsonNamesTheFile) {
  std::string path;
  const std::string err = loadError("{ \"supply_voltage_v\": { \"value\": 5.0, ", &path);
  EXPECT_NE(err.find(path), std::string::npos) << err;
  EXPECT_NE(err.find("not valid JSON"), std::string::npos) << err;
}

TEST(Params, MissingFieldIsNamed) {
  std::string path;
  const std::string err =
      mutatedError([](json& j) { j["servo"].erase("stall_current_a"); }, &path);
  EXPECT_NE(err.find(path), std::string::npos) << err;
  EXPECT_NE(err.find("'servo.stall_current_a'"), std::string::npos) << err;
  EXPECT_NE(err.find("missing"), std::string::npos) << err;
}

TEST(Params, WrongTypeIsNamed) {
  const std::string err =
      mutatedError([](json& j) { j["servo"]["winding_inductance_h"]["value"] = "0.3 mH"; });
  EXPECT_NE(err.find("'servo.winding_inductance_h.value'"), std::string::npos) << err;
  EXPECT_NE(err.find("must be a number"), std::string::npos) << err;
}

TEST(Params, OutOfRangeIsNamed) {
  std::string err = mutatedError([](json& j) { j["supply_voltage_v"]["value"] = -5.0; });
  EXPECT_NE(err.find("'supply_voltage_v.value'"), std::string::npos) << err;
  EXPECT_NE(err.find("out of range"), std::string::npos) << err;

  err = mutatedError([](json& j) { j["board"]["quiescent_current_a"]["value"] = 3.0; });
  EXPECT_NE(err.find("'board.quiescent_current_a.value'"), std::string::npos) << err;

  err = mutatedError([](json& j) { j["servo"]["idle_current_a"]["value"] = 0.5; });  // > no-load
  EXPECT_NE(err.find("'servo.idle_current_a.value'"), std::string::npos) << err;

  err = mutatedError([](json& j) { j["current_sensor"]["adc_bits"]["value"] = 8.5; });
  EXPECT_NE(err.find("'current_sensor.adc_bits.value'"), std::string::npos) << err;
}

TEST(Params, MissingSourceNoteIsNamed) {
  const std::string err =
      mutatedError([](json& j) { j["servo"]["gear_ratio"].erase("source"); });
  EXPECT_NE(err.find("'servo.gear_ratio.source'"), std::string::npos) << err;
}

TEST(Params, UnknownPolicyIsNamed) {
  const std::string err =
      mutatedError([](json& j) { j["bridge"]["regen_policy"]["value"] = "charge_battery"; });
  EXPECT_NE(err.find("'bridge.regen_policy.value'"), std::string::npos) << err;
  EXPECT_NE(err.find("charge_battery"), std::string::npos) << err;
}

TEST(Params, PhysicallyInconsistentSetIsNamed) {
  const std::string err = mutatedError([](json& j) { j["servo"]["stall_current_a"]["value"] = 3.0; });
  EXPECT_NE(err.find("'servo'"), std::string::npos) << err;
  EXPECT_NE(err.find("efficiency"), std::string::npos) << err;
}
