#include "PlaneCollider.h"

#include <algorithm>
#include <string>

namespace weft {

namespace {

// The contact response shared in rule (not in code: each plugin stands alone) with the
// sphere. `n` is the outward unit normal at the particle, which already sits on the
// surface. An approaching normal velocity is removed, or reflected by the restitution e;
// friction then takes at most mu times that normal change from the tangential velocity,
// stopping it but never reversing it (Coulomb). The collider runs after the integrator
// moved the particle with the velocity from before the friction; the friction change is
// applied to that displacement too, as if it had been part of the velocity update
// (x += dt v of semi-implicit Euler), so that a sticking particle does not creep.
void respond(Vec3& x, Vec3& v, const Vec3& n, Real mu, Real e, Real dt) {
    const Real vn = v.dot(n);
    if (vn >= Real(0)) return;  // leaving the surface: the projection was all it needed
    const Vec3 vt = v - vn * n;
    const Real dvn = -(Real(1) + e) * vn;
    const Real speed = vt.norm();
    Vec3 dvt = Vec3::Zero();
    if (speed > Real(0)) dvt = -std::min(Real(1), mu * dvn / speed) * vt;
    v += dvn * n + dvt;
    x += dt * dvt;
}

}  // namespace

PlaneCollider::PlaneCollider() {
    params()
        .vec3("point", point_, Vec3d(0, -10, 0))
        .unit("m")
        .group("Plane")
        .help("A point on the plane (the seed's ground is y = -10).");
    params()
        .vec3("normal", normal_, Vec3d(0, 1, 0))
        .group("Plane")
        .help("Direction pointing out of the solid side; normalised, must not be zero.");
    params()
        .enumeration("response", response_, {"seed", "contact"}, Response::Seed)
        .group("Response")
        .help("seed: stop particles at or below the plane where they are; contact: push them "
              "back to the surface with restitution and friction.");
    params()
        .real("mu", mu_, 0.3)
        .range(0, 10)
        .group("Response")
        .help("Coulomb friction coefficient of the contact response.");
    params()
        .real("restitution", restitution_, 0.0)
        .range(0, 1)
        .group("Response")
        .help("Fraction of the approaching normal speed returned as a bounce (contact response).");
    params()
        .real("thickness", thickness_, 0.0)
        .min(0)
        .unit("m")
        .group("Response")
        .help("Distance above the plane at which particles are stopped or held.");
}

Vec3d PlaneCollider::unitNormal() const {
    const double length = normal_.norm();
    if (!(length > 0)) {
        throw ParameterError(name() + ".normal: [0, 0, 0] has no direction; expected a non-zero "
                                      "vector pointing out of the solid side");
    }
    return normal_ / length;
}

void PlaneCollider::attach(Cloth&) { (void)unitNormal(); }

Real PlaneCollider::signedDistance(const Vec3& p) const {
    return static_cast<Real>(unitNormal().dot(p.cast<double>() - point_));
}

ColliderShape PlaneCollider::shape() const {
    ColliderShape s;
    const double length = normal_.norm();
    if (!(length > 0)) return s;  // nothing sensible to draw; attach() reports the error
    s.kind = ColliderShape::Kind::Plane;
    s.center = point_.cast<Real>();
    s.normal = (normal_ / length).cast<Real>();
    return s;
}

void PlaneCollider::resolve(const StepContext& context, Cloth& cloth) {
    const Vec3 n = unitNormal().cast<Real>();
    // The offset of the plane along n, so that the distance is one dot product per particle.
    const Real offset = static_cast<Real>(unitNormal().dot(point_));
    const Real h = static_cast<Real>(thickness_);
    const std::size_t count = cloth.particleCount();
    if (response_ == Response::Seed) {
        for (std::size_t p = 0; p < count; ++p) {
            if (cloth.invMass[p] == Real(0)) continue;
            if (n.dot(cloth.x[p]) - offset <= h) cloth.v[p].setZero();
        }
        return;
    }
    const Real mu = static_cast<Real>(mu_);
    const Real e = static_cast<Real>(restitution_);
    for (std::size_t p = 0; p < count; ++p) {
        if (cloth.invMass[p] == Real(0)) continue;
        const Real d = n.dot(cloth.x[p]) - offset;
        if (d >= h) continue;
        cloth.x[p] += (h - d) * n;
        respond(cloth.x[p], cloth.v[p], n, mu, e, context.dt);
    }
}

}  // namespace weft
