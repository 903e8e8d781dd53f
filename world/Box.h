// The world's geometry as plain numbers: an obstacle is a union of oriented boxes. model/
// turns these boxes into its Terrain (Simbody types); reports/ draws from the same kinds
// without linking Simbody. Vector arithmetic is written out in the order Simbody's Vec3 and
// Mat33 use, so that boxes built here are bit-identical to the ones model/ built before.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace amos::world {

using Vec3 = std::array<double, 3>;
using Mat3 = std::array<Vec3, 3>;  // rows: R[i][j], row i, column j

constexpr double kLaneHalfWidth = 1.0;  // obstacles span y in [-1, 1]

struct Box {
  Vec3 centre{};           // in ground [m]
  Vec3 half{};             // half extents along the box axes [m]
  Mat3 R{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};  // box axes in ground (column j = axis j)
  std::string label;
  double friction = -1;    // its surface's friction coefficient (< 0: the contact model's)
};

inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 operator-(const Vec3& a) { return {-a[0], -a[1], -a[2]}; }
inline Vec3 operator*(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline Vec3 operator/(const Vec3& a, double s) { return {a[0] / s, a[1] / s, a[2] / s}; }
double norm(const Vec3& a);
Vec3 cross(const Vec3& a, const Vec3& b);
Vec3 operator*(const Mat3& R, const Vec3& v);
// Rotation by `angle` [rad] about the vertical (as SimTK::Rotation(angle, ZAxis)).
Mat3 rotationZ(double angle);

// An axis-aligned box from corner bounds, standing on the ground up to `height`.
void addAabb(std::vector<Box>& out, double x0, double x1, double y0, double y1, double height, const std::string& label,
             double friction = -1);
// A slab 0.2 m thick whose top face is the plane through the segment from `a` to `b` (both
// on the top surface), spanning `width` along `across`; its body lies under that surface.
void addSlope(std::vector<Box>& out, const Vec3& a, const Vec3& b, const Vec3& across, double width,
              const std::string& label, double friction = -1);

}  // namespace amos::world
