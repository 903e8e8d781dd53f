#include "render/RobotPose.h"

#include <cmath>
#include <utility>

#include "plot/Gnuplot.h"

namespace amos::reports {
namespace {

double field(const nlohmann::json& j, const std::string& file, const std::vector<std::string>& path) {
  const nlohmann::json* p = &j;
  std::string name;
  for (const std::string& k : path) {
    name += (name.empty() ? "" : ".") + k;
    if (!p->is_object() || !p->contains(k)) throw InputError(file + ": missing field " + name);
    p = &(*p)[k];
  }
  if (!p->is_number() || !(p->get<double>() > 0)) throw InputError(file + ": field " + name + " must be a positive number");
  return p->get<double>();
}

V3 cross(const V3& a, const V3& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }

const char* kLegs[6] = {"R0", "R1", "R2", "L0", "L1", "L2"};

}  // namespace

RobotGeometry readGeometry(const std::string& path) {
  const nlohmann::json j = readJsonFile(path);
  RobotGeometry g;
  g.trunk_length = field(j, path, {"trunk", "length"});
  g.front_length = field(j, path, {"trunk", "front_length"});
  g.trunk_height = field(j, path, {"trunk", "height"});
  g.trunk_width = field(j, path, {"trunk", "width"});
  g.coxa = field(j, path, {"legs", "coxa", "length"});
  g.femur = field(j, path, {"legs", "femur", "length"});
  g.foot_distance = field(j, path, {"legs", "foot", "distance"});
  g.foot_radius = field(j, path, {"legs", "foot", "radius"});
  return g;
}

V3 Pose::apply(const V3& v) const {
  const V3 u{qx, qy, qz};
  V3 t = cross(u, v);
  for (double& c : t) c *= 2;
  const V3 ut = cross(u, t);
  return {p[0] + v[0] + qw * t[0] + ut[0], p[1] + v[1] + qw * t[1] + ut[1], p[2] + v[2] + qw * t[2] + ut[2]};
}

Pose poseAt(const CsvTable& ts, std::size_t row, const std::string& body) {
  Pose P;
  P.p = {ts.at(row, body + "_x"), ts.at(row, body + "_y"), ts.at(row, body + "_z")};
  P.qw = ts.at(row, body + "_qw");
  P.qx = ts.at(row, body + "_qx");
  P.qy = ts.at(row, body + "_qy");
  P.qz = ts.at(row, body + "_qz");
  return P;
}

void requirePoseColumns(const CsvTable& ts) {
  for (const char* b : {"rear", "front"})
    for (const char* k : {"_x", "_z", "_qw"}) ts.index(std::string(b) + k);
  checkPoseRows(ts);
}

// Before any frame is drawn (issue 33, classes 14 and 15): time going backwards would draw
// frames out of order (the frame plan assumes increasing time), and a NaN pose would reach
// gnuplot as "x range is invalid", naming neither the file nor the line.
void checkPoseRows(const CsvTable& ts) {
  std::vector<std::pair<int, std::string>> pose;  // column, name
  std::vector<std::string> bodies = {"rear", "front"};
  for (const char* leg : kLegs)
    for (const char* seg : {"_coxa", "_femur", "_tibia"}) bodies.push_back(std::string(leg) + seg);
  for (const std::string& b : bodies)
    for (const char* k : {"_x", "_y", "_z", "_qw", "_qx", "_qy", "_qz"})
      if (ts.has(b + k)) pose.push_back({ts.col.at(b + k), b + k});
  const std::string time = ts.header.empty() ? "time" : ts.header[0];
  for (std::size_t r = 0; r < ts.rows.size(); ++r) {
    const std::string at = ts.path + ":" + std::to_string(r < ts.lines.size() ? ts.lines[r] : static_cast<int>(r) + 2);
    const double t = ts.rows[r][0];
    if (!std::isfinite(t)) throw InputError(at + ": " + time + " is not a number (a time series needs a time on every row)");
    if (r > 0 && !(t > ts.rows[r - 1][0]))
      throw InputError(at + ": " + time + " " + num(t) + " is not after " + num(ts.rows[r - 1][0]) +
                       " on the row before (time must increase from row to row)");
    for (const auto& [c, name] : pose)
      if (!std::isfinite(ts.rows[r][c]))
        throw InputError(at + ": " + name + " is " + (std::isnan(ts.rows[r][c]) ? "NaN" : "infinite") +
                         " (every pose column must hold a finite number to draw the robot)");
  }
}

RobotShape robotShapeAt(const CsvTable& ts, std::size_t r, const RobotGeometry& g) {
  RobotShape S;
  for (int leg = 0; leg < 6; ++leg) {
    const double s = leg >= 3 ? 1 : -1;
    const int part = leg >= 3 ? kLeftLegs : kRightLegs;
    const std::string L = kLegs[leg];
    const Pose c = poseAt(ts, r, L + "_coxa"), f = poseAt(ts, r, L + "_femur"), t = poseAt(ts, r, L + "_tibia");
    S.segments.push_back({part, c.apply({0, 0, 0}), c.apply({0, s * g.coxa, 0})});
    S.segments.push_back({part, f.apply({0, 0, 0}), f.apply({0, s * g.femur, 0})});
    const V3 tip = t.apply({0, s * g.foot_distance, 0});
    S.segments.push_back({part, t.apply({0, 0, 0}), tip});
    S.feet.push_back({part, tip});
  }
  const Pose rear = poseAt(ts, r, "rear"), front = poseAt(ts, r, "front");
  const double hz = g.trunk_height / 2, x0 = -g.trunk_length / 2, x1 = g.trunk_length / 2 - g.front_length;
  const V3 rc[4] = {rear.apply({x0, 0, -hz}), rear.apply({x1, 0, -hz}), rear.apply({x1, 0, hz}), rear.apply({x0, 0, hz})};
  const V3 fc[4] = {front.apply({0, 0, -hz}), front.apply({g.front_length, 0, -hz}), front.apply({g.front_length, 0, hz}),
                    front.apply({0, 0, hz})};
  const double hy = g.trunk_width / 2;
  const V3 rp[4] = {rear.apply({x0, -hy, 0}), rear.apply({x1, -hy, 0}), rear.apply({x1, hy, 0}), rear.apply({x0, hy, 0})};
  const V3 fp[4] = {front.apply({0, -hy, 0}), front.apply({g.front_length, -hy, 0}), front.apply({g.front_length, hy, 0}),
                    front.apply({0, hy, 0})};
  for (const auto* box : {rc, fc, rp, fp})
    for (int e = 0; e < 4; ++e) S.segments.push_back({box == rc || box == fc ? kTrunk : kTrunkPlan, box[e], box[(e + 1) % 4]});
  return S;
}

}  // namespace amos::reports
