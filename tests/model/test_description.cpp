#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "model/Description.h"

using amos::model::Description;
using amos::model::loadDescription;

namespace {

std::string writeVariant(const std::string& name, const std::function<void(nlohmann::json&)>& edit) {
  std::ifstream in(amos::model::defaultDescriptionPath());
  nlohmann::json j = nlohmann::json::parse(in);
  edit(j);
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << j.dump();
  return path;
}

std::string errorOf(const std::string& path) {
  try {
    loadDescription(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Description, DefaultFileHasTheStudysRobot) {
  const Description d = loadDescription(amos::model::defaultDescriptionPath());
  EXPECT_NEAR(d.totalMass(), 5.8, 0.01);
  EXPECT_DOUBLE_EQ(d.servo.stall_torque_nm, 2.9);
  EXPECT_NEAR(d.servo.stall_torque_nm * d.servo.bj_gear_ratio, 8.7, 1e-12);
  EXPECT_NEAR(d.legs.femur.length + d.legs.tibia.length, 0.175, 1e-12);
  EXPECT_NEAR(d.range(18)[1], 45 * M_PI / 180, 1e-12);       // BJ
  EXPECT_NEAR(d.range(1)[0], -60 * M_PI / 180, 1e-12);       // TR1: middle TC
  EXPECT_NEAR(d.range(12)[0], -130 * M_PI / 180, 1e-12);     // FR0
  // The original's motor mapping: FTi deg = 55 cmd - 75.
  EXPECT_NEAR(d.commandToAngle(12, -0.5) * 180 / M_PI, 55 * -0.5 - 75, 1e-9);
  EXPECT_NEAR(d.angleToCommand(6, d.commandToAngle(6, 0.3)), 0.3, 1e-12);
}

TEST(Description, ErrorsNameFileAndField) {
  const auto neg = writeVariant("neg_mass.json", [](nlohmann::json& j) { j["trunk"]["mass"] = -1; });
  EXPECT_NE(errorOf(neg).find("trunk.mass"), std::string::npos) << errorOf(neg);
  EXPECT_NE(errorOf(neg).find(neg), std::string::npos);
  const auto missing = writeVariant("missing.json", [](nlohmann::json& j) { j["servo"].erase("stall_torque_nm"); });
  EXPECT_NE(errorOf(missing).find("servo.stall_torque_nm: missing"), std::string::npos) << errorOf(missing);
  const auto type = writeVariant("type.json", [](nlohmann::json& j) { j["contact"]["friction"] = "high"; });
  EXPECT_NE(errorOf(type).find("contact.friction"), std::string::npos);
  const auto range = writeVariant("range.json", [](nlohmann::json& j) { j["joints"]["CTr"] = {80, 20}; });
  EXPECT_NE(errorOf(range).find("joints.CTr"), std::string::npos);
  const auto cmd = writeVariant("cmd.json", [](nlohmann::json& j) { j["simulation"]["neutral_command"]["FTi"] = 3; });
  EXPECT_NE(errorOf(cmd).find("neutral_command.FTi"), std::string::npos);

  const auto cn = writeVariant("contact_normal.json", [](nlohmann::json& j) { j["simulation"]["contact_normal"] = "semi"; });
  EXPECT_NE(errorOf(cn).find("simulation.contact_normal"), std::string::npos) << errorOf(cn);

  const std::string bad = ::testing::TempDir() + "malformed.json";
  std::ofstream(bad) << "{ \"name\": ";
  EXPECT_NE(errorOf(bad).find("malformed JSON"), std::string::npos);
  EXPECT_NE(errorOf("/nonexistent/amos.json").find("cannot open"), std::string::npos);
}

TEST(Description, ContactNormalIsExplicitUnlessTheFileSaysImplicit) {
  EXPECT_FALSE(loadDescription(amos::model::defaultDescriptionPath()).simulation.implicit_contact_normal);
  const auto absent = writeVariant("cn_absent.json", [](nlohmann::json& j) { j["simulation"].erase("contact_normal"); });
  EXPECT_FALSE(loadDescription(absent).simulation.implicit_contact_normal);
  const auto impl = writeVariant("cn_implicit.json", [](nlohmann::json& j) { j["simulation"]["contact_normal"] = "implicit"; });
  EXPECT_TRUE(loadDescription(impl).simulation.implicit_contact_normal);
}

// Issue 33, class 14: every physical field has a physical range; the US mounts are what
// their names say.
TEST(Description, ImpossibleValuesAreRefusedNamingTheField) {
  const std::pair<const char*, std::function<void(nlohmann::json&)>> cases[] = {
      {"trunk.mass", [](nlohmann::json& j) { j["trunk"]["mass"] = 1e-300; }},
      {"trunk.mass", [](nlohmann::json& j) { j["trunk"]["mass"] = 1e6; }},
      {"trunk.length", [](nlohmann::json& j) { j["trunk"]["length"] = 1e308; }},
      {"legs.femur.mass", [](nlohmann::json& j) { j["legs"]["femur"]["mass"] = 1e-300; }},
      {"legs.foot.radius", [](nlohmann::json& j) { j["legs"]["foot"]["radius"] = 1e9; }},
      {"sensors.ir.range", [](nlohmann::json& j) { j["sensors"]["ir"]["range"] = 1e308; }},
      {"sensors.us.range", [](nlohmann::json& j) { j["sensors"]["us"]["range"] = 1e308; }},
      {"sensors.ir.distance", [](nlohmann::json& j) { j["sensors"]["ir"]["distance"] = 0.2; }},  // below the foot
      {"sensors.foot_contact.full_scale_n", [](nlohmann::json& j) { j["sensors"]["foot_contact"]["full_scale_n"] = 1e-300; }},
      {"servo.stall_torque_nm", [](nlohmann::json& j) { j["servo"]["stall_torque_nm"] = 1e300; }},
      {"servo.no_load_speed_rad_s", [](nlohmann::json& j) { j["servo"]["no_load_speed_rad_s"] = 1e-300; }},
      {"servo.stop_dissipation_s_per_m", [](nlohmann::json& j) { j["servo"]["stop_dissipation_s_per_m"] = 1e300; }},
      {"contact.stiffness_n_per_m", [](nlohmann::json& j) { j["contact"]["stiffness_n_per_m"] = 1e-300; }},
      {"contact.tangential_damping_n_s_per_m", [](nlohmann::json& j) { j["contact"]["tangential_damping_n_s_per_m"] = 1e300; }},
      {"contact.knee_sphere_radius", [](nlohmann::json& j) { j["contact"]["knee_sphere_radius"] = 1e300; }},
      {"sensors.us.mounts.0.position", [](nlohmann::json& j) { j["sensors"]["us"]["mounts"][0]["position"][1] = 1e308; }},
      {"sensors.us.mounts.0.name", [](nlohmann::json& j) { j["sensors"]["us"]["mounts"][0]["name"] = "centre"; }},
      {"sensors.us.mounts.1.name: \"left\" twice", [](nlohmann::json& j) { j["sensors"]["us"]["mounts"][0]["name"] = "left"; }},
      {"sensors.us.mounts.1", [](nlohmann::json& j) { j["sensors"]["us"]["mounts"][1] = 3; }},
  };
  int k = 0;
  for (const auto& [field, edit] : cases) {
    const std::string path = writeVariant("impossible_" + std::to_string(k++) + ".json", edit);
    const std::string e = errorOf(path);
    EXPECT_NE(e.find(path + ": "), std::string::npos) << e;
    EXPECT_NE(e.find(field), std::string::npos) << field << ": " << e;
  }
  // The divergence tests' absurd robots stay loadable (they must reach the simulation).
  const auto stiff = writeVariant("stiff_ok.json", [](nlohmann::json& j) {
    j["contact"]["stiffness_n_per_m"] = 1e9;
    j["servo"]["stall_torque_nm"] = 1e4;
    j["servo"]["position_gain_per_rad"] = 1e6;
    j["servo"]["stop_stiffness_nm_per_rad"] = 1e9;
  });
  EXPECT_EQ(errorOf(stiff), "") << errorOf(stiff);
}

TEST(Description, UsMountsAreAssignedByNameNotByOrder) {
  const auto swapped = writeVariant("us_swapped.json", [](nlohmann::json& j) {
    auto& m = j["sensors"]["us"]["mounts"];
    std::swap(m[0], m[1]);
  });
  const Description a = loadDescription(amos::model::defaultDescriptionPath()), b = loadDescription(swapped);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(b.sensors.us[i].name, a.sensors.us[i].name);
    EXPECT_EQ(b.sensors.us[i].yaw_deg, a.sensors.us[i].yaw_deg);
    EXPECT_EQ(b.sensors.us[i].position, a.sensors.us[i].position);
  }
  EXPECT_EQ(a.sensors.us[0].name, "right");
  EXPECT_LT(a.sensors.us[0].position[1], 0);  // right is -y
}
