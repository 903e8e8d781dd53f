#include "model/ContactForce.h"

#include <algorithm>

using namespace SimTK;

namespace amos::model {

ContactForce::ContactForce(const SimbodyMatterSubsystem& matter, const GeneralForceSubsystem& forces,
                           std::vector<ContactSphere> spheres, const Terrain& terrain, ContactParams params,
                           double step)
    : matter_(matter), forces_(forces), spheres_(std::move(spheres)), terrain_(terrain), p_(params), h_(step) {
  const int n = static_cast<int>(spheres_.size());
  for (int b = 0; b < n;) {
    int e = b + 1;
    while (e < n && e - b < 8 && spheres_[e].body == spheres_[b].body) ++e;
    Vec3 lo = spheres_[b].station, hi = lo;
    for (int i = b; i < e; ++i)
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], spheres_[i].station[k]), hi[k] = std::max(hi[k], spheres_[i].station[k]);
    const Vec3 c = (lo + hi) / 2;
    double r = 0;
    for (int i = b; i < e; ++i) r = std::max(r, (spheres_[i].station - c).norm() + spheres_[i].radius);
    runs_.push_back({b, e, c, r});
    b = e;
  }
}

void ContactForce::realizeTopology(State& s) const {
  ContactState initial;
  initial.normal_force.assign(spheres_.size(), 0.0);
  // The update depends on Velocity only (positions and speeds), so a stepper that adds
  // this force by hand at Velocity stage (SimRobot) can commit it too.
  stateIndex_ = s.allocateAutoUpdateDiscreteVariable(forces_.getMySubsystemIndex(), Stage::Dynamics,
                                                      new Value<ContactState>(initial), Stage::Velocity);
  bodies_.clear();
}

const ContactState& ContactForce::committed(const State& s) const {
  return Value<ContactState>::downcast(s.getDiscreteVariable(forces_.getMySubsystemIndex(), stateIndex_));
}

void ContactForce::calcForce(const State& s, Vector_<SpatialVec>& bodyForces, Vector_<Vec3>&, Vector&) const {
  const SubsystemIndex sub = forces_.getMySubsystemIndex();
  const ContactState& prev = committed(s);
  ContactState& next = Value<ContactState>::updDowncast(s.updDiscreteVarUpdateValue(sub, stateIndex_));
  next.pairs.clear();
  next.normal_force.assign(spheres_.size(), 0.0);
  rows_.clear();

  if (bodies_.empty())  // the handles are fixed by the topology: look them up once
    for (const ContactSphere& sp : spheres_) bodies_.push_back(&matter_.getMobilizedBody(sp.body));
  const int surfaces = terrain_.surfaceCount();
  size_t cursor = 0;  // prev.pairs is sorted by (sphere, surface)
  const MobilizedBody* lastBody = nullptr;
  Transform X_GB;  // of lastBody: spheres of one body are consecutive
  for (const Run& run : runs_) {
    const MobilizedBody& runBody = *bodies_[run.begin];
    if (&runBody != lastBody) X_GB = runBody.getBodyTransform(s), lastBody = &runBody;
    const Vec3 bound = X_GB * run.centre;
    bool near = false;
    Penetration probe;
    for (int k = 0; k < surfaces && !near; ++k) near = terrain_.penetration(k, bound, run.radius, probe);
    if (!near) continue;
    for (int i = run.begin; i < run.end; ++i) {
      const ContactSphere& sp = spheres_[i];
      const MobilizedBody& body = *bodies_[i];
      const Vec3 centre = X_GB * sp.station;
      for (int k = 0; k < surfaces; ++k) {
        Penetration pen;
        if (!terrain_.penetration(k, centre, sp.radius, pen)) continue;
        const Vec3& n = pen.normal;
        const Vec3 contactB = sp.station - ~X_GB.R() * (n * sp.radius);  // contact point, body frame
        const Vec3 v = body.findStationVelocityInGround(s, contactB);
        const double vn = dot(v, n);
        const double fn = std::max(0.0, p_.stiffness * pen.depth - p_.dissipation * vn);
        const Vec3 vt = v - vn * n;

        // Bristle stretch carried over from the last step, kept in the tangent plane.
        Vec3 stretch(0);
        while (cursor < prev.pairs.size() &&
               (prev.pairs[cursor].sphere < i || (prev.pairs[cursor].sphere == i && prev.pairs[cursor].surface < k)))
          ++cursor;
        if (cursor < prev.pairs.size() && prev.pairs[cursor].sphere == i && prev.pairs[cursor].surface == k)
          stretch = prev.pairs[cursor].stretch;
        stretch -= dot(stretch, n) * n;

        Vec3 ft = -p_.tangential_stiffness * stretch - p_.tangential_damping * vt;
        const double limit = terrain_.friction(k, p_.friction) * fn;
        const double ftMag = ft.norm();
        Vec3 nextStretch = stretch + h_ * vt;
        if (ftMag > limit) {  // sliding: force at the friction limit, bristle relaxed to it
          ft *= limit / ftMag;
          nextStretch = -ft / p_.tangential_stiffness;
        }
        if (fn > 0) {
          next.pairs.push_back({i, k, nextStretch, fn});
          rows_.push_back({sp.body, contactB, n, vn});
        }
        next.normal_force[i] += fn;

        const Vec3 f = fn * n + ft;
        body.applyForceToBodyPoint(s, contactB, f, bodyForces);
      }
    }
  }
  s.markDiscreteVarUpdateValueRealized(sub, stateIndex_);
}

}  // namespace amos::model
