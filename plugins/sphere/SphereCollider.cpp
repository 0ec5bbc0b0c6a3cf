#include "SphereCollider.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace weft {

namespace {

// The contact response shared in rule (not in code: each plugin stands alone) with the
// plane. `n` is the outward unit normal at the particle, which already sits on the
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

SphereCollider::SphereCollider() {
    params()
        .vec3("center", center_, Vec3d(0, -3, 0))
        .unit("m")
        .group("Sphere")
        .help("Centre of the sphere.");
    params()
        .real("radius", radius_, 1.0)
        .min(0)
        .unit("m")
        .group("Sphere")
        .help("Radius of the sphere; must be positive.");
    params()
        .enumeration("response", response_, {"seed", "contact"}, Response::Seed)
        .group("Response")
        .help("seed: stop particles inside and put them on the surface; contact: put them on "
              "the surface with restitution and friction.");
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
        .help("Distance outside the surface at which particles are stopped or held.");
}

void SphereCollider::attach(Cloth&) {
    if (!(radius_ > 0)) {
        throw ParameterError(name() + ".radius: " + std::to_string(radius_) +
                             " is not a sphere; expected a radius greater than 0 m");
    }
}

Real SphereCollider::signedDistance(const Vec3& p) const {
    return static_cast<Real>((p.cast<double>() - center_).norm() - radius_);
}

ColliderShape SphereCollider::shape() const {
    ColliderShape s;
    s.kind = ColliderShape::Kind::Sphere;
    s.center = center_.cast<Real>();
    s.radius = static_cast<Real>(radius_);
    return s;
}

void SphereCollider::resolve(const StepContext& context, Cloth& cloth) {
    const Vec3 c = center_.cast<Real>();
    const Real reach = static_cast<Real>(radius_ + thickness_);
    const bool seed = response_ == Response::Seed;
    const Real mu = static_cast<Real>(mu_);
    const Real e = static_cast<Real>(restitution_);
    const std::size_t count = cloth.particleCount();
    for (std::size_t p = 0; p < count; ++p) {
        if (cloth.invMass[p] == Real(0)) continue;
        const Vec3 offset = cloth.x[p] - c;
        const Real distance2 = offset.squaredNorm();
        if (distance2 >= reach * reach) continue;
        const Real distance = std::sqrt(distance2);
        // A particle exactly at the centre has no direction of its own; up is as good as any.
        const Vec3 n = distance > Real(0) ? Vec3(offset / distance) : Vec3::UnitY();
        cloth.x[p] = c + reach * n;
        if (seed) {
            cloth.v[p].setZero();
            cloth.force[p].setZero();
        } else {
            respond(cloth.x[p], cloth.v[p], n, mu, e, context.dt);
        }
    }
}

}  // namespace weft
