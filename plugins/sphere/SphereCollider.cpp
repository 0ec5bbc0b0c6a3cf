#include "SphereCollider.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace weft::sphere {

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
    response_.declare(params(), "stop particles inside and put them on the surface");
}

void SphereCollider::attach(Cloth&) {
    if (!(radius_ > 0)) {
        throw ParameterError(name(), "radius",
                             std::to_string(radius_) +
                                 " is not a sphere; expected a radius greater than 0 m");
    }
}

Real SphereCollider::signedDistance(const Vec3& p) const {
    return static_cast<Real>((p.cast<double>() - center_).norm() - radius_);
}

RenderMesh SphereCollider::renderMesh() const {
    if (!(radius_ > 0)) return {};  // nothing sensible to draw; attach() reports the error
    return sphereRenderMesh(center_.cast<Real>(), static_cast<Real>(radius_));
}

void SphereCollider::resolve(const StepContext& context, Cloth& cloth) {
    const Vec3 c = center_.cast<Real>();
    const Real reach = static_cast<Real>(radius_ + response_.thickness);
    const bool stop = response_.kind == ContactResponse::Kind::Stop;
    const Real mu = static_cast<Real>(response_.mu);
    const Real e = static_cast<Real>(response_.restitution);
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
        if (stop) {
            cloth.v[p].setZero();
            cloth.force[p].setZero();
        } else {
            respondToContact(cloth.x[p], cloth.v[p], n, mu, e, context.dt);
        }
    }
}

}  // namespace weft::sphere
