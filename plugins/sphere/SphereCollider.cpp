#include "SphereCollider.h"

#include <cmath>
#include <string>

namespace weft::sphere {

SphereCollider::SphereCollider()
    : SurfaceCollider("stop particles inside and put them on the surface") {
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
}

void SphereCollider::checkShape() const {
    if (!(radius_ > 0)) {
        throw ParameterError(name(), "radius",
                             std::to_string(radius_) +
                                 " is not a sphere; expected a radius greater than 0 m");
    }
}

Eigen::Isometry3d SphereCollider::placement() const {
    return Eigen::Isometry3d(Eigen::Translation3d(center_));
}

std::optional<SurfacePoint> SphereCollider::nearest(const Vec3& p, Real within) const {
    const Real r = static_cast<Real>(radius_);
    const Real distance = p.norm();
    if (!(distance - r < within)) return std::nullopt;
    // A particle exactly at the centre has no direction of its own; up is as good as any.
    const Vec3 n = distance > Real(0) ? Vec3(p / distance) : Vec3::UnitY();
    return SurfacePoint{r * n, n, distance - r};
}

std::optional<SurfacePoint> SphereCollider::firstCrossing(const Vec3& from, const Vec3& to) const {
    // |from + s d| = r: a s² + 2 b s + c = 0, entering at the smaller root, in double so that
    // a short path far from the centre does not lose its root to cancellation.
    const Vec3d f = from.cast<double>();
    const Vec3d d = (to - from).cast<double>();
    const double a = d.squaredNorm();
    const double b = f.dot(d);
    const double c = f.squaredNorm() - radius_ * radius_;
    if (c < 0 || a == 0 || b >= 0) return std::nullopt;  // starts inside, or never nears
    const double discriminant = b * b - a * c;
    if (discriminant < 0) return std::nullopt;
    const double s = c / (-b + std::sqrt(discriminant));  // = (-b - sqrt) / a, stably
    if (s > 1) return std::nullopt;
    const Vec3d at = f + s * d;
    const Vec3 n = (at / at.norm()).cast<Real>();
    return SurfacePoint{static_cast<Real>(radius_) * n, n, 0};
}

RenderMesh SphereCollider::localRenderMesh() const {
    checkShape();
    return sphereRenderMesh(Vec3::Zero(), static_cast<Real>(radius_));
}

}  // namespace weft::sphere
