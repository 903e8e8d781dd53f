// Characterisation of the obstacle kinds as the three rooms that use them see a spec: the
// model's boxes (model::makeTerrain), the report's side profile (reports::obstacleProfile)
// and the learned-weights height (app::obstacleHeight), or the message each refuses it with,
// for a fixed list of specs. tests/data/world/obstacles_reference.txt was written by this test
// on the code before world/ existed (AMOS_WRITE_REFERENCE=FILE writes it again); the move to
// world/'s table left every box, face and height line of it unchanged (every number exact,
// %.17g) and changed only profile lines of specs the model refuses (e027b55: the side view
// now refuses them too), so a change to this file is a change of behaviour to explain.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "experiments/Weights.h"
#include "model/Obstacles.h"
#include "render/Climb.h"

namespace {

std::string g(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

const std::vector<std::string> kSpecs = {
    // every kind at its defaults and with every key set
    "none", "", "step:h=0.08", "step:h=0.08,d=0.3,length=2", "pen:h=0.06", "pen:h=0.06,d=1,thickness=0.3",
    "arena:h=0.04", "arena:h=0.05,d=0.75,width=1.0,levels=3", "arena:h=0.02,d=0.4,width=0.5,levels=1",
    "hetero:left=0.04,right=0.08", "hetero:left=0,right=0.05", "hetero:left=0.06,right=0,d=0.9",
    "slanted:h=0.06,angle=30", "slanted:h=0.08", "slanted:h=0.08,angle=0", "slanted:h=0.1,angle=75,d=1",
    "valley:h=0.08,centre=0.04", "valley:h=0.08,centre=0", "valley:h=0.2,centre=0.1,centre_width=0.5,slope_width=0.2,d=1",
    "stairs:h=0.04,lengths=0.1/0.1", "stairs:h=0.06,lengths=0.4/0.2/0.1,d=0.7", "stairs:h=0.05,lengths=0.3",
    "ramp:h=0.11", "ramp:h=0.1,length=0.5,d=0.6", "carpet:h=0.11", "carpet:h=0.11,run=0",
    "carpet:h=0.12,run=0.1,d=0.8,friction=1.2", "step:h=0.4,d=10,length=20", "step:h=0.001,d=0,length=0.05",
    // refused: syntax
    "step:h", "step:=1", "step:h=", "step:h=0.1,h=0.2", "step:h=0.1,", "step:h=0.1,,d=1", " step:h=0.1", "Step:h=0.1",
    "step:h=0.1x", "step:h=inf", "step:h=nan", "step:h=0x1p-4", "step:h= 0.1", "none:h=1", ":h=0.1", "blob", "blob:h=1",
    "blob:x", "stairs:h=0.04,lengths=0.1//0.2", "stairs:h=0.04,lengths=/",
    // refused: keys and ranges, one fault
    "step:h=-1", "step", "step:h=0.05,foo=1", "hetero:left=0.04", "hetero:right=0.05", "hetero:left=0,right=0",
    "valley:h=0.04,centre=0.08", "valley:h=0.08,centre=0.05,centre_width=1.5,slope_width=1.0",
    "stairs:h=0.04,lengths=0.1/x", "stairs:h=0.04", "stairs:h=0.04,lengths=0.01",
    "stairs:h=0.04,lengths=0.1/0.1/0.1/0.1/0.1/0.1/0.1/0.1/0.1/0.1/0.1/0.1/0.1", "carpet:h=0.11,friction=-1",
    "ramp:h=0.1,length=0", "ramp:h=0.1,length=0.6,d=0.5", "carpet:h=0.1,run=0.6,d=0.5", "arena:h=0.05,levels=2.5",
    "arena:h=0.05,width=0.1", "arena:h=0.005", "slanted:h=0.08,angle=76", "pen:h=0.06,thickness=9",
    // refused: several faults (which one is named first)
    "step:h=-1,d=-1,length=0", "step:d=-1", "step:length=0", "step:foo=1,bar=2,h=-1", "pen:h=-1,d=0,thickness=0",
    "arena:h=0,d=0,width=0,levels=0", "arena:levels=2.5,h=1", "arena:levels=2.5", "hetero:left=-1,right=-1,d=-1",
    "hetero:d=-1", "slanted:h=-1,angle=90,d=-1", "slanted:angle=90", "valley:h=-1,centre=-1,centre_width=0,slope_width=0,d=-1",
    "valley:centre=0.5", "valley:h=0.1,centre=0.2,slope_width=0.9,centre_width=1.4", "stairs:h=-1,lengths=x,d=-1",
    "stairs:lengths=0.1", "stairs:lengths=0.1,d=-1", "ramp:h=-1,length=0,d=-1", "ramp:length=0.6", "ramp:d=0.1",
    "carpet:h=-1,run=-1,d=-1,friction=0", "carpet:friction=9", "carpet:run=0.9,d=0.5,h=0.1,friction=0"};

std::string dumpTerrain(const std::string& spec, double frontX) {
  std::ostringstream os;
  try {
    const amos::model::Terrain t = amos::model::makeTerrain(spec, frontX);
    os << "  terrain faceX " << g(t.faceX) << " boxes " << t.boxes().size() << "\n";
    for (const amos::model::Box& b : t.boxes()) {
      os << "    box '" << b.label << "' friction " << g(b.friction) << "\n      p";
      for (int i = 0; i < 3; ++i) os << " " << g(b.X_GB.p()[i]);
      os << "\n      R";
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) os << " " << g(b.X_GB.R()[i][j]);
      os << "\n      half";
      for (int i = 0; i < 3; ++i) os << " " << g(b.half[i]);
      os << "\n      lo";
      for (int i = 0; i < 3; ++i) os << " " << g(b.lo[i]);
      os << "\n      hi";
      for (int i = 0; i < 3; ++i) os << " " << g(b.hi[i]);
      os << "\n";
    }
  } catch (const std::invalid_argument& e) {
    os << "  terrain refused: " << e.what() << "\n";
  }
  return os.str();
}

std::string dumpPolygons(const char* what, const std::vector<amos::reports::ProfilePolygon>& ps) {
  std::ostringstream os;
  for (const amos::reports::ProfilePolygon& p : ps) {
    os << "    " << what << " '" << p.label << "' secondary " << p.secondary << "\n     ";
    for (const auto& [x, y] : p.pts) os << " " << g(x) << "," << g(y);
    os << "\n";
  }
  return os.str();
}

std::string dumpProfile(const std::string& spec, double frontX) {
  std::ostringstream os;
  try {
    const amos::reports::ObstacleProfile p = amos::reports::obstacleProfile(spec, frontX);
    os << "  profile kind '" << p.kind << "' known " << p.known << " face_x " << g(p.face_x) << " height " << g(p.height)
       << "\n";
    os << dumpPolygons("side", p.polygons) << dumpPolygons("plan", p.plan);
  } catch (const std::invalid_argument& e) {
    os << "  profile refused: " << e.what() << "\n";
  }
  return os.str();
}

std::string dumpHeight(const std::string& spec) {
  try {
    return "  height " + g(amos::app::obstacleHeight(spec)) + "\n";
  } catch (const std::invalid_argument& e) {
    return std::string("  height refused: ") + e.what() + "\n";
  }
}

std::string dumpAll() {
  std::string out;
  for (const std::string& spec : kSpecs)
    for (double frontX : {0.215, 0.0}) {
      out += "spec '" + spec + "' front " + g(frontX) + "\n";
      out += dumpTerrain(spec, frontX) + dumpProfile(spec, frontX) + dumpHeight(spec);
    }
  return out;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream is(text);
  for (std::string l; std::getline(is, l);) out.push_back(l);
  return out;
}

}  // namespace

TEST(ObstacleReference, ModelReportAndWeightsSeeEverySpecAsBeforeWorld) {
  const std::string now = dumpAll();
  if (const char* w = std::getenv("AMOS_WRITE_REFERENCE")) {
    std::ofstream(w) << now;
    GTEST_SKIP() << "wrote " << w;
  }
  std::ifstream in(std::string(AMOS_TEST_DATA_DIR) + "/world/obstacles_reference.txt");
  ASSERT_TRUE(in) << "tests/data/world/obstacles_reference.txt";
  std::stringstream ref;
  ref << in.rdbuf();
  const std::vector<std::string> a = lines(ref.str()), b = lines(now);
  std::string spec;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    if (a[i].rfind("spec ", 0) == 0) spec = a[i];
    ASSERT_EQ(a[i], b[i]) << "line " << i + 1 << " of " << spec;
  }
  EXPECT_EQ(a.size(), b.size());
}
