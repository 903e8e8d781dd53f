#include "render/ClimbPhases.h"

#include <algorithm>
#include <cmath>

namespace amos::reports {

ClimbInstants findClimbInstants(const CsvTable& ts, const RobotGeometry& g, const ObstacleProfile& profile) {
  ClimbInstants c;
  const std::size_t n = ts.rows.size();
  c.obstacle = profile.known && std::isfinite(profile.face_x);
  if (!c.obstacle) return c;
  const bool haveBj = ts.has("angle_BJ_rad");
  const double fx = profile.face_x, h = profile.height;
  std::size_t iApp = 0;
  while (iApp < n && frontTip(ts, iApp, g)[0] < fx - 0.12) ++iApp;
  if (iApp == n) return c;
  c.approach = iApp;
  std::size_t iTop = n;
  for (std::size_t r = iApp; r < n && iTop == n; ++r) {
    const V3 a = footAt(ts, r, g, 0), b = footAt(ts, r, g, 3);
    if (a[0] > fx + 0.02 && b[0] > fx + 0.02 && a[2] > 0.6 * h + g.foot_radius && b[2] > 0.6 * h + g.foot_radius) iTop = r;
  }
  if (haveBj) {
    std::size_t iLean = iApp;
    for (std::size_t r = iApp; r < std::min(n, iTop == n ? n : iTop + 1); ++r)
      if (ts.at(r, "angle_BJ_rad") > ts.at(iLean, "angle_BJ_rad")) iLean = r;
    if (iLean != iApp) c.lean = iLean;
  }
  if (iTop == n) return c;
  c.top = iTop;
  std::size_t iOver = iTop;
  while (iOver < n && rearEnd(ts, iOver, g)[0] < fx) ++iOver;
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
  if (!c.obstacle) return "walking";
  if (c.approach == ClimbInstants::kNever || row < c.approach) return "approach";
  if (c.top == ClimbInstants::kNever || row < c.top) return "lean";
  if (c.over == ClimbInstants::kNever || row < c.over) return "climb";
  return "over";
}

}  // namespace amos::reports
