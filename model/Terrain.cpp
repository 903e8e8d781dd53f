#include "model/Terrain.h"

#include <algorithm>
#include <cmath>

using SimTK::Vec3;

namespace amos::model {

void Terrain::addBox(const Vec3& centre, const Vec3& half, const SimTK::Rotation& R, std::string label,
                     double friction) {
  Box b{SimTK::Transform(R, centre), half, std::move(label), Vec3(0), Vec3(0), friction};
  // World AABB: |R| * half around the centre.
  for (int i = 0; i < 3; ++i) {
    double e = 0;
    for (int j = 0; j < 3; ++j) e += std::abs(R.asMat33()(i, j)) * half[j];
    b.lo[i] = centre[i] - e;
    b.hi[i] = centre[i] + e;
  }
  top_ = std::max(top_, b.hi[2]);
  boxes_.push_back(std::move(b));
}

bool spherePenetratesBox(const Box& b, const Vec3& c, double r, Penetration& out) {
  for (int i = 0; i < 3; ++i)
    if (c[i] < b.lo[i] - r || c[i] > b.hi[i] + r) return false;
  const Vec3 p = ~b.X_GB * c;  // centre in the box frame
  Vec3 q;
  bool inside = true;
  for (int i = 0; i < 3; ++i) {
    q[i] = std::clamp(p[i], -b.half[i], b.half[i]);
    if (q[i] != p[i]) inside = false;
  }
  if (!inside) {
    const Vec3 d = p - q;
    const double dist = d.norm();
    if (dist >= r) return false;
    out.depth = r - dist;
    out.normal = b.X_GB.R() * (d / dist);
    return true;
  }
  // Centre inside the box: push out through the nearest face.
  int axis = 0;
  double best = b.half[0] - std::abs(p[0]);
  for (int i = 1; i < 3; ++i) {
    const double gap = b.half[i] - std::abs(p[i]);
    if (gap < best) best = gap, axis = i;
  }
  Vec3 n(0);
  n[axis] = p[axis] >= 0 ? 1 : -1;
  out.depth = r + best;
  out.normal = b.X_GB.R() * n;
  return true;
}

double rayCastBox(const Box& b, const Vec3& origin, const Vec3& dir, double maxLength) {
  const Vec3 o = ~b.X_GB * origin;
  const Vec3 d = ~b.X_GB.R() * dir;
  double t0 = 0, t1 = maxLength;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (o[i] < -b.half[i] || o[i] > b.half[i]) return maxLength;
      continue;
    }
    double ta = (-b.half[i] - o[i]) / d[i], tb = (b.half[i] - o[i]) / d[i];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return maxLength;
  }
  return t0;
}

bool Terrain::penetration(int surface, const Vec3& c, double r, Penetration& out) const {
  if (surface == 0) {
    if (c[2] >= r) return false;
    out.depth = r - c[2];
    out.normal = Vec3(0, 0, 1);
    return true;
  }
  return spherePenetratesBox(boxes_[surface - 1], c, r, out);
}

double Terrain::rayCast(const Vec3& origin, const Vec3& dir, double maxLength, bool ground) const {
  double best = maxLength;
  if (ground && dir[2] < -1e-12) best = std::min(best, std::max(0.0, -origin[2] / dir[2]));
  for (const Box& b : boxes_) best = std::min(best, rayCastBox(b, origin, dir, best));
  return best;
}

double Terrain::heightAt(double x, double y) const {
  const double top = top_ + 1.0;  // cast from above every box
  return top - rayCast(Vec3(x, y, top), Vec3(0, 0, -1), top);
}

}  // namespace amos::model
