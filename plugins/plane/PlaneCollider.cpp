#include "PlaneCollider.h"

#include <algorithm>
#include <string>

namespace weft::plane {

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
    response_.declare(params(), "stop particles at or below the plane where they are");
}

Vec3d PlaneCollider::unitNormal() const {
    const double length = normal_.norm();
    if (!(length > 0)) {
        throw ParameterError(name(), "normal",
                             "[0, 0, 0] has no direction; expected a non-zero "
                             "vector pointing out of the solid side");
    }
    return normal_ / length;
}

void PlaneCollider::attach(Cloth&) { (void)unitNormal(); }

Real PlaneCollider::signedDistance(const Vec3& p) const {
    return static_cast<Real>(unitNormal().dot(p.cast<double>() - point_));
}

RenderMesh PlaneCollider::renderMesh() const {
    const double length = normal_.norm();
    if (!(length > 0)) return {};     // nothing sensible to draw; attach() reports the error
    constexpr Real kHalfSize = 1000;  // m
    return planeRenderMesh(point_.cast<Real>(), (normal_ / length).cast<Real>(), kHalfSize);
}

void PlaneCollider::resolve(const StepContext& context, Cloth& cloth) {
    const Vec3 n = unitNormal().cast<Real>();
    // The offset of the plane along n, so that the distance is one dot product per particle.
    const Real offset = static_cast<Real>(unitNormal().dot(point_));
    const Real h = static_cast<Real>(response_.thickness);
    const std::size_t count = cloth.particleCount();
    if (response_.kind == ContactResponse::Kind::Stop) {
        for (std::size_t p = 0; p < count; ++p) {
            if (cloth.invMass[p] == Real(0)) continue;
            if (n.dot(cloth.x[p]) - offset <= h) cloth.v[p].setZero();
        }
        return;
    }
    const Real mu = static_cast<Real>(response_.mu);
    const Real e = static_cast<Real>(response_.restitution);
    for (std::size_t p = 0; p < count; ++p) {
        if (cloth.invMass[p] == Real(0)) continue;
        const Real d = n.dot(cloth.x[p]) - offset;
        if (d >= h) continue;
        cloth.x[p] += (h - d) * n;
        respondToContact(cloth.x[p], cloth.v[p], n, mu, e, context.dt);
    }
}

}  // namespace weft::plane
