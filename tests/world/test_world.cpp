// world/'s two tables on their own (no Simbody): every obstacle kind parses its defaults,
// refuses unknown keys and out-of-range values with amos's messages, builds its boxes and
// face at fixed inputs, is listed by --help; the gaits and their c.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "world/Gaits.h"
#include "world/Obstacles.h"

using namespace amos::world;

namespace {

const double kFront = 0.215;

std::string errorOf(const std::string& spec) {
  try {
    makeObstacle(spec, kFront);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// The smallest valid spec of a kind: its required keys at a valid value.
std::string minimal(const ObstacleKind& k) {
  std::string s = k.name, sep = ":";
  for (const KeySpec& key : k.keys)
    if (key.required) {
      std::string v = key.list ? "0.2/0.2" : key.name == "h" ? "0.1" : key.name == "centre" ? "0.05" : "0.08";
      s += sep + key.name + "=" + v, sep = ",";
    }
  return s;
}

}  // namespace

TEST(ObstacleTable, EveryKindBuildsFromItsRequiredKeysAndTheDefaults) {
  std::set<std::string> names;
  for (const ObstacleKind& k : obstacleKinds()) {
    EXPECT_TRUE(names.insert(k.name).second) << "twice: " << k.name;
    const std::string spec = minimal(k);
    const Obstacle o = makeObstacle(spec, kFront);
    EXPECT_EQ(o.boxes.empty(), k.name == "none") << spec;
    for (const Box& b : o.boxes)
      for (int i = 0; i < 3; ++i) EXPECT_TRUE(std::isfinite(b.centre[i]) && b.half[i] > 0) << spec << " " << b.label;
    for (const KeySpec& key : k.keys) {
      if (key.required) continue;
      // The default given explicitly builds the same obstacle.
      const Obstacle same = makeObstacle(spec + "," + key.name + "=" + key.text, kFront);
      ASSERT_EQ(same.boxes.size(), o.boxes.size()) << spec << " " << key.name;
      EXPECT_EQ(same.faceX, o.faceX) << spec << " " << key.name;
      // Just outside its range: refused with the range in the message.
      const std::string high = spec + "," + key.name + "=" + std::to_string(key.hi + 1);
      EXPECT_NE(errorOf(high).find("out of range"), std::string::npos) << high << ": " << errorOf(high);
    }
    const std::string unknown = spec + (k.keys.empty() ? ":" : ",") + "nope=1";
    EXPECT_EQ(errorOf(unknown).rfind("obstacle '" + k.name + "': unknown key 'nope' (known: ", 0), 0u)
        << errorOf(unknown);
    for (const KeySpec& key : k.keys)
      if (key.required) {  // without it: missing
        std::string without = k.name, sep = ":";
        for (const KeySpec& other : k.keys)
          if (other.required && other.name != key.name)
            without += sep + other.name + "=" + (other.list ? "0.2" : other.name == "h" ? "0.1" : "0.05"), sep = ",";
        EXPECT_EQ(errorOf(without), "obstacle '" + k.name + "': missing key '" + key.name + "'") << without;
      }
  }
}

TEST(ObstacleTable, RefusesWithTheMessagesAmosAlwaysGave) {
  EXPECT_EQ(errorOf("step:h=-1"), "obstacle 'step': h=-1 out of range [0.001, 0.4]");
  EXPECT_EQ(errorOf("step"), "obstacle 'step': missing key 'h'");
  EXPECT_EQ(errorOf("step:h=0.05,foo=1"), "obstacle 'step': unknown key 'foo' (known: d, h, length)");
  EXPECT_EQ(errorOf("stairs:h=0.04,x=1"), "obstacle 'stairs': unknown key 'x' (known: d, h, lengths)");
  EXPECT_EQ(errorOf("none:h=1"), "obstacle 'none': unknown key 'h' (known: none)");
  EXPECT_EQ(errorOf("blob:h=1"),
            "unknown obstacle 'blob' (known: none, step, pen, arena, hetero, slanted, valley, stairs, ramp, carpet)");
  EXPECT_EQ(errorOf("valley:h=0.04,centre=0.08"), "obstacle 'valley': centre must be lower than h");
  EXPECT_EQ(errorOf("stairs:h=0.04,lengths=0.1/x"), "obstacle 'stairs': key 'lengths': 'x' is not a number");
  EXPECT_EQ(errorOf("stairs:h=0.04,lengths=0.01"), "obstacle 'stairs': lengths entry 0.01 out of range [0.02, 5]");
  EXPECT_EQ(errorOf("step:h=0.1,h=0.2"), "obstacle 'step': key 'h' given twice");
  EXPECT_EQ(errorOf("step:h"), "obstacle 'step': expected key=value, got 'h'");
  EXPECT_EQ(errorOf("arena:h=0.05,levels=2.5"), "obstacle 'arena': levels must be a whole number");
}

TEST(ObstacleTable, BoxesAndFacesAtFixedInputs) {
  const Obstacle step = makeObstacle("step:h=0.08,d=0.5", kFront);
  ASSERT_EQ(step.boxes.size(), 1u);
  EXPECT_DOUBLE_EQ(step.faceX, 0.715);
  EXPECT_DOUBLE_EQ(step.boxes[0].centre[0], 1.215);
  EXPECT_DOUBLE_EQ(step.boxes[0].half[2], 0.04);
  EXPECT_EQ(step.boxes[0].label, "step");
  EXPECT_EQ(makeObstacle("pen:h=0.06", kFront).boxes.size(), 4u);
  EXPECT_EQ(makeObstacle("arena:h=0.05,levels=3", kFront).boxes.size(), 12u);
  EXPECT_EQ(makeObstacle("hetero:left=0,right=0.05", kFront).boxes.size(), 1u);
  const Obstacle slanted = makeObstacle("slanted:h=0.08,angle=30", kFront);
  EXPECT_NEAR(slanted.boxes[0].R[1][0], 0.5, 1e-15);  // sin 30°
  EXPECT_EQ(makeObstacle("valley:h=0.08,centre=0.04", kFront).boxes.size(), 5u);  // centre, 2 sides, 2 slopes
  EXPECT_EQ(makeObstacle("stairs:h=0.06,lengths=0.4/0.2/0.1", kFront).boxes.size(), 3u);
  EXPECT_DOUBLE_EQ(makeObstacle("ramp:h=0.11,length=0.3,d=0.5", kFront).faceX, 0.415);  // the foot of the ramp
  const Obstacle carpet = makeObstacle("carpet:h=0.11,friction=1.2", kFront);
  ASSERT_EQ(carpet.boxes.size(), 2u);
  EXPECT_DOUBLE_EQ(carpet.faceX, 0.655);
  EXPECT_EQ(carpet.boxes[1].friction, 1.2);
  EXPECT_TRUE(makeObstacle("", kFront).boxes.empty());
}

TEST(ObstacleTable, HeightsForTheLookupAndForTheClimb) {
  EXPECT_DOUBLE_EQ(lookupHeight("hetero:left=0.05,right=0.08"), 0.08);  // the higher half
  EXPECT_DOUBLE_EQ(obstacleProfile("hetero:left=0.05,right=0.08", kFront).height, 0.05);  // the lower
  EXPECT_DOUBLE_EQ(lookupHeight("valley:h=0.08,centre=0.04"), 0.08);
  EXPECT_DOUBLE_EQ(obstacleProfile("valley:h=0.08,centre=0.04", kFront).height, 0.04);
  EXPECT_DOUBLE_EQ(lookupHeight("stairs:h=0.06,lengths=0.1/0.2"), 0.06);
  EXPECT_DOUBLE_EQ(lookupHeight("none"), 0.0);
  EXPECT_THROW(lookupHeight("step:d=0.5"), std::invalid_argument);
  for (const ObstacleKind& k : obstacleKinds()) {
    const ObstacleProfile p = obstacleProfile(minimal(k), kFront);
    EXPECT_TRUE(p.known);
    if (k.name == "none") continue;
    EXPECT_EQ(p.face_x, makeObstacle(minimal(k), kFront).faceX) << k.name;
    EXPECT_FALSE(p.polygons.empty() || p.plan.empty()) << k.name;
  }
  EXPECT_FALSE(obstacleProfile("blob:h=1", kFront).known);
}

TEST(ObstacleTable, HelpListsEveryKindAsBefore) {
  const std::string help = obstacleHelp();
  for (const ObstacleKind& k : obstacleKinds()) EXPECT_NE(help.find("\n  " + k.name), std::string::npos) << k.name;
  // The text amos trial --help printed before the table (model/Obstacles.cpp).
  EXPECT_EQ(help,
            "Obstacle SPEC (lengths in m, angles in degrees; d = distance from the robot's front to the obstacle):\n"
            "  none\n"
            "  step:h=H[,d=0.5,length=1.0]\n"
            "  pen:h=H[,d=0.75,thickness=0.6]            walls all around the start\n"
            "  arena:h=H[,d=0.75,width=1.0,levels=12]    square terraces around the start, each h higher\n"
            "  hetero:left=H1,right=H2[,d=0.5]           two heights, left/right half\n"
            "  slanted:h=H[,angle=45,d=0.5]              face turned by angle about the vertical\n"
            "  valley:h=H,centre=HC[,centre_width=0.3,slope_width=0.3,d=0.5]\n"
            "  stairs:h=H,lengths=L1/L2/...[,d=0.5]\n"
            "  ramp:h=H[,length=0.3,d=0.5]               box covered by a slope of that length\n"
            "  carpet:h=H[,run=0.06,d=0.5,friction=1.0]  box under a draped carpet: slope of horizontal run\n"
            "                                            from the floor to the top edge, the carpet's friction\n");
  EXPECT_EQ(obstacleKindNames(), "none, step, pen, arena, hetero, slanted, valley, stairs, ramp, carpet");
}

TEST(ObstacleTable, ShortLabelsOfTheReportAsBefore) {
  // The report's shortObstacle (reports/Report.cpp) before the table.
  EXPECT_EQ(shortObstacleLabel("step:h=0.08,d=0.5"), "box 8 cm");
  EXPECT_EQ(shortObstacleLabel("pen:h=0.06"), "box 6 cm");
  EXPECT_EQ(shortObstacleLabel("hetero:left=0.04,right=0.08"), "hetero 4/8 cm");
  EXPECT_EQ(shortObstacleLabel("hetero:left=0.04"), "hetero 4/? cm");
  EXPECT_EQ(shortObstacleLabel("slanted:h=0.06,angle=30"), "slanted 6 cm");
  EXPECT_EQ(shortObstacleLabel("valley:h=0.08,centre=0.04"), "valley 8/4 cm");
  EXPECT_EQ(shortObstacleLabel("stairs:h=0.04,lengths=0.1/0.1"), "stairs 4 cm");
  EXPECT_EQ(shortObstacleLabel("ramp:h=0.11"), "ramp 11 cm");
  EXPECT_EQ(shortObstacleLabel("carpet:h=0.11,run=0.06"), "carpet:h=0.11,run=0.06");
  EXPECT_EQ(shortObstacleLabel("arena:h=0.04"), "arena:h=0.04");
  EXPECT_EQ(shortObstacleLabel("blob:h=1"), "blob:h=1");
}

TEST(GaitTable, NamesAndCInTheOrderOfC) {
  ASSERT_EQ(gaits().size(), 6u);
  EXPECT_EQ(gaitNames("|"), "wave|tetrapod|caterpillar|intermixed|slow-tripod|fast-tripod");
  EXPECT_EQ(gaitNames(", "), "wave, tetrapod, caterpillar, intermixed, slow-tripod, fast-tripod");
  for (std::size_t i = 0; i < gaits().size(); ++i) {
    EXPECT_DOUBLE_EQ(gaits()[i].c, 0.03 * static_cast<double>(i + 1)) << gaits()[i].name;
    EXPECT_EQ(findGait(gaits()[i].name), &gaits()[i]);
    EXPECT_TRUE(gaits()[i].c > 0 && gaits()[i].c <= 0.19);
  }
  EXPECT_EQ(findGait("trot"), nullptr);
  EXPECT_EQ(findGait("fast-tripod")->c, 0.18);
}
