// The world the robot walks in: flat ground (z = 0) plus obstacles, every obstacle a
// union of oriented boxes. Pure geometry (sphere penetration, ray casts); the contact
// force and the sensors query it.
#pragma once

#include <SimTKcommon.h>

#include <string>
#include <vector>

namespace amos::model {

struct Box {
  SimTK::Transform X_GB;   // box frame in ground; the box is centred on its origin
  SimTK::Vec3 half;        // half extents along the box axes [m]
  std::string label;
  // Axis-aligned bounds in ground, for a cheap rejection test.
  SimTK::Vec3 lo, hi;
  double friction = -1;    // its surface's friction coefficient (< 0: the contact model's)
};

struct Penetration {
  double depth = 0;          // > 0 when the sphere overlaps the surface [m]
  SimTK::Vec3 normal{0, 0, 1};  // unit, from the surface toward the sphere centre
};

class Terrain {
 public:
  // Adds a box of half extents `half` centred at `centre`, rotated by `R` (ground frame).
  void addBox(const SimTK::Vec3& centre, const SimTK::Vec3& half, const SimTK::Rotation& R,
              std::string label, double friction = -1);
  const std::vector<Box>& boxes() const { return boxes_; }
  // Surfaces are numbered 0 = ground, 1.. = boxes (friction state is kept per pair).
  int surfaceCount() const { return 1 + static_cast<int>(boxes_.size()); }
  // Friction coefficient of a surface, or `fallback` (the contact model's) where the
  // surface has none of its own (the ground, bare boxes).
  double friction(int surface, double fallback) const {
    const double f = surface > 0 ? boxes_[surface - 1].friction : -1;
    return f < 0 ? fallback : f;
  }

  // Overlap of a sphere with surface `surface`; false when they do not touch.
  bool penetration(int surface, const SimTK::Vec3& centre, double radius, Penetration& out) const;
  // Distance along a unit ray to the first surface hit, or maxLength if none.
  double rayCast(const SimTK::Vec3& origin, const SimTK::Vec3& dir, double maxLength, bool ground = true) const;
  // Height of the terrain's top surface at (x, y) (0 on bare ground), by a vertical ray.
  double heightAt(double x, double y) const;

  std::string spec;        // the obstacle spec it was made from
  double faceX = 0;        // x of the first obstacle face met walking forward (0 if none)

 private:
  std::vector<Box> boxes_;
  double top_ = 0;  // highest box top [m], where heightAt's ray starts from (+ 1 m)
};

bool spherePenetratesBox(const Box& b, const SimTK::Vec3& centre, double radius, Penetration& out);
double rayCastBox(const Box& b, const SimTK::Vec3& origin, const SimTK::Vec3& dir, double maxLength);

}  // namespace amos::model
