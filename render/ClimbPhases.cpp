#include "render/ClimbPhases.h"

#include <algorithm>
#include <cmath>

namespace amos::reports {

using world::ClimbPhase;

world::ClimbFrame climbFrameAt(const CsvTable& ts, std::size_t row, const RobotGeometry& g) {
  const world::ClimbGeometry cg{g.trunk_length, g.front_length, g.foot_distance, g.foot_radius};
  return world::climbFrame(
      [&](const std::string& body) {
        const Pose p = poseAt(ts, row, body);
        world::BodyFrame b;
        b.p = p.p, b.qw = p.qw, b.qx = p.qx, b.qy = p.qy, b.qz = p.qz;
        return b;
      },
      cg);
}

world::ClimbSite climbSite(const ObstacleProfile& profile, const RobotGeometry& g) {
  world::ClimbSite s;
  s.obstacle = profile.known && std::isfinite(profile.face_x);
  s.face_x = profile.face_x, s.height = profile.height, s.foot_radius = g.foot_radius;
  return s;
}

ClimbInstants findClimbInstants(const CsvTable& ts, const RobotGeometry& g, const ObstacleProfile& profile) {
  ClimbInstants c;
  const std::size_t n = ts.rows.size();
  const world::ClimbSite site = climbSite(profile, g);
  c.obstacle = site.obstacle;
  world::ClimbPhaseTracker tracker(site);
  std::size_t iOver = n;
  int prev = static_cast<int>(tracker.phase());
  if (n > 0) c.start[prev] = 0;
  for (std::size_t r = 0; r < n; ++r) {
    const world::ClimbFrame f = climbFrameAt(ts, r, g);
    const int now = static_cast<int>(tracker.update(f));
    for (int p = prev + 1; p <= now; ++p) c.start[p] = r;  // a row may begin several phases
    prev = now;
    if (c.obstacle && iOver == n && now >= static_cast<int>(ClimbPhase::TrunkOver) && f.rear_end_x >= site.face_x) iOver = r;
  }
  if (!c.obstacle) return c;
  c.approach = c.start[static_cast<int>(ClimbPhase::FrontLegsOn)];
  c.top = c.start[static_cast<int>(ClimbPhase::TrunkOver)];
  if (c.approach == ClimbInstants::kNever) return c;
  const bool haveBj = ts.has("angle_BJ_rad");
  const std::size_t iTop = c.top == ClimbInstants::kNever ? n : c.top;
  if (haveBj) {
    std::size_t iLean = c.approach;
    for (std::size_t r = c.approach; r < std::min(n, iTop == n ? n : iTop + 1); ++r)
      if (ts.at(r, "angle_BJ_rad") > ts.at(iLean, "angle_BJ_rad")) iLean = r;
    if (iLean != c.approach) c.lean = iLean;
  }
  if (iTop == n) return c;
  if (haveBj) {
    std::size_t iFlex = iTop;
    for (std::size_t r = iTop; r < std::min(n, iOver + 1); ++r)
      if (ts.at(r, "angle_BJ_rad") < ts.at(iFlex, "angle_BJ_rad")) iFlex = r;
    if (iFlex != iTop) c.flex = iFlex;
  }
  if (iOver < n) c.over = iOver;
  return c;
}

std::string climbPhase(const ClimbInstants& c, std::size_t row) {
  if (!c.obstacle) return world::climbPhaseName(ClimbPhase::Walking);
  ClimbPhase p = ClimbPhase::Approach;
  for (ClimbPhase q : world::kClimbOrder)
    if (c.start[static_cast<int>(q)] != ClimbInstants::kNever && c.start[static_cast<int>(q)] <= row) p = q;
  return world::climbPhaseName(p);
}

}  // namespace amos::reports
