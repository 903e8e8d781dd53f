#include "world/Box.h"

#include <cmath>

namespace amos::world {

double norm(const Vec3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Mat3 rotationZ(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
}

Vec3 operator*(const Mat3& R, const Vec3& v) {
  Vec3 out{};
  for (int i = 0; i < 3; ++i) out[i] = R[i][0] * v[0] + R[i][1] * v[1] + R[i][2] * v[2];
  return out;
}

void addAabb(std::vector<Box>& out, double x0, double x1, double y0, double y1, double height, const std::string& label,
             double friction) {
  Box b;
  b.centre = {(x0 + x1) / 2, (y0 + y1) / 2, height / 2};
  b.half = {(x1 - x0) / 2, (y1 - y0) / 2, height / 2};
  b.label = label;
  b.friction = friction;
  out.push_back(b);
}

void addSlope(std::vector<Box>& out, const Vec3& a, const Vec3& b, const Vec3& across, double width,
              const std::string& label, double friction) {
  const double thickness = 0.2;
  const Vec3 along = (b - a) / norm(b - a);
  Vec3 side = across / norm(across);
  Vec3 normal = cross(along, side);
  if (normal[2] < 0) normal = -normal, side = -side;  // keep the frame right-handed
  Box box;
  box.R = {{{along[0], side[0], normal[0]}, {along[1], side[1], normal[1]}, {along[2], side[2], normal[2]}}};
  box.centre = (a + b) / 2 - normal * (thickness / 2);
  box.half = {norm(b - a) / 2, width / 2, thickness / 2};
  box.label = label;
  box.friction = friction;
  out.push_back(box);
}

}  // namespace amos::world
